// Linear models about an operating point: x' = A x + B u, y = C x + D u, an lti::StateSpace
// with named states, inputs and outputs. Derivatives by central differences with Richardson
// extrapolation (error O(h^4)); the step rule is h_j = eps^(1/5) max(|z_j|, 1) and is tested
// in tests/core.
//
// The states are the model's independent coordinates, their rates and the element states
// (actuators), and with a controller in the loop (core::Feedback) the controller's states
// after them: the closed loop, with the commanded inputs no longer inputs. Modes, frequency
// responses and d.c. gains of the result are in vsim/lti/response.hpp.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/dae.hpp"
#include "vsim/core/equilibrium.hpp"
#include "vsim/core/model.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::core {

/// Minimal coordinates about a consistent state y0: the independent coordinates q_i (all minus
/// one per position constraint) and speeds v_i (all minus one per position and speed
/// constraint), chosen by partitioning the constraint Jacobians (MultibodyDae::partition). The
/// linear model's state is [q_i, v_i, x]; without constraints it is [q, v, x].
struct MinimalCoordinates {
  CoordinatePartition partition;
  std::vector<int> independent_q, independent_v;
  Eigen::VectorXd y0;  ///< the operating point made consistent
};

MinimalCoordinates minimal_coordinates(const Model& model, const OperatingPoint& op);

/// Linearises about `op` for the chosen input and output indices, in minimal coordinates.
/// With a `feedback` (a controller in the loop) the result is the closed loop: its states are
/// appended (op.y may hold them after the plant's; zero otherwise), the accelerations and
/// rates are the closed loop's, and `inputs` must not contain the commanded inputs (Error).
lti::StateSpace linearise(const Model& model, const OperatingPoint& op,
                          const std::vector<int>& inputs, const std::vector<int>& outputs,
                          Feedback* feedback = nullptr);

/// Names of the DAE states: coordinate names, then "<name>_dot", then element state names.
std::vector<std::string> state_names(const Model& model);

/// Central difference with Richardson extrapolation, (4 D(h/2) - D(h)) / 3 with
/// D(s) = (g(x + s) - g(x - s)) / 2s, on the variable x in place (restored on return):
/// eval(out) writes g at the current x into out. gp, gm and fine are work vectors and d the
/// result, all kept by the caller so that a column allocates nothing once they are sized.
/// D(h/2) is evaluated first.
template <class Eval>
void richardson_in_place(Eval&& eval, double& x, double h, Eigen::VectorXd& gp,
                         Eigen::VectorXd& gm, Eigen::VectorXd& fine, Eigen::VectorXd& d) {
  const double x0 = x;
  auto central = [&](double s, Eigen::VectorXd& c) {
    x = x0 + s;
    eval(gp);
    x = x0 - s;
    eval(gm);
    x = x0;
    c = (gp - gm) / (2 * s);
  };
  central(h / 2, fine);
  central(h, d);
  d = (4.0 * fine - d) / 3.0;
}

/// The same for a vector function f(x) along direction e_j with step h.
template <class F>
Eigen::VectorXd richardson_derivative(F&& f, const Eigen::VectorXd& x, int j, double h) {
  Eigen::VectorXd xv = x, gp, gm, fine, d;
  richardson_in_place([&](Eigen::VectorXd& out) { out = f(xv); }, xv[j], h, gp, gm, fine, d);
  return d;
}

/// The step of richardson_derivative for a variable of value x.
double derivative_step(double x);

}  // namespace vsim::core
