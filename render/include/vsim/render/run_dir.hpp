// A run directory written by `vsim run`: summary.json (label, units, model file, parameter
// values, statistics, ride block), timeseries.csv and states.csv. Shared by the renderer's
// commands (render, plot, the scenario's outputs) and the report page.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vsim::render {

struct RunSummary {
  std::filesystem::path dir;
  nlohmann::ordered_json json;               ///< summary.json as written
  std::string label;                         ///< "label", else the directory's name
  std::map<std::string, std::string> units;  ///< signal -> unit
};

/// Reads DIR/summary.json. Errors name the directory or file and what was expected.
RunSummary read_run_summary(const std::filesystem::path& dir);

/// The compare runs of a run: its subdirectories that hold a summary.json, sorted by name
/// (`vsim run` writes a scenario's compare run into OUT/<label>/).
std::vector<std::filesystem::path> compare_runs(const std::filesystem::path& dir);

}  // namespace vsim::render
