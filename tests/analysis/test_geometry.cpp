// Anti-squat / anti-dive geometry against the thesis's published numbers and hand derivations:
// the Ch. 9 / Ex. 3.2 pivots A = (0.15, 0.6126), B = (0.15, -1.0008) (listing frame; models.md
// M7) come from T1/T2 = 2 with pivot heights 0.35 m; the Fig. 3.5 braking torques 1147 and
// 1687 N m from q = 0.4; the classical massless-wheel lines of analysis.md §3.5; and a
// simulation of the model with the solved geometry (App. B.1: no pitch).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/anti_squat.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::lti;

TrailingArmData ex32() {
  return {1600, 100, 100, 1, 1, 0.15, 0.15, 0.5, 2.6};
}

TEST(Geometry, Ex32AntiSquatPivotsAreTheThesisModel) {
  const TrailingArmData d = ex32();
  EXPECT_NEAR(d.Mx(), 1800, 1e-12);
  EXPECT_NEAR(d.My(), (800 + 30 + 2 / 0.15) / 2.6, 1e-12);
  const double p = force_ratio_from_torque_ratio(d, 2.0);
  // T1/T2 from the wheel equations with this p is 2.
  const auto [T1, T2] = wheel_torques(d, p, 3.0);
  EXPECT_NEAR(T1 / T2, 2.0, 1e-13);
  // Printed model geometry (4 decimals): C1_y - y1 = 0.6126, C2_y + y2 = -1.0008.
  EXPECT_NEAR(1.3 - front_distance(d, p, Reaction::Body, 0.35), 0.6126, 5e-5);
  EXPECT_NEAR(-1.3 + rear_distance(d, p, Reaction::Body, 0.35), -1.0008, 5e-5);
}

TEST(Geometry, Fig35BrakingTorques) {
  // q = 0.4 and a deceleration of 10 m/s^2 give the Fig. 3.5 torques T1 = 1147, T2 = 1687 N m.
  const auto [T1, T2] = wheel_torques(ex32(), 0.4, -10.0);
  EXPECT_NEAR(T1, 1147, 0.5);
  EXPECT_NEAR(T2, 1687, 0.5);
}

TEST(Geometry, MasslessFormsAreTheClassicalLines) {
  const TrailingArmData d = ex32().massless();
  const double p = 0.6, h = d.h, L = d.L;
  // Anti-squat: (x1 - r1)/y1 = h/(p L), (x2 - r2)/y2 = h/((1-p) L).
  EXPECT_NEAR((0.4 - d.r1) / front_distance(d, p, Reaction::Body, 0.4), h / (p * L), 1e-13);
  EXPECT_NEAR((0.4 - d.r2) / rear_distance(d, p, Reaction::Body, 0.4), h / ((1 - p) * L), 1e-13);
  // Anti-dive, outboard: x1/y1 = h/(q L), x2/y2 = h/((1-q) L).
  EXPECT_NEAR(0.3 / front_distance(d, p, Reaction::Arm, 0.3), h / (p * L), 1e-13);
  EXPECT_NEAR(0.3 / rear_distance(d, p, Reaction::Arm, 0.3), h / ((1 - p) * L), 1e-13);
}

TEST(Geometry, ArmAngleSatisfiesTheCondition) {
  const TrailingArmData d = ex32();
  for (Reaction r : {Reaction::Body, Reaction::Arm})
    for (double l : {0.4, 0.6, 0.8}) {
      const double f4 = front_arm_angle(d, 0.4, r, l), f5 = rear_arm_angle(d, 0.4, r, l);
      EXPECT_GT(f4, 0);
      EXPECT_LT(f4, std::numbers::pi);
      EXPECT_NEAR(front_condition(d, 0.4, r, l * std::cos(f4) + d.r1, l * std::sin(f4)), 0.0,
                  1e-10);
      EXPECT_NEAR(rear_condition(d, 0.4, r, l * std::cos(f5) + d.r2, l * std::sin(f5)), 0.0, 1e-10);
    }
  // Anti-squat has gamma0 = 0: tan(phi4) = (p Mx - m1)/My (analysis.md §3.6).
  const double f = front_arm_angle(d, 0.6749, Reaction::Body, 0.5);
  EXPECT_NEAR(std::tan(f), (0.6749 * d.Mx() - d.m1) / d.My(), 1e-12);
  EXPECT_THROW(front_arm_angle(d, 0.4, Reaction::Arm, 1e-3), std::runtime_error);
}

TEST(Geometry, CombinedSatisfiesBoth) {
  const TrailingArmData d = ex32();
  const double p = force_ratio_from_torque_ratio(d, 2.0), q = 0.4;
  const Pivot A = combined_front(d, p, q), B = combined_rear(d, p, q);
  EXPECT_NEAR(front_condition(d, p, Reaction::Body, A.x, A.y), 0.0, 1e-10);
  EXPECT_NEAR(front_condition(d, q, Reaction::Arm, A.x, A.y), 0.0, 1e-10);
  EXPECT_NEAR(rear_condition(d, p, Reaction::Body, B.x, B.y), 0.0, 1e-10);
  EXPECT_NEAR(rear_condition(d, q, Reaction::Arm, B.x, B.y), 0.0, 1e-10);
}

TEST(Geometry, NonPhysicalDataIsRejected) {
  TrailingArmData d = ex32();
  d.r1 = 0;
  EXPECT_THROW(d.check(), std::invalid_argument);
}

TEST(GeometryCli, VerifyShowsNoPitchWithThePerfectGeometry) {
  const std::string cmd = std::string(VSIM_BINARY) + " geometry " + VSIM_SOURCE_DIR +
                          "/vehicles/models/trailing_arm.urdf --condition anti-dive --force-ratio "
                          "0.4 --pivot-height 0.35 --verify 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  ASSERT_EQ(pclose(f), 0) << out;
  double with = 1, ref = 0;
  const auto at = out.find("max |pitch|");
  ASSERT_NE(at, std::string::npos) << out;
  ASSERT_EQ(
      std::sscanf(out.c_str() + at, "max |pitch| %lf rad with this geometry; %lf", &with, &ref), 2)
      << out;
  // Perfect anti-dive: pitch only from the finite tyre stiffness and the tolerances, far below
  // the pitch of a geometry without anti-dive.
  EXPECT_LT(with, 1e-5);
  EXPECT_GT(ref, 1e-2);
  EXPECT_LT(with, 1e-3 * ref);
}

}  // namespace
}  // namespace vsim::analysis
