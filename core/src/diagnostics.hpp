// What a failed run tells the user (issue 18, "bounded runs" and "no silent NaN"): names of the
// components of y, the first non-finite quantity at a state, and the components with the
// largest weighted local error. Only on failure paths: nothing here is on the hot path.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/dae.hpp"

namespace vsim::core::diagnostics {

/// "coordinate 'zs'", "speed of 'zs'", "state 'e' of element 'act1'", "multiplier of loop
/// 'left_loop'", "controller state 'ctrl:x1'" for component i of y.
std::string component_name(MultibodyDae& dae, int i);

/// The first thing that is not finite at (t, y, y', u): a component of y or y', an input, a
/// value of an element ("element 'tyre1' (magic_formula): fx = -nan"), or else the residual
/// row `row`. `y`, `yp` of size dae.size().
std::string first_non_finite(MultibodyDae& dae, double t, const Eigen::VectorXd& y,
                             const Eigen::VectorXd& yp, const Eigen::VectorXd& u, int row);

/// What drove a failed run, at the last state IDA reached: the input (or the controller's
/// command) and the element value largest in magnitude ("largest input 'Fs' = 1e+18; largest
/// element value: 'tyre1' (magic_formula_tyre) fz = 3.2e+09"). Empty when nothing is known.
std::string largest_drivers(MultibodyDae& dae, double t, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& yp, const Eigen::VectorXd& u);

/// "'speed of zs' (0.83), ..." for the `count` entries of `weighted` with the largest
/// magnitude; `names[i]` names entry i.
std::string largest(const Eigen::VectorXd& weighted, const std::vector<std::string>& names,
                    int count = 3);

}  // namespace vsim::core::diagnostics
