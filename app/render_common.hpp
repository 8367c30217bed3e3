// Shared by vsim render, plot and run: loading a run directory (summary.json names the model
// file and every parameter value) for the renderer, and the scenario's compare/plots/render
// sections.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "run_common.hpp"
#include "vsim/files/list.hpp"
#include "vsim/render/movie.hpp"
#include "vsim/render/plot.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::app {

/// A finished run, loaded for rendering or plotting.
struct LoadedRun {
  std::filesystem::path dir;
  vehicles::Vehicle vehicle;
  std::unique_ptr<render::Scene> scene;
  render::Table states, signals;
  std::map<std::string, std::string> units;  ///< signal -> unit, from summary.json
  std::string label;                         ///< summary.json "label", else the directory name
  std::vector<std::pair<double, double>> road_speed;  ///< the road: section's speed (t, v)
  render::RunView view() const;
};

/// Reads DIR/summary.json, DIR/timeseries.csv and DIR/states.csv and reloads the model with
/// the recorded parameter values. Errors name the file and what was expected.
LoadedRun load_run(const std::filesystem::path& dir);
/// Only summary.json's units and label and the timeseries.csv path (for plots).
render::PlotRun plot_run(const std::filesystem::path& dir, std::map<std::string, std::string>* units);

using files::split_list;  // "a,b,c" -> {a, b, c}
/// "WxH" with even numbers from 16 to 8192; `what` names the option in the error.
void parse_size(const std::string& s, const std::string& what, int& width, int& height);

/// The wheel radius for default tyre shapes: the model's parameter `r`, else 0.3 m.
double wheel_radius(const vehicles::Vehicle& v);

/// Writes the scenario's plots: and render: outputs for its runs; returns the files written.
std::vector<std::filesystem::path> write_scenario_outputs(
    const scenarios::Scenario& sc, const std::vector<std::filesystem::path>& run_dirs);

}  // namespace vsim::app
