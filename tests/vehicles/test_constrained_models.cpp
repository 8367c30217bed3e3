// The shipped closed-loop and rolling models (trailing arm M7, double wishbone M8/M9): the
// wheel-centre path against an independent four-bar solution, rolling distance against
// wheel angle x radius, constraint drift over long runs, energy in an undamped closed loop,
// and loader errors of the constraint elements.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

using core::Vec3;

std::string model_path(const std::string& f) {
  return std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + f;
}

core::SolverOptions tight() {
  core::SolverOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  return o;
}

// 2-D helpers in the (Y, Z) plane.
using V2 = Eigen::Vector2d;
V2 rot(double a, const V2& r) {
  return {std::cos(a) * r.x() - std::sin(a) * r.y(), std::sin(a) * r.x() + std::cos(a) * r.y()};
}
V2 circles(const V2& p, double rp, const V2& o, double ro, const V2& near) {
  const double d = (o - p).norm(), l = (rp * rp - ro * ro + d * d) / (2 * d);
  const double h = std::sqrt(rp * rp - l * l);
  const V2 e = (o - p) / d, n(-e.y(), e.x());
  const V2 s1 = p + l * e + h * n, s2 = p + l * e - h * n;
  return (s1 - near).norm() < (s2 - near).norm() ? s1 : s2;
}
// A step from 0 to `value` at time t (a repeated abscissa is a step).
core::PiecewiseLinear step(double t, double value) {
  return core::PiecewiseLinear({{t, 0.0}, {t, value}});
}
double angle(const V2& v) { return std::atan2(v.y(), v.x()); }

TEST(DoubleWishboneHalf, WheelCentreFollowsTheFourBarSolvedByCircleIntersection) {
  // Spec M8 points of side 1 (listing x, y) -> ISO (Y, Z) = (y, -x), relative to Q.
  const V2 A(-1.0, -0.25), B(-0.94, 0.05), C0(-1.4, -0.15), D0(-1.4, -0.25), P0(-1.5, -0.2);
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("double_wishbone_half.urdf"));
  const core::Model& m = *veh.model;
  core::InputSchedule in(m.inputs.size());
  in.set(static_cast<std::size_t>(m.find_input("zr1")), step(0.05, 0.03));
  in.set(static_cast<std::size_t>(m.find_input("Fpsi")), step(0.3, 40.0));
  core::Simulator sim(m, in, tight());
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  const int ty = m.find_dof("body.t1"), tz = m.find_dof("body.t2"), tr = m.find_dof("body.r");
  const int up = m.find_dof("upper1"), P1 = m.find_point("P1");
  core::Data d(m);
  V2 D_prev = D0;
  double worst = 0, travel = 0;
  for (int i = 1; i <= 300; ++i) {
    sim.advance_to(0.005 * i);
    const Eigen::VectorXd& y = sim.y();
    // Body-frame four-bar: upper wishbone angle fixes C; D on circles about C and A.
    const V2 C = B + rot(y[up], C0 - B);
    const V2 D = circles(C, (D0 - C0).norm(), A, (D0 - A).norm(), D_prev);
    D_prev = D;
    const V2 P = C + rot(angle(D - C) - angle(D0 - C0), P0 - C0);
    // Body pose: Q at (t1, 0.35 + t2), roll r about +X (rotates Y towards Z).
    const V2 P_world = V2(y[ty], 0.35 + y[tz]) + rot(y[tr], P);
    forward_kinematics(m, d, y.head(m.nv()), y.segment(m.nv(), m.nv()));
    const Vec3 p = core::point_position(m, d, P1);
    worst = std::max(worst, (V2(p.y(), p.z()) - P_world).norm());
    travel = std::max(travel, std::fabs(p.z() - (0.35 - 0.2)));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(travel, 0.01);  // the wheel moved
}

