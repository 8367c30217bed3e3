// What `vsim ride` computes (docs/ride.md), as a library call so that the command and the
// `ride:` cases of `vsim sweep` share it: the model's road wheels, the linear model from their
// road inputs to the outputs (open or closed loop), and the RMS figures over an ISO 8608 road.
#pragma once

#include <string>
#include <vector>

#include "vsim/analysis/linear_problem.hpp"
#include "vsim/scenarios/ride_frequency.hpp"
#include "vsim/scenarios/road_input.hpp"

namespace vsim::analysis {

/// "iso8608:C": the class's road with the default band (0.011 to 2.83 cycles/m). Throws
/// std::invalid_argument saying what was expected.
scenarios::Iso8608 parse_iso8608_road(const std::string& text);

struct RideLinear {
  LinearProblem problem;
  std::vector<scenarios::RoadWheel> wheels;
  lti::StateSpace model;                       ///< inputs: the wheels' road inputs
  std::vector<std::string> units;              ///< one per output
  std::vector<scenarios::RideFigure> figures;  ///< one per output
};

/// `spec.inputs` is replaced by the road inputs of the model's wheels (their contact points at
/// the nominal configuration); `spec.outputs` empty means every output.
RideLinear ride_linear(LinearProblemSpec spec, const scenarios::Iso8608& road, double speed,
                       scenarios::RideSpectrum* spectrum = nullptr);

}  // namespace vsim::analysis
