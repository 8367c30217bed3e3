// Scenario files (YAML): which model, which parameters, which inputs over time, how long, what
// to record. See docs/file-formats.md#scenario-files.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vsim/core/signal.hpp"
#include "vsim/files/error.hpp"
#include "vsim/core/simulator.hpp"

namespace vsim::scenarios {

/// A user-facing scenario error; what() names the file, line, key and what was expected.
class ScenarioError : public files::FileError {
 public:
  using files::FileError::FileError;
};

struct InputSpec {
  std::string name;
  std::string kind;  ///< constant, step, ramp or table
  core::PiecewiseLinear signal;
  int line = 0;
};

/// The `render:` section: a video of the run (and of the `compare` run beside it). The
/// renderer itself lives in render/; these are the settings as written in the file.
struct RenderSpec {
  bool present = false;
  std::string camera = "side";       ///< side, rear, three-quarter or follow
  int fps = 30;
  int width = 1280, height = 720;
  double exaggerate = 1.0;           ///< motion exaggeration about the nominal pose
  std::vector<std::string> signals;  ///< shown in the overlay; empty: none
  std::string video = "video.mp4";   ///< relative to the run directory
  std::string frames;                ///< PNG frame directory (relative to the run dir), or none
  int line = 0;
};

/// One entry of `plots:`: signals over time, one panel each, every run overlaid.
struct PlotSpec {
  std::string file;                  ///< PNG, relative to the run directory
  std::vector<std::string> signals;
  std::string title;
  int width = 1000, height = 0;      ///< height 0: 300 px per panel
  int line = 0;
};

/// The `compare:` section: the same scenario run again with other parameters, shown beside
/// (video) and over (plots, dashed) the main run.
struct CompareSpec {
  bool present = false;
  std::string label;                 ///< also the subdirectory of the run directory
  std::string parameter_set;
  std::vector<std::pair<std::string, std::string>> parameters;
  std::vector<int> parameter_lines;
  /// `controller:` in the compare section: replaces the main run's controller (an empty path
  /// is `controller: none`, the passive twin).
  bool controller_set = false;
  std::filesystem::path controller;
  int line = 0;
};

struct Scenario {
  std::filesystem::path file;        ///< the scenario file
  std::filesystem::path model;       ///< resolved model path
  std::string name, description;
  std::string parameter_set;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< overrides, in file order
  std::vector<int> parameter_lines;  ///< line of each entry of `parameters`
  double duration = 0.0;
  double output_dt = 0.0;
  std::vector<std::string> signals;  ///< empty: every model output
  std::vector<InputSpec> inputs;
  std::map<std::string, double> initial_positions, initial_velocities;  ///< by coordinate
  std::map<std::string, int> initial_position_lines, initial_velocity_lines;
  bool initial_equilibrium = false;  ///< `initial: equilibrium`
  core::SolverOptions solver;
  std::string label;                 ///< the main run's name in videos and plots
  RenderSpec render;
  std::vector<PlotSpec> plots;
  CompareSpec compare;
  /// `controller:` a controller file (resolved against the scenario's folder) in the loop;
  /// empty: passive (`controller: none` or no key).
  std::filesystem::path controller;
  int controller_line = 0;
  /// `allow_other_model: true` runs a controller whose `model:` names another model.
  bool allow_other_model = false;
  int signals_line = 0, inputs_line = 0, initial_line = 0, model_line = 0;
};

Scenario load_scenario(const std::filesystem::path& file);
/// As load_scenario, from text; relative model paths resolve against `base_dir`.
Scenario load_scenario_from_string(const std::string& yaml, const std::string& display_name,
                                   const std::filesystem::path& base_dir);

struct RunOptions {
  std::filesystem::path out_dir;  ///< empty: runs/<scenario name>
  std::string parameter_set;      ///< overrides the scenario's parameter_set when not empty
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set, after the scenario's
  bool quiet = false;
};

/// Names of the camera presets a `render:` section may choose.
inline const std::vector<std::string>& camera_names() {
  static const std::vector<std::string> names = {"side", "rear", "three-quarter", "follow"};
  return names;
}

struct SignalSummary {
  std::string name, unit;
  double min = 0, t_min = 0, max = 0, t_max = 0, final = 0;
};

struct RunResult {
  std::filesystem::path out_dir, timeseries, summary, states;
  std::vector<SignalSummary> signals;
  long rows = 0;
  double wall_time = 0.0;
  core::SolverStats stats;
};

/// Runs the scenario and writes out_dir/timeseries.csv, out_dir/states.csv (time, every joint
/// coordinate and every input, for the renderer) and out_dir/summary.json. Rows are
/// streamed; files appear only when the run succeeded (written under temporary names first).
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace vsim::scenarios
