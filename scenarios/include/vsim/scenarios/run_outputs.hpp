// A scenario and its compare: run, and the transaction of their output files: shared by
// vsim run, vsim render and the Python module (docs/python.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {

/// Runs the scenario, and its `compare:` run into OUT/<label> if it has one. Returns the run
/// directories, main first.
std::vector<std::filesystem::path> run_with_compare(const Scenario& sc, const RunOptions& ro,
                                                    std::vector<RunResult>* results);

/// Everything `vsim run` writes (the results of the run and of its compare: twin, the plots,
/// the video and its frames), as one transaction (docs/reliability.md):
///  - the constructor refuses, before anything runs, output names that collide with each
///    other (a plot named timeseries.csv) or are not plain files (".", a directory);
///  - begin() moves the earlier outputs of the same names aside;
///  - commit() drops them once every output is written; without commit() (an error, or
///    SIGINT/SIGTERM through files::Cleanup) the new files are removed and the earlier ones
///    put back, so the output directory is as it was.
class RunOutputs {
 public:
  RunOutputs(const Scenario& sc, const std::filesystem::path& out_dir);
  ~RunOutputs();
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  void begin();
  void commit();

 private:
  struct Target {
    std::filesystem::path path, backup;
    bool directory = false, had_backup = false;
    int ticket = -1;
  };
  void add(const std::filesystem::path& rel, bool directory, const std::string& where);
  std::filesystem::path dir_;
  std::vector<Target> targets_;
  std::vector<std::filesystem::path> created_dirs_;
  std::vector<int> dir_tickets_;
  bool begun_ = false, committed_ = false;
};

}  // namespace vsim::scenarios
