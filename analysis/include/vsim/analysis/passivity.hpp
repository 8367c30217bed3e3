// The passivity test of the thesis (Ch. 2.1-2.2, App. A.2; spec analysis.md §2): can a passive
// suspension be hard to the load ports and soft to the road ports at once? Form the mixed
// immittance from the hard model's load columns and the soft model's road columns, turn it into
// the admittance Y of the ports, and look for negative eigenvalues of Y(jw) + Y(jw)^*. A
// negative eigenvalue at any frequency means no passive network realises the combination.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/lti/state_space.hpp"

namespace vsim::analysis {

/// A load port: a force (or moment) input and the displacement (or angle) output it works on;
/// the port velocity is s times the output.
struct LoadPort {
  std::string force_input, displacement_output;
};

/// A road port: the contact force output and the road height input; the port velocity is s zr.
struct RoadPort {
  std::string force_output, road_input;
};

struct PassivityResult {
  std::vector<std::string> ports;  ///< load ports, then road ports ("Fs/zs", "Fr/zr", ...)
  std::vector<double> omega;       ///< rad/s
  Eigen::MatrixXd eigenvalues;     ///< omega.size() x ports, ascending in each row
  double min_eigenvalue = 0.0, omega_at_min = 0.0;
  /// No negative eigenvalue (beyond rounding, 1e-9 of the largest magnitude) anywhere.
  bool positive_real_on_grid = true;
};

/// The inputs and outputs both linear models must have, in the order the functions below expect:
/// inputs = load forces then road heights, outputs = load displacements then road forces.
std::vector<std::string> passivity_inputs(const std::vector<LoadPort>& loads,
                                          const std::vector<RoadPort>& roads);
std::vector<std::string> passivity_outputs(const std::vector<LoadPort>& loads,
                                           const std::vector<RoadPort>& roads);

/// Admittance Y(jw) mapping [v_load; v_road] to [F_load; F_road] (analysis.md §2.2 step 3).
/// `hard` and `soft` are linearised with passivity_inputs/passivity_outputs.
Eigen::MatrixXcd port_admittance(const lti::StateSpace& hard, const lti::StateSpace& soft,
                                 std::size_t n_load, double omega);

PassivityResult passivity_test(const lti::StateSpace& hard, const lti::StateSpace& soft,
                               const std::vector<LoadPort>& loads,
                               const std::vector<RoadPort>& roads,
                               const std::vector<double>& omega);

/// A passivity spec file (docs/analysis.md §2): the model, its hard and soft parameter sets,
/// the ports and the frequency grid.
struct PassivitySpec {
  std::string name, model, hard, soft;  ///< model resolved against the spec's folder
  std::vector<LoadPort> loads;
  std::vector<RoadPort> roads;
  double from = 1e-2, to = 1e3;
  int points = 100;
  /// Where each value was read, for the errors of passivity_model: the spec file as given,
  /// the lines of model, hard and soft, and of each port's entry (load_ports[i], road_ports[i]).
  std::string file;
  int model_line = 0, hard_line = 0, soft_line = 0;
  std::vector<int> load_lines, road_lines;
};

/// Reads a passivity spec; errors (std::runtime_error) name the file, the line and the key.
PassivitySpec read_passivity_spec(const std::string& file);

/// The model with parameter set `set`, linearised about its static equilibrium with the
/// spec's passivity_inputs/passivity_outputs.
lti::StateSpace passivity_model(const PassivitySpec& spec, const std::string& set);

/// passivity_test of the spec: hard model for the loads, soft model for the road.
PassivityResult passivity_test(const PassivitySpec& spec);

}  // namespace vsim::analysis
