// Checks and inputs of the design chain (vsim design): the rows of M for U2, the annihilation
// U2 T = 0 over frequency, the loop-shaping weight W1 given as text, a YAML block or a
// controller file, and the checks of K = K1 U2 against the linearised plant.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vsim/controllers/controller_file.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::analysis {

/// The measurements that form the square block M of U2 (analysis.md 5.2), one per road input:
/// those named in `pivot`, or (when it is empty) the first measurements whose name ends in
/// "_ddot". Indices into `measurements`. Errors (std::runtime_error) start with "--pivot".
std::vector<int> structure_pivot(const std::vector<std::string>& measurements,
                                 std::size_t num_road_inputs,
                                 const std::vector<std::string>& pivot);

/// max over the grid of ||U(jw) T(jw)|| / (||U(jw)|| ||T(jw)||), and the frequency where it is.
std::pair<double, double> annihilation_residual(const lti::StateSpace& U, const lti::StateSpace& T,
                                                const std::vector<double>& grid);

/// The weight W1 of `--weight TEXT` for a plant with `channels` inputs: a controller file (if
/// TEXT names an existing file), a YAML block "{tf: ...}", or "NUM/DEN" coefficient lists
/// ("10,800/1,8" is 10(s+80)/(s+8)) realised by lti::realise (the scaled realisation of
/// controller files). A SISO weight is repeated on the diagonal. Errors (std::runtime_error)
/// start with "--weight".
lti::StateSpace parse_weight(const std::string& text, int channels,
                             const controllers::ParameterLookup& parameters = {});

/// K = K1 U2 closed with the linearised plant P in positive feedback (u = K y), as
/// `vsim design compose` reports it. P's inputs are [road (num_road), loads (num_loads),
/// actuators], its outputs [responses (num_responses), measurements]; K maps the
/// measurements to the actuators.
struct CompositionCheck {
  Eigen::VectorXcd poles;    ///< of the closed loop
  double max_real_part = 0;  ///< largest real part of the poles (< 0: stable)
  /// Road-response invariance: max over the grid of ||T_closed(jw) - T_open(jw)|| /
  /// ||T_open(jw)|| on the road -> response paths, and the frequency where it is.
  double invariance = 0, invariance_at = 0;
  /// d.c. gains of the load -> response paths (num_responses x num_loads), open and closed
  /// loop; empty where a free integrator leaves one undefined.
  std::optional<Eigen::MatrixXd> passive_dc, active_dc;
};
CompositionCheck check_composition(const lti::StateSpace& P, const lti::StateSpace& K, int num_road,
                                   int num_loads, int num_responses,
                                   const std::vector<double>& grid);

}  // namespace vsim::analysis
