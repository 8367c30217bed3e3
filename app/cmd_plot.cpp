// vsim plot RUN_DIR [RUN_DIR2 ...] --signals a,b: signals over time, runs overlaid.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "render_common.hpp"

namespace vsim::app {

void add_plot_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> runs;
    std::string signals, out, size, title, labels;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("plot", plot_command_description());
  cmd->add_option("RUN", opt->runs, "run directories written by vsim run")->required();
  cmd->add_option("--signals", opt->signals, "signals to plot, comma-separated")->required();
  cmd->add_option("-o,--output", opt->out, "PNG file (default: FIRST_RUN/plot.png)");
  cmd->add_option("--size", opt->size, "WIDTHxHEIGHT (default: 1000 wide, 300 px per signal)");
  cmd->add_option("--title", opt->title, "title above the panels");
  cmd->add_option("--labels", opt->labels, "legend labels, comma-separated (default: each run's label)");
  cmd->callback([opt]() {
    render::PlotOptions po;
    po.signals = split_list(opt->signals);
    if (po.signals.empty()) throw std::runtime_error("--signals: expected at least one signal name");
    po.title = opt->title;
    if (!opt->size.empty()) parse_size(opt->size, "--size", po.width, po.height);
    std::vector<render::PlotRun> runs;
    for (const auto& d : opt->runs) runs.push_back(plot_run(d, runs.empty() ? &po.units : nullptr));
    const auto labels = split_list(opt->labels);
    if (!labels.empty() && labels.size() != runs.size())
      throw std::runtime_error("--labels: expected " + std::to_string(runs.size()) +
                               " labels, one per run, found " + std::to_string(labels.size()));
    for (std::size_t i = 0; i < labels.size(); ++i) runs[i].label = labels[i];
    po.file = opt->out.empty() ? std::filesystem::path(opt->runs.front()) / "plot.png"
                               : std::filesystem::path(opt->out);
    render::write_plot(runs, po);
    std::printf("written: %s\n", po.file.string().c_str());
  });
}

}  // namespace vsim::app
