// vsim render RUN_DIR_OR_SCENARIO [RUN_DIR2]: a video (and/or PNG frames) of one run, or of two
// runs side by side.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "render_common.hpp"

namespace vsim::app {

namespace fs = std::filesystem;

void add_render_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string camera, size, frames, out, signals, labels, angles;
    int fps = 0;
    double exaggerate = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("render", render_command_description());
  cmd->add_option("RUN", opt->inputs,
                  "run directories (from vsim run: summary.json, timeseries.csv, states.csv), or "
                  "one scenario file (.yaml)")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--camera", opt->camera,
                  "side (squat/dive; default), rear (roll/warp), three-quarter, or follow "
                  "(tracks the body)")
      ->check(CLI::IsMember(scenarios::camera_names()));
  cmd->add_option("--fps", opt->fps, "frames per second (default 30)")->check(CLI::Range(1, 240));
  cmd->add_option("--size", opt->size, "video size WIDTHxHEIGHT, even numbers (default 1280x720)");
  cmd->add_option("--exaggerate", opt->exaggerate,
                  "motion exaggeration K about the nominal pose: q is drawn as K q (render "
                  "only; shown on screen; default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--signals", opt->signals, "signals shown in the overlay, comma-separated");
  cmd->add_option("--angles", opt->angles,
                  "overlay angles (rad, rad/s, rad/s^2 signals) in deg or rad (default: the "
                  "scenario's render.angles, else rad)")
      ->check(CLI::IsMember({"deg", "rad"}));
  cmd->add_option("--labels", opt->labels, "panel labels, comma-separated (default: each run's label)");
  cmd->add_option("--frames", opt->frames, "also write PNG frames DIR/frame_00000.png ...");
  cmd->add_option("-o,--output", opt->out,
                  "video file (default: FIRST_RUN/video.mp4 unless only --frames is given)");
  cmd->callback([opt]() {
    std::vector<fs::path> dirs;
    scenarios::RenderSpec spec;  // defaults, or the scenario's render: section
    if (opt->inputs.size() == 1 && fs::is_regular_file(opt->inputs[0])) {
      const auto sc = scenarios::load_scenario(opt->inputs[0]);
      if (sc.render.present) spec = sc.render;
      scenarios::RunOptions ro;
      ro.quiet = true;
      dirs = run_with_compare(sc, ro, nullptr);
      for (const auto& d : dirs) std::printf("ran %s -> %s\n", sc.name.c_str(), d.string().c_str());
    } else {
      for (const auto& i : opt->inputs) {
        if (fs::is_regular_file(i))
          throw std::runtime_error(i + ": expected run directories when rendering two runs (or "
                                   "a single scenario file)");
        dirs.emplace_back(i);
      }
    }
    render::MovieOptions mo;
    mo.width = spec.width;
    mo.height = spec.height;
    mo.fps = spec.fps;
    if (!opt->size.empty()) parse_size(opt->size, "--size", mo.width, mo.height);
    if (opt->fps > 0) mo.fps = opt->fps;
    mo.view.camera = render::parse_camera(opt->camera.empty() ? spec.camera : opt->camera);
    mo.view.exaggeration = opt->exaggerate > 0 ? opt->exaggerate : spec.exaggerate;
    mo.overlay_signals = opt->signals.empty() ? spec.signals : split_list(opt->signals);
    mo.overlay_degrees = opt->angles.empty() ? spec.degrees : opt->angles == "deg";
    if (!opt->out.empty()) mo.video = opt->out;
    else if (opt->frames.empty()) mo.video = dirs.front() / spec.video;
    if (!opt->frames.empty()) mo.frames_dir = opt->frames;

    std::vector<LoadedRun> runs;
    for (const auto& d : dirs) runs.push_back(load_run(d));
    const auto labels = split_list(opt->labels);
    if (!labels.empty() && labels.size() != runs.size())
      throw std::runtime_error("--labels: expected " + std::to_string(runs.size()) +
                               " labels, one per run, found " + std::to_string(labels.size()));
    for (std::size_t i = 0; i < labels.size(); ++i) runs[i].label = labels[i];
    for (const auto& s : mo.overlay_signals)
      if (runs.front().signals.find(s) < 1)
        throw std::runtime_error("--signals: '" + s + "' is not recorded in " +
                                 runs.front().signals.file.string());
    std::vector<render::RunView> views;
    for (const auto& r : runs) views.push_back(r.view());
    const int frames = render::make_movie(views, mo);
    std::printf("rendered %d frames (%dx%d, %d fps, camera %s, motion x%g)\n", frames, mo.width,
                mo.height, mo.fps, render::camera_name(mo.view.camera), mo.view.exaggeration);
    if (!mo.video.empty()) std::printf("written: %s\n", mo.video.string().c_str());
    if (!mo.frames_dir.empty())
      std::printf("written: %s/frame_00000.png ... frame_%05d.png\n", mo.frames_dir.string().c_str(),
                  frames - 1);
  });
}

}  // namespace vsim::app
