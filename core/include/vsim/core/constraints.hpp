// Kinematic constraints closing loops and rolling wheels: holonomic position constraints
// g(q) = 0 (AutoSim no-movement) and nonholonomic speed constraints A(q) v = 0 (rolling without
// slip, a point's velocity along a direction). Jacobians are exact (no differencing).
#pragma once

#include <utility>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/data.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

/// The evaluated constraints at one (q, v): values, Jacobians and the velocity-product terms
/// of their second time derivatives. Sizes ng = model.num_position_constraints(),
/// na = model.num_speed_constraints().
struct ConstraintTerms {
  Eigen::VectorXd g;      ///< g(q), ng
  Eigen::MatrixXd G;      ///< dg/dq, ng x nv
  Eigen::MatrixXd A;      ///< speed-constraint matrix, na x nv
  Eigen::VectorXd Gdot_v; ///< d(G v)/dt at v' = 0 (so G v' + Gdot_v = gddot), ng
  Eigen::VectorXd Adot_v; ///< d(A v)/dt at v' = 0, na

  // Scratch of evaluate_constraints(), kept here so that the residual does not allocate.
  Eigen::Matrix<double, 3, Eigen::Dynamic> J1, J2, Jw;
  std::vector<Vec6> a0;  ///< bias accelerations of the bodies (with_bias)
  std::vector<Vec6> w_lambda, w_mu;  ///< world spatial forces per body (constraint_residual)
};

/// Evaluates all constraints. Needs forward_kinematics() and update_motion_subspaces() on data.
/// With `with_bias` false, Gdot_v and Adot_v are not computed (cheaper, for residuals).
void evaluate_constraints(const Model& model, const Data& data, ConstraintTerms& out,
                          bool with_bias);

/// The largest |g| of the position constraints, and the largest |G v| and |A v|, from the
/// points' velocities (G v = d.(v2 - v1) + (w_f x d).(p2 - p1), A v = d.(v_p + w x o)) without
/// forming G or A: what a run records as its constraint drift. Needs forward_kinematics().
std::pair<double, double> constraint_drift(const Model& model, const Data& data);

/// The constraint part of the GGL residual without forming G or A: writes g, G v and A v, and
/// adds G^T mu to rq and G^T lambda + A^T lambda_a to rv (each nv). The generalized forces come
/// from the constraint forces applied at their points as world spatial forces, summed over each
/// joint's subtree and projected on its world motion subspace (J_p^T F = S^T (p x F, F)); the
/// rates from the points' velocities, as in constraint_drift(). Equal to the products with
/// evaluate_constraints()' G and A up to rounding, at O(bodies + constraints) instead of
/// O(constraints x nv). Needs forward_kinematics() and update_motion_subspaces(); `scratch`
/// only lends its w_lambda and w_mu.
void constraint_residual(const Model& model, const Data& data, const double* lambda,
                         const double* mu, const double* lambda_a, ConstraintTerms& scratch,
                         double* rq, double* rv, double* g, double* gv, double* av);

/// Nominal value d.(p2 - p1) of a position constraint at q = 0 (what g measures from).
double position_constraint_nominal(const Model& model, const PositionConstraint& c);

}  // namespace vsim::core
