// vsim report RUN_DIR [-o report.html]: one self-contained HTML page for a run and its
// compare runs (vsim/render/report.hpp). Needs gnuplot only when the run has no plots.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "vsim/render/report.hpp"

namespace vsim::app {

void add_report_command(CLI::App& app) {
  struct Options {
    std::string run, out;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "report",
      "Write one self-contained HTML page for a run directory and its compare runs (the "
      "subdirectories with a summary.json): the runs, the summary table (with the ride figures "
      "when present), the plots, the video, the model's parameter table and the scenario text. "
      "Plots and video are embedded as data URIs, so the page opens from the file alone.");
  cmd->add_option("RUN_DIR", opt->run, "run directory written by vsim run")->required();
  cmd->add_option("-o,--output", opt->out, "HTML file (default: RUN_DIR/report.html)");
  cmd->callback([opt]() {
    render::ReportOptions ro;
    ro.run_dir = opt->run;
    ro.output = opt->out;
    const render::ReportResult r = render::write_report(ro);
    std::printf("written: %s (%zu run%s, %zu plot%s, %s)\n", r.file.string().c_str(), r.runs.size(),
                r.runs.size() == 1 ? "" : "s", r.images.size(), r.images.size() == 1 ? "" : "s",
                r.video.empty() ? "no video" : ("video " + r.video.filename().string()).c_str());
  });
}

}  // namespace vsim::app
