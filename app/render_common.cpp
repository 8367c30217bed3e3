#include "render_common.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "vsim/files/atomic_file.hpp"
#include "vsim/render/run_dir.hpp"
#include "vsim/scenarios/ride_metrics.hpp"

namespace vsim::app {

namespace fs = std::filesystem;

render::RunView LoadedRun::view() const {
  render::RunView v;
  v.scene = scene.get();
  v.states = &states;
  v.signals = &signals;
  v.units = units;
  v.label = label;
  v.road_speed = road_speed;
  return v;
}

render::PlotRun plot_run(const fs::path& dir, std::map<std::string, std::string>* units) {
  render::RunSummary s = render::read_run_summary(dir);
  if (units) units->insert(s.units.begin(), s.units.end());
  return {dir / "timeseries.csv", s.label};
}

LoadedRun load_run(const fs::path& dir) {
  render::RunSummary summary = render::read_run_summary(dir);
  const auto& j = summary.json;
  const std::string sf = (dir / "summary.json").string();
  LoadedRun run;
  run.dir = dir;
  if (!j.contains("model_file") || !j["model_file"].is_string())
    throw std::runtime_error(sf + ": expected a string 'model_file'");
  const fs::path model = j["model_file"].get<std::string>();
  if (!fs::exists(model))
    throw std::runtime_error(sf + ": model_file '" + model.string() +
                             "' does not exist (it is relative to the directory vsim run was "
                             "started in)");
  vehicles::LoadOptions lo;
  if (j.contains("parameter_set") && j["parameter_set"].is_string())
    lo.parameter_set = j["parameter_set"];
  if (j.contains("parameters") && j["parameters"].is_object())
    for (const auto& [name, v] : j["parameters"].items()) {
      if (!v.is_number()) throw std::runtime_error(sf + ": parameters." + name + ": expected a number");
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
      lo.overrides.push_back({name, buf, sf + ": parameters." + name});
    }
  run.vehicle = vehicles::load_vehicle(model, lo);
  render::SceneOptions so;
  so.model_file = model.string();
  so.wheel_radius = wheel_radius(run.vehicle);
  run.scene = std::make_unique<render::Scene>(*run.vehicle.model, run.vehicle.visuals, so);
  run.signals = render::read_table(dir / "timeseries.csv");
  run.states = render::read_table(dir / "states.csv");
  // The road surface: the heights the wheels saw, for a run with a road: section (scrolling
  // at its speed under a model without a forward coordinate) or of a model that drives; else
  // a pad under each tyre (a four-post rig: the road inputs are per-wheel tables).
  if (j.contains("road") && j["road"].is_object()) {
    const auto& sp = j["road"].contains("speed") ? j["road"]["speed"] : nlohmann::ordered_json();
    if (sp.is_number()) {
      run.road_speed = {{0.0, sp.get<double>()}};
    } else if (sp.is_object() && sp.contains("table") && sp["table"].is_array()) {
      for (const auto& r : sp["table"])
        if (r.is_array() && r.size() == 2 && r[0].is_number() && r[1].is_number())
          run.road_speed.emplace_back(r[0].get<double>(), r[1].get<double>());
    }
    run.scene->set_road(run.scene->road_from_states(run.states, run.road_speed));
  } else if (!run.scene->travel_dofs().empty()) {
    run.scene->set_road(run.scene->road_from_states(run.states, {}));
  }
  run.units = summary.units;
  run.label = summary.label;
  return run;
}

void parse_size(const std::string& s, const std::string& what, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 ||
      h < 16 || w > 8192 || h > 8192 || w % 2 || h % 2)
    throw std::runtime_error(what + " \"" + s +
                             "\": expected WIDTHxHEIGHT with even numbers from 16 to 8192, e.g. 1280x720");
  width = w;
  height = h;
}

double wheel_radius(const vehicles::Vehicle& v) {
  const auto* r = v.find_parameter("r");
  return r && r->value > 0 ? r->value : 0.3;
}

