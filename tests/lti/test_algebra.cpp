// The block algebra against hand-multiplied transfer functions: series, parallel, diagonal,
// stacks, the positive feedback loop and the lower LFT, sub-systems by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <complex>

#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"

namespace vsim::lti {
namespace {

using cd = std::complex<double>;
using ::testing::HasSubstr;

const StateSpace a = realise(TransferFunction{{1}, {1, 1}});     // 1/(s + 1)
const StateSpace b = realise(TransferFunction{{1, 2}, {1, 5}});  // (s + 2)/(s + 5)

cd ga(cd s) {
  return 1.0 / (s + 1.0);
}
cd gb(cd s) {
  return (s + 2.0) / (s + 5.0);
}

TEST(Algebra, SeriesParallelDiagonalStacks) {
  for (cd s : {cd(0, 0.5), cd(0, 7), cd(-0.5, 3)}) {
    EXPECT_LT(std::abs(evaluate(series(a, b), s)(0, 0) - ga(s) * gb(s)), 1e-12);
    EXPECT_LT(std::abs(evaluate(parallel(a, b), s)(0, 0) - (ga(s) + gb(s))), 1e-12);
    const Eigen::MatrixXcd D = evaluate(block_diagonal(a, b), s);
    EXPECT_LT(std::abs(D(0, 0) - ga(s)) + std::abs(D(1, 1) - gb(s)), 1e-12);
    EXPECT_LT(std::abs(D(0, 1)) + std::abs(D(1, 0)), 1e-15);
    const Eigen::MatrixXcd O = evaluate(stack_outputs(a, b), s);
    EXPECT_LT(std::abs(O(0, 0) - ga(s)) + std::abs(O(1, 0) - gb(s)), 1e-12);
    const Eigen::MatrixXcd I = evaluate(stack_inputs(a, b), s);
    EXPECT_LT(std::abs(I(0, 0) - ga(s)) + std::abs(I(0, 1) - gb(s)), 1e-12);
    EXPECT_LT(std::abs(evaluate(scaled(a, -3.0), s)(0, 0) + 3.0 * ga(s)), 1e-12);
    const Eigen::MatrixXcd R = evaluate(repeat_diagonal(b, 3), s);
    EXPECT_LT((R - gb(s) * Eigen::MatrixXcd::Identity(3, 3)).norm(), 1e-12);
  }
}

TEST(Algebra, PositiveFeedbackLoop) {
  // v = G (r + H v): G/(1 - G H). With G = 1/(s + 1), H = (s + 2)/(s + 5):
  // (s + 5) / ((s + 1)(s + 5) - (s + 2)).
  const StateSpace loop = feedback(a, b);
  EXPECT_EQ(loop.num_states(), 2);
  for (cd s : {cd(0, 0.5), cd(0, 7), cd(-0.5, 3)})
    EXPECT_LT(std::abs(evaluate(loop, s)(0, 0) - (s + 5.0) / ((s + 1.0) * (s + 5.0) - (s + 2.0))),
              1e-12);
  // A static forward gain 1 with a static back gain 1 has no solution.
  EXPECT_THROW(
      feedback(static_gain(Eigen::MatrixXd::Ones(1, 1)), static_gain(Eigen::MatrixXd::Ones(1, 1))),
      Error);
  EXPECT_THROW(feedback(a, stack_outputs(b, b)), Error);
}

TEST(Algebra, LowerLftWithPositiveFeedback) {
  // P = [P11 P12; P21 P22] all equal to a, K = b: z = P11 w + P12 K (1 - P22 K)^-1 P21 w.
  StateSpace P = stack_outputs(stack_inputs(a, a), stack_inputs(a, a));
  const StateSpace cl = lower_lft(P, b, 1, 1);
  for (cd s : {cd(0, 0.5), cd(0, 7), cd(-0.5, 3)}) {
    const cd p = ga(s), k = gb(s);
    EXPECT_LT(std::abs(evaluate(cl, s)(0, 0) - (p + p * k * p / (1.0 - p * k))), 1e-11);
  }
  EXPECT_THROW(lower_lft(P, stack_outputs(b, b), 1, 1), Error);
}

TEST(Algebra, ChannelsByNameKeepNamesAndListTheKnownOnes) {
  StateSpace g = stack_outputs(stack_inputs(a, b), stack_inputs(b, a));
  g.inputs = {"u1", "u2"};
  g.outputs = {"y1", "y2"};
  const StateSpace s = channels(g, {"y2"}, {"u1"});
  EXPECT_EQ(s.inputs, std::vector<std::string>{"u1"});
  EXPECT_EQ(s.outputs, std::vector<std::string>{"y2"});
  EXPECT_LT(std::abs(evaluate(s, cd(0, 2))(0, 0) - gb(cd(0, 2))), 1e-12);
  try {
    channels(g, {"y3"}, {"u1"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no output 'y3'; it has: y1, y2"));
  }
}

TEST(StateSpaceCheck, SizesAndNames) {
  StateSpace g = a;
  EXPECT_NO_THROW(g.check());
  g.states = {"x1", "x2"};
  EXPECT_THROW(g.check(), Error);
  g.states.clear();
  g.C.resize(1, 2);
  EXPECT_THROW(g.check(), Error);
}

}  // namespace
}  // namespace vsim::lti
