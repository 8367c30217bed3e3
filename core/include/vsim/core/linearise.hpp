// Linear models about an operating point: x' = A x + B u, y = C x + D u, with named states,
// inputs and outputs. Derivatives by central differences with Richardson extrapolation (error
// O(h^4)); the step rule is h_j = eps^(1/5) max(|z_j|, 1) and is tested in tests/core.
//
// The states are the model's independent coordinates, their rates and the element states
// (actuators), and with a controller in the loop (core::Feedback) the controller's states
// after them: the closed loop, with the commanded inputs no longer inputs.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/dae.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

struct LinearModel {
  std::vector<std::string> states, inputs, outputs;
  Eigen::MatrixXd A, B, C, D;
};

struct OperatingPoint {
  Eigen::VectorXd y;  ///< DAE state [q, v, x] (size model.ny())
  Eigen::VectorXd u;  ///< values of all model inputs (size model.inputs.size())
};

/// Minimal coordinates about a consistent state y0: the independent coordinates q_i (all minus
/// one per position constraint) and speeds v_i (all minus one per position and speed
/// constraint), chosen by partitioning the constraint Jacobians (MultibodyDae::partition). The
/// linear model's state is [q_i, v_i, x]; without constraints it is [q, v, x].
struct MinimalCoordinates {
  CoordinatePartition partition;
  std::vector<int> independent_q, independent_v;
  Eigen::VectorXd y0;  ///< the operating point made consistent
};

/// The nominal configuration at rest: q = 0, v = 0, element states at rest for inputs u.
OperatingPoint nominal_point(const Model& model, const Eigen::VectorXd& u);

/// Static equilibrium for constant inputs u: v = 0, element states at rest, and the
/// independent coordinates solving "independent accelerations = 0" by damped Newton from
/// `start` (minimum-norm steps where rolling leaves directions neutral), the dependent ones
/// from the constraints. Throws Error if it does not converge.
OperatingPoint static_equilibrium(const Model& model, const OperatingPoint& start,
                                  double tolerance = 1e-10, int max_iterations = 50);

/// "Preload to nominal": sets the preloads of the given force elements (Strut or PointSpring
/// indices into model.elements) so that the nominal configuration at rest with zero inputs is a
/// static equilibrium. The independent accelerations are affine in the preloads, so they follow
/// from one linear least-squares solve (minimum norm where the preloads are not unique). Returns
/// the preloads; throws Error if they cannot hold the nominal configuration.
std::vector<double> preload_to_nominal(Model& model, const std::vector<int>& elements);

/// |y'| at the operating point, to tell whether it is an equilibrium.
double rate_norm(const Model& model, const OperatingPoint& op);

MinimalCoordinates minimal_coordinates(const Model& model, const OperatingPoint& op);

/// Linearises about `op` for the chosen input and output indices, in minimal coordinates.
/// With a `feedback` (a controller in the loop) the result is the closed loop: its states are
/// appended (op.y may hold them after the plant's; zero otherwise), the accelerations and
/// rates are the closed loop's, and `inputs` must not contain the commanded inputs (Error).
LinearModel linearise(const Model& model, const OperatingPoint& op, const std::vector<int>& inputs,
                      const std::vector<int>& outputs, Feedback* feedback = nullptr);

/// Names of the DAE states: coordinate names, then "<name>_dot", then element state names.
std::vector<std::string> state_names(const Model& model);

/// Central difference with Richardson extrapolation of a vector function at x along
/// direction e_j with step h: (4 D(h/2) - D(h)) / 3.
template <class F>
Eigen::VectorXd richardson_derivative(F&& f, const Eigen::VectorXd& x, int j, double h) {
  auto central = [&](double s) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += s;
    xm[j] -= s;
    return Eigen::VectorXd((f(xp) - f(xm)) / (2 * s));
  };
  return (4.0 * central(h / 2) - central(h)) / 3.0;
}

/// The step of richardson_derivative for a variable of value x.
double derivative_step(double x);

}  // namespace vsim::core

namespace vsim::core {

/// One eigenvalue of A with its interpretation.
struct Mode {
  std::complex<double> eigenvalue;
  double natural_frequency = 0.0;  ///< |lambda| (rad/s)
  double damping_ratio = 1.0;      ///< -Re(lambda)/|lambda|; 1 for real negative eigenvalues
  std::string dominant_state;      ///< the coordinate (or element state) that moves most
};

/// Eigenvalues of A, one entry per complex-conjugate pair (the one with Im >= 0) or real
/// eigenvalue, sorted by natural frequency.
std::vector<Mode> modes(const LinearModel& L);

/// G(j omega) = C (j omega I - A)^-1 B + D.
Eigen::MatrixXcd frequency_response(const LinearModel& L, double omega);

/// D.c. gain D - C A^-1 B; throws Error if A is singular (a free integrator).
Eigen::MatrixXd dc_gain(const LinearModel& L);

}  // namespace vsim::core
