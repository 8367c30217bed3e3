// lti::difference_jacobians (difference.hpp) against the exact Jacobians of a nonlinear system.
#include <gtest/gtest.h>

#include <cmath>

#include "vsim/lti/difference.hpp"

TEST(DifferenceJacobians, MatchTheExactJacobiansOfANonlinearSystem) {
  // x' = [x1 x2 + sin u1, -x1^3 + u1 u2], y = [exp(x2) + u2^2, x1 u1, 1000 x1]
  auto f = [](const double* x, const double* u, double* xd, double* y) {
    xd[0] = x[0] * x[1] + std::sin(u[0]);
    xd[1] = -x[0] * x[0] * x[0] + u[0] * u[1];
    y[0] = std::exp(x[1]) + u[1] * u[1];
    y[1] = x[0] * u[0];
    y[2] = 1000.0 * x[0];
  };
  const double x[] = {0.7, -1.3}, u[] = {250.0, 0.4};  // a large u1: the step scales with it
  Eigen::MatrixXd A, B, C, D;
  vsim::lti::difference_jacobians(f, 2, 2, 3, x, u, A, B, C, D);
  Eigen::MatrixXd A0(2, 2), B0(2, 2), C0(3, 2), D0(3, 2);
  A0 << x[1], x[0], -3 * x[0] * x[0], 0;
  B0 << std::cos(u[0]), 0, u[1], u[0];
  C0 << 0, std::exp(x[1]), u[0], 0, 1000, 0;
  D0 << 0, 2 * u[1], x[0], 0, 0, 0;
  // Truncation h^2 |f'''| / 6 with h = 1e-6 max(1, |z|) and rounding eps |f| / h: below 1e-7
  // relative to max(1, |entry|) here.
  auto close = [](const Eigen::MatrixXd& J, const Eigen::MatrixXd& J0) {
    const Eigen::ArrayXXd scale = J0.array().abs().max(1.0);
    return ((J - J0).array().abs() / scale).maxCoeff();
  };
  EXPECT_LT(close(A, A0), 1e-7);
  EXPECT_LT(close(B, B0), 1e-7);
  EXPECT_LT(close(C, C0), 1e-7);
  EXPECT_LT(close(D, D0), 1e-7);
  EXPECT_EQ(C.rows(), 3);
  EXPECT_EQ(D.cols(), 2);
}