namespace {

std::string columns_after_time(const render::Table& t) {
  std::string s;
  for (std::size_t i = 1; i < t.columns.size(); ++i) s += (i > 1 ? ", " : "") + t.columns[i];
  return s;
}

// A `kind: psd` plot (docs/file-formats.md#plots): the Welch PSD of each signal over the rows
// at or after `from`, for every run, written as FILE.csv into the run's directory (columns
// frequency_hz and the signals; bins with no power as NaN, which the log axes leave out).
// Points the runs' PlotRun entries at the CSVs and returns the x-axis label that says how the
// spectra were estimated.
std::string write_psd_data(const scenarios::PlotSpec& p, double from,
                           const std::vector<fs::path>& run_dirs,
                           std::vector<render::PlotRun>& runs, std::vector<fs::path>& written) {
  std::vector<bool> has_power(p.signals.size(), false);
  std::string how;
  for (std::size_t r = 0; r < run_dirs.size(); ++r) {
    const render::Table t = render::read_table(runs[r].csv);
    std::size_t first = 0;
    while (first < t.rows.size() && t.rows[first][0] < from - 1e-9) ++first;
    const std::size_t m = t.rows.size() - first;
    if (m < 16)
      throw std::runtime_error(runs[r].csv.string() + ": " + std::to_string(m) +
                               " rows at or after t = " + short_number(from) +
                               " s; a PSD needs at least 16 (lower 'from' or 'output.dt')");
    const double t0 = t.rows[first][0], dt = (t.rows.back()[0] - t0) / static_cast<double>(m - 1);
    for (std::size_t i = first + 1; i < t.rows.size(); ++i)
      if (std::abs(t.rows[i][0] - t.rows[i - 1][0] - dt) > 1e-3 * dt)
        throw std::runtime_error(runs[r].csv.string() + ": the rows from t = " + short_number(t0) +
                                 " s are not evenly spaced (at t = " + short_number(t.rows[i][0]) +
                                 " s); a PSD needs a constant output.dt");
    const int seg = static_cast<int>(std::lround(p.segment / dt));
    std::vector<scenarios::Spectrum> spectra;
    for (const auto& s : p.signals) {
      const int c = t.find(s);
      if (c <= 0)
        throw std::runtime_error(runs[r].csv.string() + ": no signal '" + s +
                                 "'; recorded signals: " + columns_after_time(t));
      std::vector<double> x(m);
      for (std::size_t i = 0; i < m; ++i) x[i] = t.rows[first + i][static_cast<std::size_t>(c)];
      spectra.push_back(scenarios::welch_psd(x, dt, seg));
    }
    const auto& sp = spectra.front();
    std::ostringstream os;
    os << "frequency_hz";
    for (const auto& s : p.signals) os << "," << s;
    os << "\n";
    char buf[40];
    for (std::size_t k = 1; k < sp.frequency.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.10g", sp.frequency[k]);
      os << buf;
      for (std::size_t j = 0; j < spectra.size(); ++j) {
        const double v = spectra[j].psd[k];
        if (v > 0) has_power[j] = true;
        std::snprintf(buf, sizeof buf, v > 0 ? ",%.10g" : ",NaN", v);
        os << buf;
      }
      os << "\n";
    }
    const fs::path csv = run_dirs[r] / (p.file + ".csv");
    fs::create_directories(csv.parent_path());
    files::AtomicFile::write(csv, os.str());
    written.push_back(csv);
    runs[r].csv = csv;
    if (r == 0)
      how = "frequency [Hz]   (Welch: Hann windows of " + short_number(sp.segment_samples * dt) +
            " s, 50 % overlap, " + std::to_string(sp.segments) +
            (sp.segments == 1 ? " segment" : " segments") + ", from t = " + short_number(t0) +
            " s)";
  }
  for (std::size_t j = 0; j < p.signals.size(); ++j)
    if (!has_power[j])
      throw std::runtime_error("signal '" + p.signals[j] +
                               "' is constant from t = " + short_number(from) +
                               " s in every run: its PSD is zero and has no place on "
                               "logarithmic axes");
  return how;
}

}  // namespace

std::vector<fs::path> write_scenario_outputs(const scenarios::Scenario& sc,
                                             const std::vector<fs::path>& run_dirs) {
  std::vector<fs::path> written;
  const std::string file = sc.file.string();
  for (std::size_t i = 0; i < sc.plots.size(); ++i) {
    const auto& p = sc.plots[i];
    render::PlotOptions po;
    po.file = run_dirs.front() / p.file;
    po.signals = p.signals;
    po.title = p.title;
    po.width = p.width;
    po.height = p.height;
    std::vector<render::PlotRun> runs;
    for (const auto& d : run_dirs) runs.push_back(plot_run(d, runs.empty() ? &po.units : nullptr));
    std::vector<fs::path> data;
    try {
      if (p.kind == scenarios::PlotSpec::Kind::Psd) {
        po.x_label =
            write_psd_data(p, p.from >= 0 ? p.from : sc.metrics.from, run_dirs, runs, data);
        po.x_column = "frequency_hz";
        po.log_x = po.log_y = true;
        for (auto& [name, unit] : po.units) unit = scenarios::psd_unit(unit);
        for (const auto& s : p.signals)
          if (!po.units.count(s)) po.units[s] = scenarios::psd_unit("");
      }
      render::write_plot(runs, po);
    } catch (const std::exception& e) {
      throw std::runtime_error(file + ":" + std::to_string(p.line) + ": key 'plots[" +
                               std::to_string(i) + "]': " + e.what());
    }
    written.push_back(po.file);
    written.insert(written.end(), data.begin(), data.end());
  }
  if (sc.render.present) {
    const auto& rs = sc.render;
    try {
      std::vector<LoadedRun> runs;
      for (const auto& d : run_dirs) runs.push_back(load_run(d));
      for (const auto& s : rs.signals)
        if (runs.front().signals.find(s) < 1)
          throw std::runtime_error("render.signals: '" + s + "' is not a recorded signal of the run");
      render::MovieOptions mo;
      mo.width = rs.width;
      mo.height = rs.height;
      mo.fps = rs.fps;
      mo.view.camera = render::parse_camera(rs.camera);
      mo.view.exaggeration = rs.exaggerate;
      mo.overlay_signals = rs.signals;
      mo.overlay_degrees = rs.degrees;
      mo.video = run_dirs.front() / rs.video;
      if (!rs.frames.empty()) mo.frames_dir = run_dirs.front() / rs.frames;
      std::vector<render::RunView> views;
      for (const auto& r : runs) views.push_back(r.view());
      render::make_movie(views, mo);
      written.push_back(mo.video);
      if (!rs.frames.empty()) written.push_back(mo.frames_dir);
    } catch (const std::exception& e) {
      throw std::runtime_error(file + ":" + std::to_string(rs.line) + ": key 'render': " + e.what());
    }
  }
  return written;
}

}  // namespace vsim::app
