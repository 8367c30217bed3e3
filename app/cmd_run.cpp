// vsim run SCENARIO: integrate a scenario and write its results.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "module.hpp"
#include "run_common.hpp"
#include "vsim/scenarios/scenario.hpp"

namespace vsim::app {

void add_run_command(CLI::App& app) {
  struct Options {
    std::string scenario, out, params;
    std::vector<std::string> sets;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run a scenario; writes DIR/timeseries.csv, "
                                        "DIR/states.csv and DIR/summary.json, and the plots and "
                                        "video its plots:/render: sections ask for. A scenario's "
                                        "controller: FILE runs that controller in the loop (its "
                                        "states integrated with the vehicle, its commands and "
                                        "ctrl: states as signals); compare: {label: passive, "
                                        "controller: none} adds the passive twin");
  cmd->add_option("SCENARIO", opt->scenario, "scenario file (.yaml)")->required();
  cmd->add_option("--out,-o", opt->out, "output directory (default: runs/<scenario name>)");
  cmd->add_option("--params", opt->params, "parameter set, replacing the scenario's parameter_set");
  cmd->add_option("--set", opt->sets,
                  "override a model parameter: name=value, applied after the scenario's "
                  "parameters (repeatable)");
  cmd->callback([opt, cmd]() {
    if (cmd->count("--out") > 0 && opt->out.empty())
      throw CLI::ValidationError("--out: expected a directory, found an empty string");
    const auto sc = scenarios::load_scenario(opt->scenario);
    scenarios::RunOptions ro;
    ro.out_dir = opt->out.empty() ? std::filesystem::path("runs") / sc.name
                                  : std::filesystem::path(opt->out);
    // Checked before the run; the earlier outputs come back if anything below fails.
    RunOutputs outputs(sc, ro.out_dir);
    outputs.begin();
    ro.parameter_set = opt->params;
    ro.overrides = parse_sets(opt->sets);
    std::vector<scenarios::RunResult> results;
    const auto dirs = run_with_compare(sc, ro, &results);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      std::printf("%s%s: %.6g s simulated in %.3f s wall (%ld steps, %ld rows)\n",
                  sc.name.c_str(), i ? (" (compare: " + sc.compare.label + ")").c_str() : "",
                  r.end_time, r.wall_time, r.stats.steps, r.rows);
      // rms (and rms_wk, ISO 2631-1 weighted, for accelerations) over metrics.from .. end.
      std::printf("  %-14s %-8s %13s %9s %13s %9s %13s %12s %12s\n", "signal", "unit", "min",
                  "at [s]", "max", "at [s]", "final", "rms", "rms_wk");
      for (const auto& s : r.signals) {
        std::printf("  %-14s %-8s %13.6g %9.4g %13.6g %9.4g %13.6g %12.6g", s.name.c_str(),
                    s.unit.c_str(), s.min, s.t_min, s.max, s.t_max, s.final, s.rms);
        if (s.weighted)
          std::printf(" %12.6g\n", s.rms_wk);
        else
          std::printf("\n");
      }
      // Events of the scenario's `when:` that fired (docs/file-formats.md#events-when).
      for (const auto& e : r.events)
        std::printf("  event when[%d] (line %d) at t = %.9g s: %s\n", e.index,
                    sc.events[static_cast<std::size_t>(e.index)].line, e.time, e.what.c_str());
      std::printf("written: %s\n         %s\n         %s\n", r.timeseries.string().c_str(),
                  r.states.string().c_str(), r.summary.string().c_str());
    }
    // Plots and videos through the render module, loaded only for scenarios that ask for them.
    if (!sc.plots.empty() || sc.render.present) module_scenario_outputs(opt->scenario, dirs);
    outputs.commit();
  });
}

}  // namespace vsim::app
