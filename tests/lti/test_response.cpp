// Responses against closed forms: modes of a damped oscillator, the frequency response and
// d.c. gain of a first-order lag, and the d.c. gain's rank test under bad scaling.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "vsim/lti/response.hpp"

namespace vsim::lti {
namespace {

TEST(Modes, DampedOscillatorFrequencyAndDampingRatio) {
  StateSpace L;
  const double wn = 12.0, zeta = 0.3;
  L.A.resize(2, 2);
  L.A << 0, 1, -wn * wn, -2 * zeta * wn;
  L.states = {"x", "x_dot"};
  const auto m = modes(L);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].natural_frequency, wn, 1e-12);
  EXPECT_NEAR(m[0].damping_ratio, zeta, 1e-12);
  EXPECT_EQ(m[0].dominant_state, "x");
}

TEST(FrequencyResponse, FirstOrderLagAndDcGain) {
  StateSpace L;
  L.A = Eigen::MatrixXd::Constant(1, 1, -4.0);
  L.B = Eigen::MatrixXd::Constant(1, 1, 8.0);
  L.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  L.D = Eigen::MatrixXd::Constant(1, 1, 0.5);
  const std::complex<double> G = frequency_response(L, 3.0)(0, 0);
  const std::complex<double> exact = 8.0 / std::complex<double>(4.0, 3.0) + 0.5;
  EXPECT_NEAR(std::abs(G - exact), 0.0, 1e-14);
  EXPECT_NEAR(dc_gain(L)(0, 0), 2.5, 1e-14);
  L.A(0, 0) = 0.0;
  EXPECT_THROW(dc_gain(L), Error);
}

TEST(DcGain, RankTestSurvivesBadScaling) {
  // A nonsingular A with rows in very different units (a state in mm next to one in km): the
  // unscaled entries span 1e-12..1e6, the equilibrated ones are all of order one.
  StateSpace g;
  g.A.resize(2, 2);
  g.A << -1e6, 2e6, 3e-12, -1e-12;  // det = 1e-6 - 6e-6 = -5e-6 != 0
  g.B = Eigen::MatrixXd::Identity(2, 2);
  g.C = Eigen::MatrixXd::Identity(2, 2);
  g.D = Eigen::MatrixXd::Zero(2, 2);
  const Eigen::MatrixXd G0 = dc_gain(g);
  const Eigen::MatrixXd exact = -g.A.inverse();
  EXPECT_LT((G0 - exact).norm(), 1e-12 * exact.norm());
  // A genuinely singular A with the same scaling is still refused.
  g.A << -1e6, 2e6, 3e-12, -6e-12;
  EXPECT_THROW(dc_gain(g), Error);
}

TEST(LogGrid, EndpointsAndEvenLogSpacing) {
  const auto w = log_grid(1e-2, 1e3, 6);
  ASSERT_EQ(w.size(), 6u);
  EXPECT_DOUBLE_EQ(w.front(), 1e-2);
  EXPECT_NEAR(w.back(), 1e3, 1e-9);
  for (std::size_t k = 1; k < w.size(); ++k) EXPECT_NEAR(w[k] / w[k - 1], 10.0, 1e-12);
}

}  // namespace
}  // namespace vsim::lti
