// Controller blocks against closed forms: step responses of tf/zpk/ss realisations, and
// compositions against hand-multiplied transfer functions.
#include <gtest/gtest.h>

#include <cmath>

#include "vsim/controllers/blocks.hpp"

using namespace vsim::controllers;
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
    EXPECT_LT(std::abs(evaluate_tf(ss, s)(0, 0) - tf_value(tf, s)),
              1e-10 * std::abs(tf_value(tf, s)));
}

TEST(Realise, RejectsImproperAndZeroDenominator) {
  EXPECT_THROW(realise(TransferFunction{{1, 0, 0}, {1, 1}}), ControllerError);
  EXPECT_THROW(realise(TransferFunction{{1}, {0, 0}}), ControllerError);
  // Leading zeros do not make a function improper.
  EXPECT_NO_THROW(realise(TransferFunction{{0, 0, 1}, {1, 1}}));
}

TEST(Zpk, UnpairedComplexRootIsAnError) {
  EXPECT_THROW(zpk_to_tf({{-1, 2}}, {-1, -2}, 1.0), ControllerError);
}

TEST(Compose, SeriesParallelDiagStackAgainstHandMultipliedTransferFunctions) {
  // a = 1/(s + 1), b = (s + 2)/(s + 5), c = 3 (static).
  const TransferFunction ta{{1}, {1, 1}}, tb{{1, 2}, {1, 5}};
  auto A = std::make_shared<LtiController>(realise(ta));
  auto B = std::make_shared<LtiController>(realise(tb));
  auto C = std::make_shared<LtiController>(realise(TransferFunction{{3}, {1}}));
  for (cd s : {cd(0, 0.5), cd(0, 7), cd(-0.5, 3)}) {
    const cd a = 1.0 / (s + 1.0), b = (s + 2.0) / (s + 5.0);
    // series a then b: b*a = (s + 2)/((s + 1)(s + 5))
    const auto ser = compose(Composition::Series, {A, B});
    EXPECT_LT(std::abs(evaluate_tf(*ser->linear(), s)(0, 0) - (s + 2.0) / ((s + 1.0) * (s + 5.0))),
              1e-12);
    EXPECT_LT(std::abs(evaluate_tf(*ser->linear(), s)(0, 0) - a * b), 1e-12);
    const auto par = compose(Composition::Parallel, {A, B, C});
    EXPECT_LT(std::abs(evaluate_tf(*par->linear(), s)(0, 0) - (a + b + 3.0)), 1e-12);
    const auto dg = compose(Composition::Diag, {A, B});
    const Eigen::MatrixXcd G = evaluate_tf(*dg->linear(), s);
    EXPECT_LT(std::abs(G(0, 0) - a), 1e-12);
    EXPECT_LT(std::abs(G(1, 1) - b), 1e-12);
    EXPECT_LT(std::abs(G(0, 1)) + std::abs(G(1, 0)), 1e-15);
    const auto st = compose(Composition::Stack, {A, C});
    const Eigen::MatrixXcd H = evaluate_tf(*st->linear(), s);
    EXPECT_LT(std::abs(H(0, 0) - a), 1e-12);
    EXPECT_LT(std::abs(H(1, 0) - 3.0), 1e-12);
  }
}

TEST(Compose, GenericCompositeAgreesWithStateSpaceAlgebra) {
  // The generic (non-LTI path) composite evaluated through derivatives()/outputs() against
  // the LTI composition: same f and g for random x and y.
  auto A = std::make_shared<LtiController>(realise(TransferFunction{{1, 2}, {1, 3, 2}}));
  auto B = std::make_shared<LtiController>(realise(TransferFunction{{4}, {1, 5}}));
  CompositeController generic(Composition::Series, {A, B});
  const auto lti = compose(Composition::Series, {A, B});
  ASSERT_EQ(generic.num_states(), lti->num_states());
  const double x[3] = {0.3, -1.2, 0.7}, y[1] = {0.9};
  double f1[3], f2[3], g1[1], g2[1];
  generic.derivatives(0, x, y, f1);
  lti->derivatives(0, x, y, f2);
  generic.outputs(0, x, y, g1);
  lti->outputs(0, x, y, g2);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f1[i], f2[i], 1e-14);
  EXPECT_NEAR(g1[0], g2[0], 1e-14);
}

TEST(Compose, SizeMismatchNamesThePart) {
  auto two = std::make_shared<LtiController>(
      realise(std::vector<std::vector<TransferFunction>>{{{{1}, {1}}, {{1}, {1}}}}));  // 1x2
  auto one = std::make_shared<LtiController>(realise(TransferFunction{{1}, {1, 1}}));
  try {
    compose(Composition::Series, {one, two}, {"lag", "sum"});
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("'sum'"), std::string::npos) << e.what();
  }
}
