// The realisation of transfer functions against closed forms: step responses of tf/zpk
// realisations, and the thesis K1 against its expanded polynomials.
#include <gtest/gtest.h>

#include <cmath>

#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"

using namespace vsim::lti;
using cd = std::complex<double>;

namespace {

// Integrates x' = A x + B u (u = 1), y = C x + D u exactly with the matrix exponential of the
// augmented system, by scaling and squaring of a Taylor series (independent of the controller
// code's evaluation path).
Eigen::MatrixXd expm(const Eigen::MatrixXd& M) {
  const double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
  int s = std::max(0, static_cast<int>(std::ceil(std::log2(norm + 1e-300))) + 1);
  const Eigen::MatrixXd A = M / std::pow(2.0, s);
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(M.rows(), M.cols()), term = E;
  for (int k = 1; k < 30; ++k) {
    term = term * A / k;
    E += term;
  }
  for (int i = 0; i < s; ++i) E = E * E;
  return E;
}

double step_response(const StateSpace& ss, double t) {
  const Eigen::Index n = ss.A.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = ss.A;
  M.topRightCorner(n, 1) = ss.B;
  const Eigen::VectorXd z = expm(M * t).col(n);  // from x = 0 with the constant input 1
  return (ss.C * z.head(n))(0) + ss.D(0, 0);
}

cd tf_value(const TransferFunction& tf, cd s) {
  auto poly = [s](const Polynomial& p) {
    cd v = 0.0;
    for (double c : p) v = v * s + c;
    return v;
  };
  return poly(tf.num) / poly(tf.den);
}

}  // namespace

TEST(Realise, FirstOrderLagStepResponse) {
  // 5/(2 s + 4): step response 1.25 (1 - exp(-2 t)).
  const StateSpace ss = realise(TransferFunction{{5.0}, {2.0, 4.0}});
  ASSERT_EQ(ss.num_states(), 1);
  for (double t : {0.0, 0.1, 0.5, 2.0})
    EXPECT_NEAR(step_response(ss, t), 1.25 * (1 - std::exp(-2 * t)), 1e-12) << t;
}

TEST(Realise, SecondOrderUnderdampedStepResponse) {
  // gamma(s) = wn^2/(s^2 + 2 d wn s + wn^2), the actuator: closed-form step response
  // 1 - exp(-d wn t) (cos(wd t) + d/sqrt(1-d^2) sin(wd t)).
  const double wn = 100, d = 0.5, wd = wn * std::sqrt(1 - d * d);
  const StateSpace ss = realise(TransferFunction{{wn * wn}, {1, 2 * d * wn, wn * wn}});
  for (double t : {0.005, 0.01, 0.03, 0.1}) {
    const double ref = 1 - std::exp(-d * wn * t) *
                               (std::cos(wd * t) + d / std::sqrt(1 - d * d) * std::sin(wd * t));
    EXPECT_NEAR(step_response(ss, t), ref, 1e-10) << t;
  }
}

TEST(Realise, BiproperLeadStepResponse) {
  // (s + 3)/(s + 1): step response 3 - 2 exp(-t); D = 1.
  const StateSpace ss = realise(TransferFunction{{1, 3}, {1, 1}});
  EXPECT_DOUBLE_EQ(ss.D(0, 0), 1.0);
  for (double t : {0.0, 0.3, 1.0, 4.0})
    EXPECT_NEAR(step_response(ss, t), 3 - 2 * std::exp(-t), 1e-12) << t;
}

TEST(Realise, ThesisK1MatchesItsExpandedPolynomials) {
  // Ex. 5.1(b) K1 from its zpk form against the expanded coefficients of controllers.md §4.3.
  const TransferFunction tf = zpk_to_tf({-25.37, {-72.55, 75.70}, {-72.55, -75.70}},
                                        {-8.10, {-92.22, 108.18}, {-92.22, -108.18}}, -23.87);
  const Polynomial num = {-23.87, -4069.12, -3.50297e5, -6.65776e6};
  const Polynomial den = {1, 192.54, 21701.4, 163680};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(tf.num[i], num[i], 1e-5 * std::fabs(num[i])) << i;
    EXPECT_NEAR(tf.den[i], den[i], 1e-5 * std::fabs(den[i])) << i;
  }
  const StateSpace ss = realise(tf);
  for (cd s : {cd(0, 1), cd(0, 30), cd(-2, 100)})
    EXPECT_LT(std::abs(evaluate(ss, s)(0, 0) - tf_value(tf, s)), 1e-10 * std::abs(tf_value(tf, s)));
}

TEST(Realise, RejectsImproperAndZeroDenominator) {
  EXPECT_THROW(realise(TransferFunction{{1, 0, 0}, {1, 1}}), Error);
  EXPECT_THROW(realise(TransferFunction{{1}, {0, 0}}), Error);
  // Leading zeros do not make a function improper.
  EXPECT_NO_THROW(realise(TransferFunction{{0, 0, 1}, {1, 1}}));
}

TEST(Zpk, UnpairedComplexRootIsAnError) {
  EXPECT_THROW(zpk_to_tf({{-1, 2}}, {-1, -2}, 1.0), Error);
}
