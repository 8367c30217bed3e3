// A linearisation problem: the vehicle, the operating point (equilibrium, nominal, or a file),
// the channels and, for the closed loop, the controller bound to the model. What vsim
// linearise, modes, freqresp, passivity and design share; no command-line types here (the app
// maps its options onto LinearProblemSpec).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vsim/controllers/controller.hpp"
#include "vsim/core/equilibrium.hpp"
#include "vsim/lti/state_space.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::analysis {

struct LinearProblemSpec {
  std::string model;                     ///< model file (.urdf)
  std::string parameter_set;             ///< may be empty
  std::vector<vehicles::Override> sets;  ///< parameter overrides
  /// "equilibrium" (static equilibrium for the operating inputs), "nominal" (the nominal
  /// configuration at rest) or an operating-point file (read_operating_point).
  std::string at = "equilibrium";
  std::vector<std::string> operating_inputs;  ///< "name=value": operating input values
  std::vector<std::string> inputs, outputs;   ///< channel names; empty: all the model declares
  std::string controller;                     ///< controller file: the closed loop; may be empty
  /// How errors name `inputs` and `outputs`: the command line's options by default; the Python
  /// module's keywords, a sweep file's keys.
  std::string inputs_key = "--inputs", outputs_key = "--outputs";
};

struct LinearProblem {
  vehicles::Vehicle vehicle;
  core::OperatingPoint point;
  std::string point_description;  ///< "equilibrium", "nominal" or the file
  std::vector<int> inputs, outputs;
  /// The controller in the loop, or null. Its commanded inputs are not among `inputs` when
  /// the spec gave no inputs (core::linearise refuses them when named).
  std::shared_ptr<controllers::LoopController> controller;
};

/// Loads the vehicle, finds the operating point, selects the channels and binds the
/// controller. Errors (std::runtime_error and the loaders' errors) name the option or file,
/// what was given and what the model has.
LinearProblem prepare_linear_problem(const LinearProblemSpec& spec);

/// core::linearise of the problem (the closed loop with a controller).
lti::StateSpace linearise(const LinearProblem& p);

/// Reads an operating-point file (YAML or JSON): {positions: {coordinate: value},
/// velocities: {...}, inputs: {input: value}} into op (entries not named keep their values).
/// Errors name the file, the line and the key.
void read_operating_point(const std::string& file, const core::Model& model,
                          core::OperatingPoint& op);

}  // namespace vsim::analysis
