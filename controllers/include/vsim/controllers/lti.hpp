// Linear time-invariant systems in state space, the currency of the design tools:
// x' = A x + B u, y = C x + D u. Interconnections follow the usual block-diagram algebra
// (Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, §3.6).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/linearise.hpp"

namespace vsim::controllers {

struct LtiSystem {
  Eigen::MatrixXd A, B, C, D;

  int order() const { return static_cast<int>(A.rows()); }
  int inputs() const { return static_cast<int>(D.cols()); }
  int outputs() const { return static_cast<int>(D.rows()); }
  /// Throws std::invalid_argument if the matrix sizes disagree.
  void check() const;
};

/// A static gain (no states).
LtiSystem static_gain(const Eigen::MatrixXd& K);

/// SISO transfer function num/den (descending powers of s), proper; controllable canonical
/// form. Throws std::invalid_argument for an improper or empty function.
LtiSystem transfer_function(std::vector<double> num, std::vector<double> den);

/// A matrix of SISO transfer functions (rows of entries), realised entry by entry.
LtiSystem transfer_matrix(const std::vector<std::vector<LtiSystem>>& entries);

/// y -> first -> second: the product second * first.
LtiSystem series(const LtiSystem& first, const LtiSystem& second);
/// Same input, outputs summed.
LtiSystem parallel(const LtiSystem& a, const LtiSystem& b);
/// Inputs and outputs stacked: diag(a, b).
LtiSystem block_diagonal(const LtiSystem& a, const LtiSystem& b);
/// Same input, outputs stacked: [a; b].
LtiSystem stack_outputs(const LtiSystem& a, const LtiSystem& b);
/// Outputs summed, inputs stacked: [a, b].
LtiSystem stack_inputs(const LtiSystem& a, const LtiSystem& b);
/// k copies of g on the diagonal.
LtiSystem repeat_diagonal(const LtiSystem& g, int k);
LtiSystem scaled(const LtiSystem& g, double k);

/// The sub-system from the chosen inputs to the chosen outputs.
LtiSystem subsystem(const LtiSystem& g, const std::vector<int>& outputs,
                    const std::vector<int>& inputs);
LtiSystem from_linear_model(const core::LinearModel& L);
/// The channels of a linear model by name; throws std::runtime_error naming an unknown one.
LtiSystem channels(const core::LinearModel& L, const std::vector<std::string>& outputs,
                   const std::vector<std::string>& inputs);

/// G(j omega).
Eigen::MatrixXcd frequency_response(const LtiSystem& g, double omega);
/// Eigenvalues of A.
Eigen::VectorXcd poles(const LtiSystem& g);
/// All poles have real part below -margin.
bool is_stable(const LtiSystem& g, double margin = 0.0);

/// The lower LFT with positive feedback u = K y (controllers.md §1.1): the plant P has inputs
/// [w; u] and outputs [z; y], the last `n_u` inputs and `n_y` outputs being u and y. The
/// result maps w to z; its state is [x_P; x_K]. Throws std::runtime_error if I - D_yu D_K is
/// singular (an algebraic loop without a solution).
LtiSystem positive_feedback(const LtiSystem& P, const LtiSystem& K, int n_y, int n_u);

/// Largest singular value of G(j omega) over the grid, and where it occurs.
struct PeakGain {
  double value = 0.0, omega = 0.0;
};
PeakGain peak_gain(const LtiSystem& g, const std::vector<double>& omega);

/// Polynomial helpers (descending powers).
std::vector<double> poly_multiply(const std::vector<double>& a, const std::vector<double>& b);

/// A SISO system as num/den polynomials (descending powers): den = det(sI - A) and, by
/// det(sI - A + B C) = det(sI - A) (1 + C (sI - A)^-1 B), num = det(sI - A + B C) - det(sI - A)
/// + D det(sI - A). For printing and for tf blocks.
struct Polynomials {
  std::vector<double> num, den;
};
Polynomials to_polynomials(const LtiSystem& siso);
/// Coefficients of prod(s - r_i) (real for roots in conjugate pairs).
std::vector<double> poly_from_roots(const Eigen::VectorXcd& roots);

}  // namespace vsim::controllers
