// Shared by vsim run and vsim render: a scenario and its compare: run.
#pragma once

#include <filesystem>
#include <vector>

#include "vsim/scenarios/scenario.hpp"

namespace vsim::app {

/// Runs the scenario, and its `compare:` run into OUT/<label> if it has one. Returns the run
/// directories, main first.
std::vector<std::filesystem::path> run_with_compare(const scenarios::Scenario& sc,
                                                    const scenarios::RunOptions& ro,
                                                    std::vector<scenarios::RunResult>* results);

}  // namespace vsim::app
