// Tyre force elements (vertical contact, Magic Formula tyre with slip relaxation, wheel torque)
// and their URDF elements, against hand-derived values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/tyres/elements.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using namespace vsim;
using ::testing::HasSubstr;

constexpr double g = 9.81;

std::string model_path(const std::string& f) {
  return std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + f;
}

core::SolverOptions tight() {
  core::SolverOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  return o;
}

// A cart: body (mass m) sliding forward (x) and vertically (z), one wheel (mw, Iw, r = 0.3)
// spinning on it about +Y. The tyre element is TYRE (attributes without name/wheel).
std::string cart(const std::string& tyre, bool gravity = true, const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="cart" xmlns:vsim="https://github.com/vsim/vsim">
  <link name="world"/>
  <link name="carx"/>
  <link name="body"><inertial><mass value="400"/>
    <inertia ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10"/></inertial></link>
  <link name="wheel"><inertial><mass value="25"/>
    <inertia ixx="0.6" ixy="0" ixz="0" iyy="1.2" iyz="0" izz="0.6"/></inertial></link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="carx"/><axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/></joint>
  <joint name="z" type="prismatic"><parent link="carx"/><child link="body"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/></joint>
  <joint name="spin" type="continuous"><parent link="body"/><child link="wheel"/><axis xyz="0 1 0"/></joint>
  )" + std::string(gravity ? R"(<vsim:gravity xyz="0 0 -9.81"/>)" : "") +
         R"(
  <vsim:input name="zr"/><vsim:input name="drive"/><vsim:input name="brake"/>
  <vsim:tyre name="tyre" wheel="wheel" )" +
         tyre + R"(/>
  <vsim:wheel_torque name="torque" wheel="wheel" reaction="body" drive="drive" brake="brake"/>
  )" + extra +
         R"(
</robot>)";
}
constexpr double kMass = 425.0, kIw = 1.2, kR = 0.3;

struct Cart {
  vehicles::Vehicle veh;
  const core::Model& m;
  explicit Cart(const std::string& xml)
      : veh(vehicles::load_vehicle_from_string(xml, "cart.urdf")), m(*veh.model) {}
  int dof(const char* n) const { return m.find_dof(n); }
  int input(const char* n) const { return m.find_input(n); }
  double quantity(core::MultibodyDae& dae, const char* element, const char* q) const {
    const int e = m.find_element(element);
    const auto names = m.elements[static_cast<std::size_t>(e)]->quantity_names();
    const auto it = std::find(names.begin(), names.end(), q);
    return dae.data()
        .element_values[static_cast<std::size_t>(e)][static_cast<std::size_t>(it - names.begin())];
  }
};

Eigen::VectorXd rolling_start(const Cart& r, double v) {
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(r.m.ny());
  y0[r.m.nv() + r.dof("x")] = v;
  y0[r.m.nv() + r.dof("spin")] = v / kR;
  return y0;
}

// --- vertical contact ---------------------------------------------------------------------

