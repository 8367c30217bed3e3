#include "vsim/render/movie.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "vsim/render/overlay.hpp"
#include "vsim/render/video.hpp"

namespace vsim::render {

namespace fs = std::filesystem;

int frame_count(double duration, int fps) {
  return static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
}

namespace {

// Columns of the states table for each coordinate and input of the model (-1: input absent,
// taken as 0; a missing coordinate is an error).
struct Columns {
  std::vector<int> q, u;
};

Columns columns_of(const RunView& run) {
  const core::Model& m = run.scene->model();
  Columns c;
  for (int d = 0; d < m.nq(); ++d) {
    const int col = run.states->find("q:" + m.dof_name(d));
    if (col < 0)
      throw RenderError(run.states->file.string() + ": expected a column 'q:" + m.dof_name(d) +
                        "' for coordinate '" + m.dof_name(d) + "' of model '" + m.name +
                        "' (is this the states.csv of a run of that model?)");
    c.q.push_back(col);
  }
  for (const auto& in : m.inputs) c.u.push_back(run.states->find("u:" + in.name));
  return c;
}

std::string format_value(double v) {
  char buf[32];
  // Round-off (1e-17 rad of roll in a pitch-plane manoeuvre) reads as 0.
  std::snprintf(buf, sizeof buf, "%.4g", std::fabs(v) < 1e-12 ? 0.0 : v + 0.0);
  return buf;
}

void annotate(Image& img, const Font& font, const RunView& run, const MovieOptions& opt,
              double t, bool labelled) {
  std::vector<std::string> lines;
  if (labelled) lines.push_back(run.label);
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.2f s", t);
  lines.emplace_back(buf);
  if (opt.view.exaggeration != 1.0) {
    std::snprintf(buf, sizeof buf, "motion \u00d7 %g (drawn exaggerated)", opt.view.exaggeration);
    lines.emplace_back(buf);
  }
  for (const auto& s : opt.overlay_signals) {
    if (!run.signals) break;
    const int c = run.signals->find(s);
    if (c < 0) continue;  // checked by the caller; a compare run may lack it
    const auto u = run.units.find(s);
    std::string unit = u != run.units.end() ? u->second : "";
    double v = run.signals->at(c, t);
    if (opt.overlay_degrees && (unit == "rad" || unit.starts_with("rad/"))) {
      v *= 180 / std::numbers::pi;
      unit = "\u00b0" + unit.substr(3);  // 4.58°, 12.1°/s
    }
    lines.push_back(s + " = " + format_value(v) +
                    (unit.empty() ? "" : (unit.starts_with("\u00b0") ? "" : " ") + unit));
  }
  int w = 0;
  for (const auto& l : lines) w = std::max(w, font.width(l));
  const int pad = std::max(4, font.pixel_size() / 3);
  shade_rect(img, 0, 0, w + 2 * pad, static_cast<int>(lines.size()) * font.line_height() + 2 * pad);
  for (std::size_t i = 0; i < lines.size(); ++i)
    font.draw(img, pad, pad + static_cast<int>(i) * font.line_height(), lines[i],
              i == 0 && labelled ? Rgb{255, 220, 90} : Rgb{255, 255, 255});
}

}  // namespace

void state_at(const RunView& run, double t, Eigen::VectorXd& q, Eigen::VectorXd& u) {
  const Columns c = columns_of(run);
  const std::vector<double> row = run.states->row_at(t);
  q.resize(static_cast<Eigen::Index>(c.q.size()));
  u.resize(static_cast<Eigen::Index>(c.u.size()));
  for (std::size_t i = 0; i < c.q.size(); ++i) q[static_cast<Eigen::Index>(i)] = row[static_cast<std::size_t>(c.q[i])];
  for (std::size_t i = 0; i < c.u.size(); ++i)
    u[static_cast<Eigen::Index>(i)] = c.u[i] >= 0 ? row[static_cast<std::size_t>(c.u[i])] : 0.0;
}

int make_movie(const std::vector<RunView>& runs, const MovieOptions& opt) {
  if (runs.empty()) throw RenderError("make_movie: no runs");
  const int n = static_cast<int>(runs.size());
  if (opt.width % n != 0)
    throw RenderError("video width " + std::to_string(opt.width) + ": expected a multiple of " +
                      std::to_string(n) + " for " + std::to_string(n) + " runs side by side");
  const int panel_w = opt.width / n;
  double duration = 0;
  for (const auto& r : runs) {
    columns_of(r);  // fail before any file is written
    duration = std::max(duration, r.states->duration());
  }
  const int frames = frame_count(duration, opt.fps);

  std::optional<VideoWriter> video;
  if (!opt.video.empty()) {
    if (opt.video.has_parent_path()) fs::create_directories(opt.video.parent_path());
    video.emplace(opt.video, opt.width, opt.height, opt.fps);
  }
  if (!opt.frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(opt.frames_dir, ec);
    if (ec) throw RenderError(opt.frames_dir.string() + ": cannot create the frame directory: " + ec.message());
  }
  Renderer renderer(panel_w, opt.height);
  const Font font(default_font_file(), std::clamp(opt.height / 26, 10, 48));
  Eigen::VectorXd q, u;
  for (int k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / opt.fps;
    Image frame(opt.width, opt.height);
    for (int i = 0; i < n; ++i) {
      const RunView& run = runs[static_cast<std::size_t>(i)];
      state_at(run, t, q, u);
      Image panel = renderer.render(*run.scene, q, u, opt.view, road_travel(run.road_speed, t));
      annotate(panel, font, run, opt, t, n > 1 || !run.label.empty());
      frame.blit(panel, i * panel_w, 0);
    }
    if (n > 1)  // a divider between the panels
      for (int i = 1; i < n; ++i)
        for (int y = 0; y < opt.height; ++y)
          for (int dx = -1; dx <= 0; ++dx) {
            std::uint8_t* p = frame.at(i * panel_w + dx, y);
            p[0] = p[1] = p[2] = 40;
          }
    if (video) video->add(frame);
    if (!opt.frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", k);
      write_png(opt.frames_dir / name, frame);
    }
  }
  if (video) video->finish();
  return frames;
}

}  // namespace vsim::render
