// Numerical design tools of the thesis's method (Ch. 4, 8.1, 11; spec analysis.md §5,
// controllers.md §3, §11): Riccati equations, minimal realisation, balanced truncation,
// McFarlane-Glover normalised-coprime-factor H-infinity loop shaping, and the controller
// structure U2 that leaves the road responses invariant. The heavy numerics are SLICOT's
// (SB02MD, TB01PD, AB09MD, SB10ID) and LAPACK's (DGGES, DTGSYL); this file only arranges them.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/lti/state_space.hpp"

namespace vsim::analysis {

/// Stabilising solution X of the continuous algebraic Riccati equation
///   A^T X + X A - X G X + Q = 0   (G, Q symmetric),
/// by SLICOT SB02MD (Laub's Schur method, with scaling). Throws std::runtime_error naming the
/// SLICOT failure (e.g. no stabilising solution: Hamiltonian eigenvalues on the axis).
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                           const Eigen::MatrixXd& Q);
/// ||A^T X + X A - X G X + Q||_F.
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& X);

/// Minimal realisation (controllable and observable part) by SLICOT TB01PD; tol <= 0 uses
/// SLICOT's default rank tolerance.
lti::StateSpace minimal_realisation(const lti::StateSpace& g, double tol = 0.0);

/// Balanced truncation by SLICOT AB09MD (square-root Balance & Truncate of the stable part;
/// unstable poles are kept). The H-infinity error of the stable part is bounded by
/// 2 * (sum of the discarded Hankel singular values).
struct BalancedTruncation {
  lti::StateSpace system;
  Eigen::VectorXd hankel_singular_values;  ///< of the stable part, decreasing
  int unstable_order = 0;
  double error_bound = 0.0;  ///< 2 * sum of the discarded Hankel singular values
};
/// order < 0: the minimal order of the stable part (Hankel singular values above
/// SLICOT's default tolerance).
BalancedTruncation balanced_truncation(const lti::StateSpace& g, int order);

/// McFarlane-Glover loop shaping of the shaped plant Gs = (A, B, C, D) (controllers.md §11).
/// The controller is SLICOT SB10ID's central controller for gamma = factor * gamma_min,
/// in positive feedback (u = K y), as the thesis uses. gamma_min = sqrt(1 + lambda_max(X Z))
/// from the two Riccati equations of the normalised coprime factorisation (McFarlane & Glover
/// 1992; Zhou, Doyle & Glover Thm 18.? / §18.2), solved here by SB02MD.
struct LoopShaping {
  lti::StateSpace controller;  ///< K_inf, positive feedback
  double gamma_min = 0.0, gamma = 0.0;
  /// Achieved margin 1 / ||[I; K] (I - Gs K)^-1 [I, Gs]||_inf on the frequency grid.
  double achieved_margin = 0.0;
  Eigen::MatrixXd X, Z;  ///< the Riccati solutions
  double residual_X = 0.0, residual_Z = 0.0;
};
LoopShaping ncf_loop_shaping(const lti::StateSpace& shaped, double factor = 1.0);

/// ||[I; K] (I - G K)^-1 [I, G]||_inf on `omega` (positive feedback; = 1/b(G, K)).
/// Throws std::runtime_error if the loop is not internally stable.
double ncf_closed_loop_norm(const lti::StateSpace& G, const lti::StateSpace& K,
                            const std::vector<double>& omega);

/// The proper transfer matrix N M^-1 of a system T = [M; N] with square M (rows `m_rows`),
/// computed from the descriptor realisation of the inverse (sE - [A B; C_M D_M]) by a QZ
/// decomposition (LAPACK DGGES, finite eigenvalues first) and a generalised Sylvester
/// decoupling (DTGSYL); the infinite part contributes only a constant. Throws if M is
/// singular or N M^-1 is improper.
lti::StateSpace right_ratio(const lti::StateSpace& T, const std::vector<int>& m_rows,
                      const std::vector<int>& n_rows);

/// The controller structure U2 of Theorem 4.2 computed numerically (analysis.md §5.2).
struct Structure {
  lti::StateSpace U2;                  ///< (p3 - r3) x p3, columns in the order of the measurements
  lti::StateSpace L;                   ///< N M^-1 (minimal)
  bool coprime_identity = true;  ///< L stable, M~ = I (else a normalised left coprime factor)
  Eigen::VectorXd hankel_singular_values;
  double reduction_bound = 0.0;  ///< H-inf bound of the reduction error of U2
  int zeros_at_origin = 0;       ///< k of the factor F = s^k I taken out of T31
};
/// T31: the map from the road inputs w1 to the measurements y. `m_rows`: the r3 measurements
/// forming M (the accelerations; analysis.md §5.2 step 3). order < 0: no reduction beyond a
/// minimal realisation. Throws std::runtime_error with the reason when a step fails.
Structure controller_structure(const lti::StateSpace& T31, const std::vector<int>& m_rows, int order);

}  // namespace vsim::analysis
