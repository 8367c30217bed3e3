#include "run_common.hpp"

#include <system_error>

namespace vsim::app {

namespace fs = std::filesystem;

std::vector<fs::path> run_with_compare(const scenarios::Scenario& sc,
                                       const scenarios::RunOptions& ro,
                                       std::vector<scenarios::RunResult>* results) {
  std::vector<fs::path> dirs;
  // --params replaces the parameter set, so the file's label would mislabel the run.
  scenarios::Scenario main = sc;
  if (!ro.parameter_set.empty()) main.label = ro.parameter_set;
  const auto r = scenarios::run_scenario(main, ro);
  dirs.push_back(r.out_dir);
  if (results) results->push_back(r);
  if (sc.compare.present) {
    scenarios::Scenario c = sc;
    c.label = sc.compare.label;
    if (!sc.compare.parameter_set.empty())
      c.parameter_set = sc.compare.parameter_set;
    else if (!ro.parameter_set.empty())
      c.parameter_set = ro.parameter_set;
    c.parameters.insert(c.parameters.end(), sc.compare.parameters.begin(),
                        sc.compare.parameters.end());
    c.parameter_lines.insert(c.parameter_lines.end(), sc.compare.parameter_lines.begin(),
                             sc.compare.parameter_lines.end());
    if (sc.compare.controller_set) c.controller = sc.compare.controller;
    scenarios::RunOptions cro = ro;
    cro.parameter_set.clear();
    cro.out_dir = r.out_dir / sc.compare.label;
    scenarios::RunResult rc;
    try {
      rc = scenarios::run_scenario(c, cro);
    } catch (...) {
      // The command failed as a whole: the main run's files must not stay behind as if it had
      // succeeded (e.g. a controller plug-in failing only in the compare run).
      std::error_code ec;
      for (const auto& f : {r.timeseries, r.states, r.summary}) fs::remove(f, ec);
      throw;
    }
    dirs.push_back(rc.out_dir);
    if (results) results->push_back(rc);
  }
  return dirs;
}

}  // namespace vsim::app