TEST(TrailingArm, DistanceTravelledEqualsWheelAngleTimesRadius) {
  // No slip on flat ground: x_C(t) - x_C(0) = -r (phi_abs(t) - phi_abs(0)), forward rolling
  // being a negative spin about the listing's z (= -Y).
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("trailing_arm.urdf"));
  const core::Model& m = *veh.model;
  core::InputSchedule in(m.inputs.size());
  in.set(static_cast<std::size_t>(m.find_input("T2")),
         core::PiecewiseLinear({{0, 0}, {0.5, -1500}, {1.0, -1500}, {1.0, 400}}));
  in.set(static_cast<std::size_t>(m.find_input("zr1")), step(0.7, 0.02));
  core::Simulator sim(m, in, tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[m.nv() + m.find_dof("body.t1")] = 2.0;  // 2 m/s; the wheel spins follow from A v = 0
  std::vector<bool> keep_v(static_cast<std::size_t>(m.nv()), false);
  keep_v[static_cast<std::size_t>(m.find_dof("body.t1"))] = true;
  sim.initialize(0.0, y0, {}, keep_v);
  EXPECT_NEAR(sim.y()[m.nv() + m.find_dof("body.t1")], 2.0, 1e-15);
  const int r = m.find_dof("body.r"), lead = m.find_dof("lead_pin"), s1 = m.find_dof("spin1");
  const int tail = m.find_dof("tail_pin"), s2 = m.find_dof("spin2");
  const int C1 = m.find_point("C1"), C2 = m.find_point("C2");
  const double r1 = 0.15, r2 = 0.15;
  core::Data d(m);
  double worst = 0, worst_av = 0, dist = 0;
  for (int i = 1; i <= 400; ++i) {
    sim.advance_to(0.005 * i);
    const Eigen::VectorXd& y = sim.y();
    forward_kinematics(m, d, y.head(m.nv()), y.segment(m.nv(), m.nv()));
    const double x1 = core::point_position(m, d, C1).x() - 1.3;
    const double x2 = core::point_position(m, d, C2).x() + 1.3;
    worst = std::max(worst, std::fabs(x1 + r1 * (y[r] + y[lead] + y[s1])));
    worst = std::max(worst, std::fabs(x2 + r2 * (y[r] + y[tail] + y[s2])));
    worst_av = std::max(worst_av, sim.constraint_violation().second);
    dist = x1;
  }
  EXPECT_GT(dist, 4.0);  // it drove several metres
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(worst_av, 1e-6);
}

TEST(DoubleWishboneFull, ConstraintDriftStaysBoundedOverALongRun) {
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("double_wishbone_full.urdf"));
  const core::Model& m = *veh.model;
  core::InputSchedule in(m.inputs.size());
  in.set(static_cast<std::size_t>(m.find_input("zr1")), step(0.1, 0.02));
  in.set(static_cast<std::size_t>(m.find_input("zr4")), step(2.0, -0.02));
  in.set(static_cast<std::size_t>(m.find_input("Tphi")), step(5.0, 200));
  core::SolverOptions o;  // default tolerances: what users run with
  core::Simulator sim(m, in, o);
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  double g = 0, gv = 0;
  for (int i = 1; i <= 200; ++i) {
    sim.advance_to(0.1 * i);  // 20 s
    const auto [a, b] = sim.constraint_violation();
    g = std::max(g, a);
    gv = std::max(gv, b);
  }
  RecordProperty("max_g_m", std::to_string(g));
  RecordProperty("max_Gv_m_per_s", std::to_string(gv));
  EXPECT_LT(g, 1e-8);
  EXPECT_LT(gv, 1e-6);
}

