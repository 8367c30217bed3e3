#include <gtest/gtest.h>

#include "vsim/core/model.hpp"
#include "vsim/core/signal.hpp"

namespace vsim::core {
namespace {

TEST(PiecewiseLinear, InterpolatesHoldsEndsAndStepsRightContinuously) {
  const PiecewiseLinear s({{1.0, 0.0}, {2.0, 10.0}, {2.0, -5.0}, {4.0, -1.0}});
  EXPECT_DOUBLE_EQ(s.value(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.value(1.5), 5.0);
  EXPECT_DOUBLE_EQ(s.value(2.0), -5.0);       // after the step
  EXPECT_DOUBLE_EQ(s.left_value(2.0), 10.0);  // before the step
  EXPECT_DOUBLE_EQ(s.value(3.0), -3.0);
  EXPECT_DOUBLE_EQ(s.value(10.0), -1.0);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{1.0, 2.0, 4.0}));
}

TEST(PiecewiseLinear, EmptyIsZeroAndConstantIsFlat) {
  EXPECT_DOUBLE_EQ(PiecewiseLinear().value(3.0), 0.0);
  EXPECT_DOUBLE_EQ(PiecewiseLinear(2.5).value(-1.0), 2.5);
  EXPECT_DOUBLE_EQ(PiecewiseLinear(2.5).value(100.0), 2.5);
}

TEST(PiecewiseLinear, RejectsDecreasingTimesAndTripleTimes) {
  EXPECT_THROW(PiecewiseLinear({{1.0, 0.0}, {0.5, 1.0}}), Error);
  EXPECT_THROW(PiecewiseLinear({{1.0, 0.0}, {1.0, 1.0}, {1.0, 2.0}}), Error);
}

TEST(InputSchedule, SegmentsAreLinearBetweenBreakpoints) {
  InputSchedule in(2);
  in.set(0, PiecewiseLinear({{1.0, 0.0}, {3.0, 4.0}}));
  in.set(1, PiecewiseLinear({{2.0, 0.0}, {2.0, 7.0}}));
  EXPECT_EQ(in.breakpoints(0.0, 10.0), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(in.breakpoints(1.0, 3.0), (std::vector<double>{2.0}));
  Eigen::VectorXd u;
  in.begin_segment(1.0, 2.0);
  in.values(2.0, u);  // the end of [1, 2] is the left limit: the step at 2 has not happened
  EXPECT_DOUBLE_EQ(u[0], 2.0);
  EXPECT_DOUBLE_EQ(u[1], 0.0);
  in.begin_segment(2.0, 3.0);
  in.values(2.0, u);
  EXPECT_DOUBLE_EQ(u[1], 7.0);
  in.values(2.5, u);
  EXPECT_DOUBLE_EQ(u[0], 3.0);
}

}  // namespace
}  // namespace vsim::core
