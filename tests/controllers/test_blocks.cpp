// Controller compositions against hand-multiplied transfer functions, and the generic
// composite against the state-space algebra.
#include <gtest/gtest.h>

#include <cmath>

#include "vsim/controllers/blocks.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"

using namespace vsim::controllers;
using vsim::lti::evaluate;
using vsim::lti::realise;
using vsim::lti::TransferFunction;
using cd = std::complex<double>;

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
    EXPECT_LT(std::abs(evaluate(*ser->linear(), s)(0, 0) - (s + 2.0) / ((s + 1.0) * (s + 5.0))),
              1e-12);
    EXPECT_LT(std::abs(evaluate(*ser->linear(), s)(0, 0) - a * b), 1e-12);
    const auto par = compose(Composition::Parallel, {A, B, C});
    EXPECT_LT(std::abs(evaluate(*par->linear(), s)(0, 0) - (a + b + 3.0)), 1e-12);
    const auto dg = compose(Composition::Diag, {A, B});
    const Eigen::MatrixXcd G = evaluate(*dg->linear(), s);
    EXPECT_LT(std::abs(G(0, 0) - a), 1e-12);
    EXPECT_LT(std::abs(G(1, 1) - b), 1e-12);
    EXPECT_LT(std::abs(G(0, 1)) + std::abs(G(1, 0)), 1e-15);
    const auto st = compose(Composition::Stack, {A, C});
    const Eigen::MatrixXcd H = evaluate(*st->linear(), s);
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