TEST(VerticalContact, ForceIsPreloadPlusStiffnessTimesDeflectionAndLiftsOff) {
  Cart r(cart(R"(type="rolling" radius="0.3" kt="2e5" ct="3000" road="zr" preload="1000")", false));
  core::MultibodyDae dae(r.m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(r.m.ny()), u = Eigen::VectorXd::Zero(3);
  const int z = r.dof("z"), vz = r.m.nv() + r.dof("z");
  // Fz = 1000 + 2e5 (zr - z) - 3000 zdot while in contact, else 0; never negative.
  struct Case {
    double z, zdot, zr, expected;
  };
  const Case cases[] = {
      {0.0, 0.0, 0.0, 1000.0},
      {-0.01, 0.0, 0.0, 3000.0},
      {0.0, 0.0, 0.02, 5000.0},
      {0.004, 0.0, 0.0, 200.0},
      {0.0049, 0.0, 0.0, 20.0},
      {0.006, 0.0, 0.0, 0.0},  // lifted off: the spring would pull (-200 N)
      {0.05, -1.0, 0.0, 0.0},  // off the road, moving down: no damper force either
      {-0.002, -0.1, 0.0, 1700.0},
      {-0.002, 1.0, 0.0, 0.0},  // spring 1400 N, damper -3000 N: the contact does not pull
  };
  for (const auto& c : cases) {
    y[z] = c.z;
    y[vz] = c.zdot;
    u[r.input("zr")] = c.zr;
    dae.evaluate(y.data(), u);
    EXPECT_NEAR(r.quantity(dae, "tyre", "Fz"), c.expected, 1e-9)
        << "z " << c.z << " zdot " << c.zdot;
    EXPECT_NEAR(r.quantity(dae, "tyre", "deflection"), c.zr - c.z, 1e-15);
  }
}

TEST(VerticalContact, WithoutLiftOffTheLinearSpringMayPull) {
  // lift_off="false": the thesis's linear tyre of the gravity-free models (T1, T3).
  Cart r(
      cart(R"(type="rolling" radius="0.3" kt="2e5" ct="3000" road="zr" lift_off="false")", false));
  core::MultibodyDae dae(r.m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(r.m.ny()), u = Eigen::VectorXd::Zero(3);
  y[r.dof("z")] = 0.01;
  y[r.m.nv() + r.dof("z")] = 0.1;
  dae.evaluate(y.data(), u);
  EXPECT_NEAR(r.quantity(dae, "tyre", "Fz"), -2000.0 - 300.0, 1e-9);
}

TEST(VerticalContact, BouncingWheelLeavesTheRoadAndComesBackWithoutPulling) {
  // Dropped from 5 cm above the road without gravity preload: the force is never negative and
  // is zero exactly while the centre is above its free height.
  Cart r(cart(R"(type="rolling" radius="0.3" kt="2e5" ct="500" road="zr")", true));
  core::Simulator sim(r.m, core::InputSchedule(3), tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(r.m.ny());
  y0[r.dof("z")] = 0.05;
  sim.initialize(0.0, y0);
  bool airborne = false, landed = false;
  for (int i = 1; i <= 400; ++i) {
    sim.advance_to(0.0025 * i);
    sim.dae().evaluate(sim.y().data(), sim.inputs());
    const double fz = r.quantity(sim.dae(), "tyre", "Fz");
    const double zc = sim.y()[r.dof("z")];
    EXPECT_GE(fz, 0.0);
    if (zc > 0) {
      EXPECT_EQ(fz, 0.0);
      airborne = true;
    } else if (zc < -1e-4) {
      landed = true;
    }
  }
  EXPECT_TRUE(airborne);
  EXPECT_TRUE(landed);
}

// --- rolling disc and Magic Formula in motion ------------------------------------------------

TEST(RollingDisc, DistanceEqualsAngleTimesRadius) {
  Cart r(cart(R"(type="rolling" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::InputSchedule in(3);
  in.set(static_cast<std::size_t>(r.input("drive")),
         core::PiecewiseLinear({{0, 0}, {1, 300}, {2, 300}, {2, -200}, {3, 0}}));
  in.set(static_cast<std::size_t>(r.input("zr")), core::PiecewiseLinear({{0.5, 0}, {0.5, 0.02}}));
  core::Simulator sim(r.m, in, tight());
  sim.initialize(0.0, rolling_start(r, 1.0));
  for (int i = 1; i <= 40; ++i) {
    sim.advance_to(0.1 * i);
    EXPECT_NEAR(sim.y()[r.dof("x")], kR * sim.y()[r.dof("spin")], 1e-7) << "t " << sim.time();
  }
  // Hand check of the speed: v' = (T / r) / (m + Iw / r^2), impulse 450 - 100 N m s.
  EXPECT_NEAR(sim.y()[r.m.nv() + r.dof("x")], 1.0 + 350.0 / kR / (kMass + kIw / (kR * kR)), 1e-6);
}

TEST(RollingDisc, FreeRollingCarKeepsItsSpeed) {
  Cart r(cart(R"(type="rolling" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::Simulator sim(r.m, core::InputSchedule(3), tight());
  sim.initialize(0.0, rolling_start(r, 10.0));
  sim.advance_to(5.0);
  EXPECT_NEAR(sim.y()[r.m.nv() + r.dof("x")], 10.0, 1e-9);
}

TEST(SlipRelaxationTyre, FreeRollingCarKeepsItsSpeed) {
  // mf1987 has no rolling resistance: a car rolling at 10 m/s with no torque keeps its speed.
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::Simulator sim(r.m, core::InputSchedule(3), tight());
  sim.initialize(0.0, rolling_start(r, 10.0));
  sim.advance_to(5.0);
  EXPECT_NEAR(sim.y()[r.m.nv() + r.dof("x")], 10.0, 1e-7);
  EXPECT_NEAR(sim.y()[r.m.nv() + r.dof("spin")], 10.0 / kR, 1e-6);
}

TEST(SlipRelaxationTyre, SteadyDriveSlipMatchesTheCharacteristic) {
  // Constant drive torque T: after the relaxation transient the slip state is the slip ratio,
  // Fx = fx(Fz, kappa) of the characteristic, and the body and wheel equations hold.
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::InputSchedule in(3);
  in.set(static_cast<std::size_t>(r.input("drive")), core::PiecewiseLinear(600.0));
  core::Simulator sim(r.m, in, tight());
  sim.initialize(0.0, rolling_start(r, 5.0));
  sim.advance_to(3.0);
  sim.dae().evaluate(sim.y().data(), sim.inputs());
  const double Fx = r.quantity(sim.dae(), "tyre", "Fx");
  const double kappa = r.quantity(sim.dae(), "tyre", "slip");
  const double vx = sim.y()[r.m.nv() + r.dof("x")], w = sim.y()[r.m.nv() + r.dof("spin")];
  const auto tyre = tyres::make_tyre("mf1987");
  EXPECT_NEAR(Fx, tyre->forces({kMass * g, kappa, 0, 0, vx}).fx, 1e-6 * std::fabs(Fx));
  EXPECT_NEAR(kappa, (kR * w - vx) / vx, 1e-5);  // relaxed: the state is the slip ratio
  // Body and wheel: Fx = m x'' and T - Fx r = Iw w'' exactly; x'' from the rates.
  const Eigen::VectorXd& yp = sim.rates();
  EXPECT_NEAR(Fx, kMass * yp[r.m.nv() + r.dof("x")], 1e-6 * Fx);
  EXPECT_NEAR(600.0 - Fx * kR, kIw * yp[r.m.nv() + r.dof("spin")], 1e-6 * 600.0);
  EXPECT_GT(kappa, 0.0);
}

TEST(SlipRelaxationTyre, WheelBrakedToRestStaysAtRest) {
  // From 5 m/s with a 300 N m brake the wheel does not lock (300 / 0.3 = 1 kN << mu Fz), so
  // the car decelerates at (B / r) / (m + Iw / r^2) = 2.293 m/s^2 and stops at t = 2.18 s.
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::InputSchedule in(3);
  in.set(static_cast<std::size_t>(r.input("brake")), core::PiecewiseLinear(300.0));
  core::Simulator sim(r.m, in, tight());
  sim.initialize(0.0, rolling_start(r, 5.0));
  const double decel = 300.0 / kR / (kMass + kIw / (kR * kR));
  const int vx = r.m.nv() + r.dof("x"), w = r.m.nv() + r.dof("spin");
  double t_stop = -1;
  for (int i = 1; i <= 600 && t_stop < 0; ++i) {
    sim.advance_to(0.005 * i);
    if (sim.y()[vx] < 0.01) t_stop = sim.time();
  }
  EXPECT_NEAR(t_stop, (5.0 - 0.01) / decel, 0.02);
  // At the stop the tyre is deflected by the last braking force (1 kN over C / sigma, about
  // 2 mm); it relaxes through the low-speed damping (overdamped, time constant sigma v_low / ...
  // about 0.3 s), so the car settles by a couple of millimetres without oscillating.
  double early = 0, late = 0;
  const double x_stop = sim.y()[r.dof("x")];
  for (int i = 1; i <= 300; ++i) {
    sim.advance_to(t_stop + 1.5 + 0.01 * i);
    const double v = std::fabs(sim.y()[vx]);
    EXPECT_LT(v, 1e-4) << "t " << sim.time();
    EXPECT_LT(std::fabs(sim.y()[w]), 1e-3) << "t " << sim.time();
    EXPECT_LT(std::fabs(sim.y()[r.dof("x")] - x_stop), 5e-3);
    if (i <= 100)
      early = std::max(early, v);
    else
      late = std::max(late, v);
  }
  EXPECT_LE(late, early);  // settling, not oscillating
  EXPECT_LT(late, 1e-5);
}

TEST(SlipRelaxationTyre, ForceIsContinuousThroughZeroSpeed) {
  // Fx as the forward speed passes through zero at a fixed wheel spin and relaxed slip state:
  // finite everywhere and Lipschitz (no jump), with the slope bounded by the low-speed damping
  // C / v_low plus the relaxation slope (C = slip stiffness at the load).
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::MultibodyDae dae(r.m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(r.m.ny()), u = Eigen::VectorXd::Zero(3);
  y[r.m.nv() + r.dof("spin")] = 0.05;
  y[2 * r.m.nv()] = 0.01;  // the slip state
  const auto tyre = tyres::make_tyre("mf1987");
  const double C = tyre->longitudinal_slip_stiffness(kMass * g);
  double prev = std::nan("");
  const double dv = 1e-4;
  for (int i = -1000; i <= 1000; ++i) {
    y[r.m.nv() + r.dof("x")] = i * dv;
    dae.evaluate(y.data(), u);
    const double fx = r.quantity(dae, "tyre", "Fx");
    ASSERT_TRUE(std::isfinite(fx));
    if (!std::isnan(prev)) {
      EXPECT_LT(std::fabs(fx - prev), 1.3 * C / 1.0 * dv + 1e-9) << "v " << i * dv;
    }
    prev = fx;
  }
}

TEST(SlipRelaxationTyre, DrivenThroughStandstillIntoReverseRunsSmoothly) {
  // A forward-rolling car driven backwards: the speed passes through zero without solver
  // trouble and the motion equations hold (Fx = m x'') on both sides.
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::InputSchedule in(3);
  in.set(static_cast<std::size_t>(r.input("drive")), core::PiecewiseLinear(-400.0));
  core::Simulator sim(r.m, in, tight());
  sim.initialize(0.0, rolling_start(r, 1.0));
  sim.advance_to(2.0);
  const double v_end = sim.y()[r.m.nv() + r.dof("x")];
  // Hand: v' ~ -(400/0.3)/(m + Iw/r^2) = -3.058 m/s^2 (small slip).
  EXPECT_NEAR(v_end, 1.0 - 2.0 * 400.0 / kR / (kMass + kIw / (kR * kR)), 0.05);
  EXPECT_LT(sim.stats().nonlinear_failures + sim.stats().error_test_failures, 50);
}

TEST(SlipRelaxationTyre, TirFileIsResolvedRelativeToTheModelFile) {
  // A .tir characteristic named relative to the model file, its radius from UNLOADED_RADIUS;
  // the element evaluates the file's characteristic at its load.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vsim_tir_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "tyres");
  std::filesystem::copy_file(std::string(VSIM_SOURCE_DIR) + "/tyres/data/example_205_60R15.tir",
                             dir / "tyres" / "t.tir",
                             std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream f(dir / "cart.urdf");
    f << cart(R"(type="magic_formula" model="tyres/t.tir" kt="2e5" road="zr" preload="4000")");
  }
  const vehicles::Vehicle veh = vehicles::load_vehicle(dir / "cart.urdf");
  std::filesystem::remove_all(dir);
  const core::Model& m = *veh.model;
  const auto* el = dynamic_cast<const tyres::SlipRelaxationTyre*>(m.elements[0].get());
  ASSERT_NE(el, nullptr);
  const auto tir =
      tyres::make_tyre(std::string(VSIM_SOURCE_DIR) + "/tyres/data/example_205_60R15.tir");
  EXPECT_EQ(el->params().contact.radius, tir->unloaded_radius());
  EXPECT_GT(tir->unloaded_radius(), 0.2);
  // Rolling at 10 m/s with the slip state at 0.05: Fx is the file's fx(4000 N, 0.05).
  core::MultibodyDae dae(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny());
  y[m.nv() + m.find_dof("x")] = 10.0;
  y[m.nv() + m.find_dof("spin")] = 10.0 / tir->unloaded_radius();
  y[2 * m.nv()] = 0.05;
  dae.evaluate(y.data(), Eigen::VectorXd::Zero(3));
  EXPECT_NEAR(dae.data().element_values[0][0], tir->forces({4000.0, 0.05, 0.0, 0.0, 10.0}).fx,
              1e-9);
}

TEST(SlipRelaxationTyre, LateralForceBalancesASideLoadAtTheRelaxedSlipAngle) {
  // A cart that can also slide sideways, rolling at 10 m/s on a .tir tyre with lateral="true",
  // pushed left by 500 N: it settles to a constant sideways drift with slip angle a = vy/vx
  // and the characteristic's fy(Fz, 0, a) = -500 N (force balance), no sideways acceleration.
  const std::string tir = std::string(VSIM_SOURCE_DIR) + "/tyres/data/example_205_60R15.tir";
  std::string xml =
      cart(R"(type="magic_formula" model=")" + tir +
               R"(" radius="0.3" kt="2e5" road="zr" preload="4169.25" lateral="true")",
           true,
           R"(<vsim:point name="P" link="body" xyz="0 0 0"/>
  <vsim:line_force name="side" point="P" direction="0 1 0" constant="500"/>)");
  const std::string old = R"(<joint name="z" type="prismatic"><parent link="carx"/>)";
  xml.replace(
      xml.find(old), old.size(),
      R"(<joint name="y" type="prismatic"><parent link="carx"/><child link="cary"/><axis xyz="0 1 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/></joint>
  <joint name="z" type="prismatic"><parent link="cary"/>)");
  xml.replace(xml.find(R"(<link name="body">)"), 18, R"(<link name="cary"/><link name="body">)");
  Cart r(xml);
  core::SolverOptions o = tight();
  core::Simulator sim(r.m, core::InputSchedule(3), o);
  const auto tyre = tyres::make_tyre(tir);
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(r.m.ny());
  y0[r.m.nv() + r.dof("x")] = 10.0;
  y0[r.m.nv() + r.dof("spin")] = 10.0 / 0.3;
  sim.initialize(0.0, y0);
  sim.advance_to(3.0);
  sim.dae().evaluate(sim.y().data(), sim.inputs());
  const double Fy = r.quantity(sim.dae(), "tyre", "Fy");
  const double alpha = r.quantity(sim.dae(), "tyre", "slip_angle");
  const double kappa = r.quantity(sim.dae(), "tyre", "slip");
  const double Fz = r.quantity(sim.dae(), "tyre", "Fz");
  const double vx = sim.y()[r.m.nv() + r.dof("x")], vy = sim.y()[r.m.nv() + r.dof("y")];
  EXPECT_NEAR(Fy, -500.0, 0.5);
  EXPECT_NEAR(alpha, vy / vx, 1e-4 * std::fabs(alpha) + 1e-9);
  EXPECT_NEAR(tyre->forces({Fz, kappa, alpha, 0.0, vx}).fy, Fy, 1e-6);
  EXPECT_GT(vy, 0.0);  // drifting left: the tyre pushes right
  EXPECT_LT(std::fabs(sim.rates()[r.m.nv() + r.dof("y")]), 1e-3);
}

// --- the anti-squat regression of analysis.md 3.7 -------------------------------------------

TEST(RigidWheels, PerfectAntiSquatKeepsThePitchAtZero) {
  // Ch. 9 geometry = design (1) of Ex. 3.2 with p from T1/T2 = 2: any drive with that ratio
  // leaves the body unpitched (App. B.1); the inboard-braking run with the same ratio too.
  vehicles::LoadOptions o;
  o.parameter_set = "fig3_5_anti_squat";
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("trailing_arm_rigid.urdf"), o);
  const core::Model& m = *veh.model;
  core::InputSchedule in(m.inputs.size());
  in.set(static_cast<std::size_t>(m.find_input("drive1")),
         core::PiecewiseLinear({{0, 0}, {1, 1200}, {2, 1200}, {2.5, 300}}));
  in.set(static_cast<std::size_t>(m.find_input("drive2")),
         core::PiecewiseLinear({{0, 0}, {1, 600}, {2, 600}, {2.5, 150}}));
  core::Simulator sim(m, in, tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[m.nv() + m.find_dof("body.t1")] = 15.0;
  std::vector<bool> keep_v(static_cast<std::size_t>(m.nv()), false);
  keep_v[static_cast<std::size_t>(m.find_dof("body.t1"))] = true;
  sim.initialize(0.0, y0, {}, keep_v);
  double worst = 0;
  for (int i = 1; i <= 30; ++i) {
    sim.advance_to(0.1 * i);
    worst = std::max(worst, std::fabs(sim.y()[m.find_dof("body.r")]));
  }
  // The designs' coordinates are rounded to 0.1 mm; the pitch would be ~1e-2 rad without them.
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(sim.y()[m.nv() + m.find_dof("body.t1")], 20.0);
}

// --- the E.1 full car -------------------------------------------------------------------------

TEST(FullCarNonlinear, StaticTyreLoadsAndEquilibriumAtNominal) {
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("full_car_nonlinear.urdf"));
  const core::Model& m = *veh.model;
  core::MultibodyDae dae(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny()), yp(m.ny());
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  dae.consistent_rates(y.data(), u, yp.data());
  // tyres.md 5.3: ms g L_other / (2 L) + (m_i + Mwheel) g.
  const double front = 1600 * g * 1.35 / (2 * 2.5) + 50 * g;  // 4728.4 N
  const double rear = 1600 * g * 1.15 / (2 * 2.5) + 50 * g;   // 4100.6 N
  EXPECT_NEAR(front, 4730, 5);
  EXPECT_NEAR(rear, 4100, 5);
  for (int i = 1; i <= 4; ++i) {
    const int e = m.find_element("tyre" + std::to_string(i));
    EXPECT_NEAR(dae.data().element_values[static_cast<std::size_t>(e)][1], i <= 2 ? front : rear,
                1e-6);
  }
  // The nominal configuration is the static equilibrium: every acceleration is zero.
  EXPECT_LT(yp.segment(m.nv(), m.nv()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(FullCarNonlinear, MagicFormulaVariantOfTheTrailingArmStartsInEquilibrium) {
  // FLAG T-b: gravity with preload="auto" on struts and tyres. Tyre loads from the lever
  // balance of each massless arm (hand): the static loads are the axle shares of ms g plus m g.
  const vehicles::Vehicle veh = vehicles::load_vehicle(model_path("trailing_arm_mf.urdf"));
  const core::Model& m = *veh.model;
  core::MultibodyDae dae(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny()), yp(m.ny());
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  dae.consistent_rates(y.data(), u, yp.data());
  EXPECT_LT(yp.segment(m.nv(), m.nv()).cwiseAbs().maxCoeff(), 1e-8);
  const double each = 1600 * g / 2 + 100 * g;  // CG midway between the axles (1.3 m each)
  for (const char* t : {"tyre1", "tyre2"})
    EXPECT_NEAR(dae.data().element_values[static_cast<std::size_t>(m.find_element(t))][1], each,
                1e-6);
}

// --- wheel torque -----------------------------------------------------------------------------

TEST(WheelTorque, DahlBrakeTorqueAndStateRate) {
  // T = D - |B| z and theta_b z' = w - |w| z (theta_b = 1e-3 rad by default).
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::MultibodyDae dae(r.m);
  const int nv = r.m.nv();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(r.m.ny()), yp(r.m.ny()), u = Eigen::VectorXd::Zero(3);
  const int zi = 2 * nv + r.m.state_offset(r.m.find_element("torque"));
  u[r.input("brake")] = -500;  // the sign of a brake command is ignored
  u[r.input("drive")] = 100;
  struct Case {
    double spin, z, torque, rate;
  };
  const Case cases[] = {{0.0, 0.0, 100.0, 0.0},    {0.0, 0.7, -250.0, 0.0},
                        {1.0, 0.5, -150.0, 500.0}, {-1.0, 0.5, -150.0, -1500.0},
                        {2.0, 1.0, -400.0, 0.0},   {-2.0, -1.0, 600.0, 0.0}};
  for (const auto& c : cases) {
    y[nv + r.dof("spin")] = c.spin;
    y[nv + r.dof("x")] = c.spin * kR;
    y[zi] = c.z;
    dae.consistent_rates(y.data(), u, yp.data());
    EXPECT_NEAR(r.quantity(dae, "torque", "torque"), c.torque, 1e-9) << "spin " << c.spin;
    EXPECT_NEAR(yp[zi], c.rate, 1e-9) << "spin " << c.spin;
  }
}

TEST(WheelTorque, BrakeHoldsAStaticTorqueWithoutCreeping) {
  // At rest, a 200 N m drive against a 300 N m brake: the car must not move (it would
  // accelerate at 1.5 m/s^2 without the brake).
  Cart r(cart(
      R"(type="magic_formula" model="mf1987" radius="0.3" kt="2e5" road="zr" preload="auto")"));
  core::InputSchedule in(3);
  in.set(static_cast<std::size_t>(r.input("brake")), core::PiecewiseLinear(300.0));
  in.set(static_cast<std::size_t>(r.input("drive")), core::PiecewiseLinear({{0.5, 0}, {1.0, 200}}));
  core::Simulator sim(r.m, in, tight());
  sim.initialize(0.0, Eigen::VectorXd::Zero(r.m.ny()));
  sim.advance_to(2.5);
  // Settled within the brake's stick angle (z = 2/3 needs ln 3 theta_b) and the tyre's
  // longitudinal deflection (667 N over C / sigma): a fraction of a millimetre.
  const double x_settled = sim.y()[r.dof("x")];
  EXPECT_LT(std::fabs(x_settled), 2e-3);
  for (int i = 1; i <= 30; ++i) {
    sim.advance_to(2.5 + 0.1 * i);
    EXPECT_NEAR(sim.y()[r.dof("x")], x_settled, 1e-7) << "t " << sim.time();
    EXPECT_LT(std::fabs(sim.y()[r.m.nv() + r.dof("x")]), 1e-6) << "t " << sim.time();
  }
  sim.dae().evaluate(sim.y().data(), sim.inputs());
  EXPECT_NEAR(r.quantity(sim.dae(), "torque", "brake"), -200.0, 1e-3);
}

TEST(WheelTorque, GateTablesOfSpinAndSpeed) {
  // brake_spin_gate "0 0; 0 1; 2 1" (the thesis's TB): no brake while spinning backwards.
  // drive_speed_gate "0 1; 10 1; 12 0": the drive fades from 10 to 12 m/s.
  const std::string xml = cart(R"(type="rolling" radius="0.3" kt="2e5" road="zr")", false);
  std::string x2 = xml;
  x2.replace(
      x2.find(R"(drive="drive" brake="brake")"), 27,
      R"(drive="drive" brake="brake" brake_spin_gate="0 0; 0 1; 2 1" drive_speed_gate="0 1; 10 1; 12 0")");
  Cart r(x2);
  core::MultibodyDae dae(r.m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(r.m.ny()), u = Eigen::VectorXd::Zero(3);
  u[r.input("brake")] = 500;
  y[2 * r.m.nv() + r.m.state_offset(r.m.find_element("torque"))] = 1.0;  // slipping brake, z = 1
  y[r.m.nv() + r.dof("spin")] = -1.0;
  dae.evaluate(y.data(), u);
  EXPECT_NEAR(r.quantity(dae, "torque", "brake"), 0.0, 1e-12);
  y[r.m.nv() + r.dof("spin")] = 1.0;
  dae.evaluate(y.data(), u);
  EXPECT_NEAR(r.quantity(dae, "torque", "brake"), -500.0, 1e-9);
  u[r.input("brake")] = 0;
  u[r.input("drive")] = 200;
  y[r.m.nv() + r.dof("x")] = 11.0;
  dae.evaluate(y.data(), u);
  EXPECT_NEAR(r.quantity(dae, "torque", "drive"), 100.0, 1e-9);
}

// --- errors -----------------------------------------------------------------------------------

std::string load_error(const std::string& xml) {
  try {
    vehicles::load_vehicle_from_string(xml, "bad.urdf");
  } catch (const vehicles::LoadError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TyreElementErrors, NameFileLineElementAndWhatWasExpected) {
  // The tyre element is on line 17 of the cart, the wheel torque on line 18.
  EXPECT_THAT(load_error(cart(R"(type="slick" radius="0.3")")),
              AllOf(HasSubstr("bad.urdf:17: <vsim:tyre name=\"tyre\">: attribute 'type'"),
                    HasSubstr("rolling"), HasSubstr("magic_formula")));
  EXPECT_THAT(load_error(cart(R"(type="rolling" radius="0.3")")),
              HasSubstr("bad.urdf:17: <vsim:tyre name=\"tyre\">: attribute 'kt': expected a "
                        "number, but it is missing"));
  EXPECT_THAT(load_error(cart(R"(type="rolling" radius="-0.3" kt="1e5")")),
              HasSubstr("attribute 'radius': expected a positive number, found \"-0.3\""));
  EXPECT_THAT(load_error(cart(R"(type="rigid" radius="0.3" kt="1e5")")),
              HasSubstr("bad.urdf:17: <vsim:tyre name=\"tyre\">: unknown attribute 'kt'"));
  EXPECT_THAT(load_error(cart(R"(type="magic_formula" model="mf2099" radius="0.3" kt="1e5")")),
              AllOf(HasSubstr("bad.urdf:17: <vsim:tyre name=\"tyre\">: attribute 'model': "),
                    HasSubstr("mf2099")));
  EXPECT_THAT(load_error(cart(R"(type="magic_formula" model="nothere.tir" radius="0.3" kt="1e5")")),
              AllOf(HasSubstr("bad.urdf:17: <vsim:tyre name=\"tyre\">: attribute 'model': "),
                    HasSubstr("nothere.tir")));
  EXPECT_THAT(load_error(cart(R"(type="magic_formula" model="mf1987" kt="1e5")")),
              HasSubstr("attribute 'radius': expected the wheel radius (m), a positive number"));
  EXPECT_THAT(load_error(cart(R"(type="rolling" radius="0.3" kt="1e5" road="zz")")),
              HasSubstr("attribute 'road': expected the name of a declared input"));
  EXPECT_THAT(load_error(cart(R"(type="rolling" radius="0.3" kt="1e5" preload="lots")")),
              HasSubstr("attribute 'preload': expected a number, found \"lots\""));
  std::string not_wheel = cart(R"(type="rolling" radius="0.3" kt="1e5")");
  not_wheel.replace(not_wheel.find(R"(wheel="wheel" type)"), 13, R"(wheel="body")");
  EXPECT_THAT(
      load_error(not_wheel),
      HasSubstr("attribute 'wheel': expected a wheel link on a revolute or continuous joint"));
}

// The .tir options of the magic_formula tyre element reach the characteristic (issue 17).
TEST(TyreElementErrors, TirOptionsArePassedToTheCharacteristic) {
  const std::string tir = std::string(VSIM_SOURCE_DIR) + "/tyres/data/example_205_60R15.tir";
  const std::string base = R"(type="magic_formula" model=")" + tir + R"(" kt="1e5" )";
  EXPECT_THAT(load_error(cart(base + R"(turn_slip="true")")),
              AllOf(HasSubstr("bad.urdf:17: <vsim:tyre name=\"tyre\">: attribute 'model': "),
                    HasSubstr("turn slip is not modelled")));
  EXPECT_THAT(load_error(cart(base + R"(limits="maybe")")),
              HasSubstr("option limits: expected 'clip', 'warn' or 'off', found 'maybe'"));
  EXPECT_THAT(load_error(cart(base + R"(equations="pac")")),
              HasSubstr("option equations: expected 'mf-tyre' or 'book'"));
  EXPECT_THAT(load_error(cart(base + R"(pressure="-2")")),
              HasSubstr("attribute 'pressure': expected a positive number"));
  // Valid options load (the example's NOMPRES allows a pressure).
  EXPECT_EQ(load_error(cart(base + R"(pressure="200000" limits="off" equations="book" )"
                                   R"(alpha_star="tan")")),
            "(no error)");
}

TEST(WheelTorqueErrors, NameFileLineElementAndWhatWasExpected) {
  const std::string ok = cart(R"(type="rolling" radius="0.3" kt="1e5")");
  auto with = [&](const std::string& attrs) {
    std::string x = ok;
    const std::string old = R"(reaction="body" drive="drive" brake="brake")";
    x.replace(x.find(old), old.size(), attrs);
    return load_error(x);
  };
  EXPECT_THAT(with(R"(reaction="body")"),
              HasSubstr("bad.urdf:18: <vsim:wheel_torque name=\"torque\">: expected a 'drive' or a "
                        "'brake' attribute"));
  EXPECT_THAT(with(R"(reaction="body" brake="brake" brake_spin_gate="0 0; 1")"),
              HasSubstr("attribute 'brake_spin_gate': expected a table \"x y; x y; ...\""));
  EXPECT_THAT(with(R"(reaction="body" brake="brake" brake_spin_gate="1 0; 0 1")"),
              HasSubstr("attribute 'brake_spin_gate': expected a table"));
  EXPECT_THAT(with(R"(reaction="body" brake="brake" outboard="1")"),
              HasSubstr("'outboard' needs 'brake_reaction'"));
  EXPECT_THAT(with(R"(reaction="body" brake="brake" brake_reaction="body" outboard="1.5")"),
              HasSubstr("attribute 'outboard': expected a number from 0"));
  EXPECT_THAT(with(R"(reaction="wheel" drive="drive")"),
              HasSubstr("attribute 'reaction': expected a link other than 'wheel'"));
  EXPECT_THAT(with(R"(reaction="body" drive_gain="2" brake="brake")"),
              HasSubstr("'drive_gain' needs 'drive'"));
  EXPECT_THAT(with(R"(reaction="body" brake="brake" brake_torque="3")"),
              HasSubstr("unknown attribute 'brake_torque'"));
}

}  // namespace