TEST(DoubleWishboneHalf, UndampedClosedLoopConservesEnergy) {
  vehicles::LoadOptions lo;
  lo.overrides = {{"c1", "0"}, {"c2", "0"}};
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("double_wishbone_half.urdf"), lo);
  const core::Model& m = *veh.model;
  core::Simulator sim(m, core::InputSchedule(m.inputs.size()), tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[m.nv() + m.find_dof("body.t2")] = 0.2;  // heave
  y0[m.nv() + m.find_dof("body.r")] = 0.1;   // roll
  std::vector<bool> keep(static_cast<std::size_t>(m.nv()), false);
  keep[static_cast<std::size_t>(m.find_dof("body.t2"))] = true;
  keep[static_cast<std::size_t>(m.find_dof("body.r"))] = true;
  sim.initialize(0.0, y0, {}, keep);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  const double E0 = sim.dae().energy(sim.y().data(), u);
  double worst = 0;
  for (int i = 1; i <= 100; ++i) {
    sim.advance_to(0.05 * i);
    worst = std::max(worst, std::fabs(sim.dae().energy(sim.y().data(), u) - E0));
  }
  EXPECT_GT(E0, 1.0);
  EXPECT_LT(worst, 1e-6 * E0);
}

vehicles::Vehicle load_text(const std::string& body) {
  const std::string xml = R"(<robot name="t" xmlns:vsim="v">
  <link name="world"/><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="ja" type="continuous"><parent link="world"/><child link="a"/><axis xyz="0 1 0"/></joint>
  <joint name="jb" type="continuous"><parent link="world"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 1 0"/></joint>
  <vsim:point name="pa" link="a" xyz="0.5 0 0"/><vsim:point name="pb" link="b" xyz="-0.5 0 0"/>
)" + body + "\n</robot>";
  return vehicles::load_vehicle_from_string(xml, "m.urdf");
}

void expect_error(const std::string& body, const std::string& what) {
  try {
    load_text(body);
    FAIL() << "expected an error containing: " << what;
  } catch (const vehicles::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ConstraintElements, LoadAndReportErrorsWithFileLineAndElement) {
  const vehicles::Vehicle v =
      load_text(R"(<vsim:loop name="l" point1="pa" point2="pb" direction="0 0 1" dependent="jb"/>)");
  ASSERT_EQ(v.model->position_constraints.size(), 1u);
  EXPECT_EQ(v.model->position_constraints[0].preferred_dependent, std::vector<int>{1});
  expect_error(R"(<vsim:loop name="l" point1="pa" point2="pb" direction="0 0 1" colour="red"/>)",
               "m.urdf:7: <vsim:loop name=\"l\">: unknown attribute 'colour'");
  expect_error(R"(<vsim:loop name="l" point1="pa" point2="pq" direction="0 0 1"/>)",
               "attribute 'point2': expected the name of a declared point");
  expect_error(R"(<vsim:loop name="l" point1="pa" point2="pb" direction="0 0 1" frame="link zz"/>)",
               "attribute 'frame'");
  expect_error(R"(<vsim:loop name="l" point1="pa" point2="pb" direction="0 0 1" dependent="jc"/>)",
               "m.urdf:7: <vsim:loop name=\"l\">: attribute 'dependent': 'jc' is not a joint coordinate");
  expect_error(R"(<vsim:loop name="l1" point1="pa" point2="pb" direction="0 0 1"/>
  <vsim:loop name="l2" point1="pa" point2="pb" direction="0 0 1"/>)",
               "not independent");
  expect_error(R"(<vsim:rolling name="r" wheel_link="a" centre_point="pb" radius="0.1"/>)",
               "attribute 'centre_point': expected a point on link 'a'");
  expect_error(R"(<vsim:rolling name="r" wheel_link="a" centre_point="pa" radius="-1"/>)",
               "attribute 'radius': expected a positive number");
  expect_error(R"(<vsim:rolling name="r" wheel_link="a" centre_point="pa" radius="0.1" up="1 0 0"/>)",
               "attribute 'up': expected a direction perpendicular to 'forward'");
  expect_error(R"(<vsim:speed_constraint name="s" point="pa"/>)",
               "attribute 'direction': expected three numbers");
}

}  // namespace
}  // namespace vsim
