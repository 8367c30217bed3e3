// The Jacobians of a nonlinear system x' = f(x, u), y = g(x, u) by central differences: the
// one helper behind core::Feedback::jacobians and controllers::Controller::jacobians (the
// default for blocks without exact matrices).
#pragma once

#include <functional>

#include <Eigen/Core>

namespace vsim::lti {

/// Writes f(x, u) into xdot (size nx) and g(x, u) into y (size ny).
using SystemFunction =
    std::function<void(const double* x, const double* u, double* xdot, double* y)>;

/// A = df/dx, B = df/du, C = dg/dx, D = dg/du at (x, u), resized here, by central differences
/// with the step h_j = 1e-6 max(1, |z_j|) in each variable z_j (the truncation error is
/// O(h^2), the rounding error O(eps/h): both about 1e-12 relative for smooth f and g).
void difference_jacobians(const SystemFunction& f, int nx, int nu, int ny, const double* x,
                          const double* u, Eigen::MatrixXd& A, Eigen::MatrixXd& B,
                          Eigen::MatrixXd& C, Eigen::MatrixXd& D);

}  // namespace vsim::lti
