// The Magic Formula tyre element with a scenario-driven inflation pressure (pressure_change)
// and with the tyre's moments applied (moments="true"), against MFeval's tables
// (tests/tyres/data), closed forms and the equations of motion.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/data.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/tyres/elements.hpp"
#include "vsim/tyres/magic_formula.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using namespace vsim;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kTir =
    std::string(VSIM_SOURCE_DIR) + "/tests/tyres/data/MFeval_MagicFormula61.tir";
constexpr double kR0 = 0.393581;              // its UNLOADED_RADIUS
constexpr double kNomPres = 260000.0;         // its NOMPRES and INFLPRES
constexpr double kLowPres = 0.85 * kNomPres;  // 221000 Pa, the tables' second pressure
constexpr double kMass = 425.0, kIw = 1.2;    // the cart's body + wheel, wheel spin inertia

int element_quantity(const core::Model& m, const char* element, const char* q) {
  const auto names =
      m.elements[static_cast<std::size_t>(m.find_element(element))]->quantity_names();
  return static_cast<int>(std::find(names.begin(), names.end(), q) - names.begin());
}
double quantity(const core::Model& m, const core::Data& d, const char* q) {
  return d.element_values[static_cast<std::size_t>(m.find_element("tyre"))]
                         [static_cast<std::size_t>(element_quantity(m, "tyre", q))];
}

// --- the rig: every contact force and moment is a generalised force of its own joint --------
// x, y, z translate the body; yaw turns about the vertical through the wheel centre (and the
// contact point), roll about the x axis through the contact point, spin about the axle. Then
// Q_x = Fx, Q_y = Fy, Q_z = Fz, Q_yaw = Mz, Q_roll = Mx, Q_spin = My - R0 Fx.
std::string rig(const std::string& tyre_attrs) {
  return R"(<?xml version="1.0"?>
<robot name="rig" xmlns:vsim="https://github.com/vsim/vsim">
  <link name="world"/><link name="carx"/><link name="cary"/><link name="yaw"/><link name="hub"/>
  <link name="body"><inertial><mass value="400"/>
    <inertia ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10"/></inertial></link>
  <link name="wheel"><inertial><mass value="25"/>
    <inertia ixx="0.6" ixy="0" ixz="0" iyy="1.2" iyz="0" izz="0.6"/></inertial></link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="carx"/><axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/></joint>
  <joint name="y" type="prismatic"><parent link="carx"/><child link="cary"/><axis xyz="0 1 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/></joint>
  <joint name="z" type="prismatic"><parent link="cary"/><child link="body"/>
    <origin xyz="0 0 0.393581"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/></joint>
  <joint name="yaw" type="continuous"><parent link="body"/><child link="yaw"/><axis xyz="0 0 1"/></joint>
  <joint name="roll" type="continuous"><parent link="yaw"/><child link="hub"/>
    <origin xyz="0 0 -0.393581"/><axis xyz="1 0 0"/></joint>
  <joint name="spin" type="continuous"><parent link="hub"/><child link="wheel"/>
    <origin xyz="0 0 0.393581"/><axis xyz="0 1 0"/></joint>
  <vsim:input name="zr"/><vsim:input name="dp"/>
  <vsim:tyre name="tyre" wheel="wheel" type="magic_formula" model=")" +
         kTir + R"(" kt="2e5" road="zr" preload="6752" lateral="true" )" + tyre_attrs + R"(/>
</robot>)";
}

struct Row {
  double fz, kappa, alpha, gamma, pressure, vx, fx, fy, mx, my, mz;
};

// The limits = clip, alpha_star = plain rows of MFeval's table of the file.
std::vector<Row> mfeval_rows() {
  std::ifstream in(std::string(VSIM_SOURCE_DIR) +
                   "/tests/tyres/data/MFeval_MagicFormula61.mfeval.csv");
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f.size() != 13 || f[0] != "clip" || f[1] != "plain") continue;
    std::vector<double> v;
    for (std::size_t i = 2; i < 13; ++i) v.push_back(std::stod(f[i]));
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10]});
  }
  return rows;
}

// Generalised forces of the elements alone at the state of `dae`'s last evaluation: the
// inverse dynamics at zero acceleration without and with the elements' forces.
Eigen::VectorXd element_generalised_forces(const core::Model& m, core::MultibodyDae& dae) {
  core::Data d = dae.data();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv());
  core::rnea(m, d, zero);
  const Eigen::VectorXd with = d.tau;
  for (auto& f : d.f_ext) f.setZero();
  core::rnea(m, d, zero);
  return d.tau - with;
}

TEST(TyrePressureInput, RigForcesAndMomentsAreMfevalsAtTheInputPressure) {
  // At every zero-camber point of MFeval's table, at both of its pressures: the rig moving at
  // the table's speed with the slip states at the table's slip and slip angle, the road raised
  // to give the table's load, and the pressure input at (table pressure - INFLPRES).
  const vehicles::Vehicle veh =
      vehicles::load_vehicle_from_string(rig(R"(moments="true" pressure_change="dp")"), "rig.urdf");
  const core::Model& m = *veh.model;
  ASSERT_EQ(m.ny(), 2 * m.nv() + 2);
  core::MultibodyDae dae(m);
  const std::vector<Row> rows = mfeval_rows();
  double peak[5] = {0, 0, 0, 0, 0};
  for (const Row& r : rows)
    for (int i = 0; i < 5; ++i) peak[i] = std::max(peak[i], std::abs((&r.fx)[i]));
  int n = 0, n_low = 0;
  double worst[5] = {0, 0, 0, 0, 0};
  for (const Row& r : rows) {
    if (r.gamma != 0.0) continue;
    ++n;
    n_low += r.pressure == kLowPres;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny()), u = Eigen::VectorXd::Zero(2);
    y[m.nv() + m.find_dof("x")] = r.vx;
    y[m.nv() + m.find_dof("spin")] = r.vx / kR0;
    y[2 * m.nv()] = r.kappa;
    y[2 * m.nv() + 1] = r.alpha;
    u[m.find_input("zr")] = (r.fz - 6752.0) / 2e5;
    u[m.find_input("dp")] = r.pressure - kNomPres;
    dae.evaluate(y.data(), u);
    const Eigen::VectorXd Q = element_generalised_forces(m, dae);
    const auto at = [&](const char* dof) { return Q[m.find_dof(dof)]; };
    const double got[5] = {at("x"), at("y"), at("roll"), at("spin") + kR0 * at("x"), at("yaw")};
    for (int i = 0; i < 5; ++i)
      worst[i] = std::max(worst[i], std::abs(got[i] - (&r.fx)[i]) / peak[i]);
    const std::string where = "fz " + std::to_string(r.fz) + " kappa " + std::to_string(r.kappa) +
                              " alpha " + std::to_string(r.alpha) + " p " +
                              std::to_string(r.pressure);
    EXPECT_NEAR(at("z"), r.fz, 1e-9 * r.fz) << where;
    EXPECT_NEAR(at("x"), r.fx, 1e-6 * peak[0]) << where;
    EXPECT_NEAR(at("y"), r.fy, 1e-6 * peak[1]) << where;
    EXPECT_NEAR(at("roll"), r.mx, 1e-6 * peak[2]) << where;
    EXPECT_NEAR(at("spin"), r.my - kR0 * r.fx, 1e-6 * peak[3] + 1e-6 * kR0 * peak[0]) << where;
    EXPECT_NEAR(at("yaw"), r.mz, 1e-6 * peak[4]) << where;
    EXPECT_NEAR(quantity(m, dae.data(), "My"), r.my, 1e-6 * peak[3]) << where;
    EXPECT_EQ(quantity(m, dae.data(), "pressure"), r.pressure);
  }
  std::printf("rig against MFeval, worst / peak: fx %.2g fy %.2g mx %.2g my %.2g mz %.2g\n",
              worst[0], worst[1], worst[2], worst[3], worst[4]);
  EXPECT_EQ(n, 221);  // 3 loads x 6 slips x 6 slip angles x 2 pressures + 5 outside the ranges
  EXPECT_EQ(n_low, 108);
}

TEST(TyrePressureInput, WithoutMomentsOnlyTheContactForcesAct) {
  // The default (moments off, as the shipped models): no couple, the axle sees only -R0 Fx.
  const vehicles::Vehicle veh = vehicles::load_vehicle_from_string(rig(""), "rig.urdf");
  const core::Model& m = *veh.model;
  core::MultibodyDae dae(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny()), u = Eigen::VectorXd::Zero(2);
  y[m.nv() + m.find_dof("x")] = 16.0;
  y[2 * m.nv()] = 0.03;
  y[2 * m.nv() + 1] = 0.1;
  dae.evaluate(y.data(), u);
  const Eigen::VectorXd Q = element_generalised_forces(m, dae);
  const double fx = quantity(m, dae.data(), "Fx");
  EXPECT_GT(std::abs(quantity(m, dae.data(), "Mx")), 10.0);  // computed, reported, not applied
  EXPECT_NEAR(Q[m.find_dof("roll")], 0.0, 1e-9);
  EXPECT_NEAR(Q[m.find_dof("yaw")], 0.0, 1e-9);
  EXPECT_NEAR(Q[m.find_dof("spin")], -kR0 * fx, 1e-9 * std::abs(fx));
  EXPECT_EQ(quantity(m, dae.data(), "pressure"), kNomPres);  // the file's INFLPRES
}

TEST(TyrePressureInput, NonPositiveOrNonFinitePressureIsAnErrorNamingTheTyre) {
  const vehicles::Vehicle veh =
      vehicles::load_vehicle_from_string(rig(R"(pressure_change="dp")"), "rig.urdf");
  const core::Model& m = *veh.model;
  core::MultibodyDae dae(m);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny()), u = Eigen::VectorXd::Zero(2);
  u[m.find_input("dp")] = -kNomPres;
  try {
    dae.evaluate(y.data(), u);
    ADD_FAILURE() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "tyre 'tyre': inflation pressure 0 Pa (260000 Pa + input 'dp' = -260000 Pa): "
              "expected a positive, finite pressure");
  }
  u[m.find_input("dp")] = std::nan("");
  EXPECT_THROW(dae.evaluate(y.data(), u), core::Error);
}

// --- the cart: a free-rolling wheel under a body, moving forward (x) and sideways (y) --------
std::string cart(const std::string& tyre_attrs, const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="cart" xmlns:vsim="https://github.com/vsim/vsim">
  <link name="world"/><link name="carx"/><link name="cary"/>
  <link name="body"><inertial><mass value="400"/>
    <inertia ixx="10" ixy="0" ixz="0" iyy="10" iyz="0" izz="10"/></inertial></link>
  <link name="wheel"><inertial><mass value="25"/>
    <inertia ixx="0.6" ixy="0" ixz="0" iyy="1.2" iyz="0" izz="0.6"/></inertial></link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="carx"/><axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/></joint>
  <joint name="y" type="prismatic"><parent link="carx"/><child link="cary"/><axis xyz="0 1 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/></joint>
  <joint name="z" type="prismatic"><parent link="cary"/><child link="body"/>
    <origin xyz="0 0 0.393581"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/></joint>
  <joint name="spin" type="continuous"><parent link="body"/><child link="wheel"/><axis xyz="0 1 0"/></joint>
  <vsim:gravity xyz="0 0 -9.81"/>
  <vsim:input name="zr"/><vsim:input name="dp"/>
  <vsim:point name="P" link="body" xyz="0 0 0"/>
  <vsim:tyre name="tyre" wheel="wheel" type="magic_formula" model=")" +
         kTir + R"(" kt="2e5" road="zr" preload="4169.25" lateral="true" )" + tyre_attrs +
         R"(/>
  )" + extra +
         R"(
</robot>)";
}

core::SolverOptions tight() {
  core::SolverOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  return o;
}

Eigen::VectorXd rolling(const core::Model& m, double v) {
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[m.nv() + m.find_dof("x")] = v;
  y0[m.nv() + m.find_dof("spin")] = v / kR0;
  return y0;
}

const std::string kSideLoad =
    R"(<vsim:line_force name="side" point="P" direction="0 1 0" constant="500"/>)";

TEST(TyrePressureInput, PressureStepMovesTheSteadyCorneringToTheNewPressure) {
  // Rolling at 16 m/s pushed left by 500 N: the tyre settles at the slip angle where its lateral
  // force balances the load, at 260 kPa; the pressure steps to 0.85 x NOMPRES at 2 s and it
  // settles again, now where the characteristic at 221 kPa gives -500 N. In the linear range
  // the slip angles scale as the inverse cornering stiffnesses at the two pressures.
  const vehicles::Vehicle veh =
      vehicles::load_vehicle_from_string(cart(R"(pressure_change="dp")", kSideLoad), "c.urdf");
  const core::Model& m = *veh.model;
  core::InputSchedule in(2);
  in.set(static_cast<std::size_t>(m.find_input("dp")),
         core::PiecewiseLinear({{2.0, 0.0}, {2.0, kLowPres - kNomPres}}));
  core::Simulator sim(m, in, tight());
  sim.initialize(0.0, rolling(m, 16.0));
  const auto tyre = tyres::make_tyre(kTir);
  struct Settled {
    double fz, kappa, alpha, vx, fy, p;
  };
  const auto settled = [&]() {
    sim.dae().evaluate(sim.y().data(), sim.inputs());
    const auto& d = sim.dae().data();
    return Settled{quantity(m, d, "Fz"), quantity(m, d, "slip"), quantity(m, d, "slip_angle"),
                   quantity(m, d, "vx"), quantity(m, d, "Fy"),   quantity(m, d, "pressure")};
  };
  sim.advance_to(1.999);
  const Settled a = settled();
  sim.advance_to(4.0);
  const Settled b = settled();
  EXPECT_EQ(a.p, kNomPres);
  EXPECT_EQ(b.p, kLowPres);
  for (const Settled& s : {a, b}) {
    EXPECT_NEAR(s.fy, -500.0, 0.05);
    EXPECT_NEAR(s.fz, kMass * 9.81, 1e-3);
    // The element's force is the characteristic's at the pressure it reports.
    EXPECT_NEAR(tyre->forces({s.fz, s.kappa, s.alpha, 0.0, s.vx, s.p}).fy, s.fy, 1e-6);
  }
  // fy at a's state and the low pressure is not -500 N: the step changed the force.
  EXPECT_GT(std::abs(tyre->forces({a.fz, a.kappa, a.alpha, 0.0, a.vx, kLowPres}).fy + 500.0), 5.0);
  // Small slip: each slip angle is the force change from zero slip angle over the cornering
  // stiffness at that pressure.
  const double c_nom = tyre->cornering_stiffness(a.fz),
               c_low = tyre->cornering_stiffness(a.fz, kLowPres);
  const double f0_nom = tyre->forces({a.fz, a.kappa, 0.0, 0.0, a.vx}).fy,
               f0_low = tyre->forces({b.fz, b.kappa, 0.0, 0.0, b.vx, kLowPres}).fy;
  EXPECT_GT(std::abs(c_low / c_nom - 1.0), 0.05);  // 9 % stiffer at 0.85 x NOMPRES
  EXPECT_NEAR(a.alpha, (-500.0 - f0_nom) / c_nom, 0.01 * std::abs(a.alpha));
  EXPECT_NEAR(b.alpha, (-500.0 - f0_low) / c_low, 0.01 * std::abs(b.alpha));
  EXPECT_LT(b.alpha, 0.95 * a.alpha);
}

TEST(TyrePressureInput, ConstantInputEqualsTheFixedPressure) {
  // pressure="221000" against INFLPRES 260000 with a constant input of -39000 Pa: the same run.
  const vehicles::Vehicle fixed = vehicles::load_vehicle_from_string(
      cart(R"(pressure="221000" moments="true")", kSideLoad), "c.urdf");
  const vehicles::Vehicle driven = vehicles::load_vehicle_from_string(
      cart(R"(pressure_change="dp" moments="true")", kSideLoad), "c.urdf");
  core::InputSchedule none(2), step(2);
  step.set(static_cast<std::size_t>(driven.model->find_input("dp")),
           core::PiecewiseLinear(kLowPres - kNomPres));
  core::Simulator a(*fixed.model, none, tight()), b(*driven.model, step, tight());
  a.initialize(0.0, rolling(*fixed.model, 16.0));
  b.initialize(0.0, rolling(*driven.model, 16.0));
  for (int i = 1; i <= 10; ++i) {
    a.advance_to(0.2 * i);
    b.advance_to(0.2 * i);
    for (Eigen::Index k = 0; k < a.y().size(); ++k)
      EXPECT_NEAR(a.y()[k], b.y()[k], 1e-12 * (1.0 + std::abs(a.y()[k]))) << "t " << a.time();
  }
}

// My (A48 of Besselink et al. 2010, MF 6.1, QSY2 = 0 in this file) by hand from the file's
// coefficients at forward speed v, load fz and the nominal pressure.
double rolling_resistance_by_hand(const tyres::MagicFormulaTyre& t, double v, double fz) {
  const auto c = [&](const char* k) { return t.coefficient(k); };
  const double fz0 = c("FNOMIN"), vr = v / c("LONGVL");
  return -c("UNLOADED_RADIUS") * fz0 * c("LMY") *
         (c("QSY1") + c("QSY3") * std::abs(vr) + c("QSY4") * std::pow(vr, 4)) *
         std::pow(fz / fz0, c("QSY7"));
}

TEST(TyreMoments, FreeRollingWheelDeceleratesByItsRollingResistance) {
  // Rolling at 10 m/s without torque: My = -R0 Fz0 (QSY1 + QSY3 |v/V0| + QSY4 (v/V0)^4)
  // (Fz/Fz0)^QSY7 slows the wheel, the tyre's Fx slows the cart: v' = My / (R0 (m + Iw/R0^2))
  // (the slip, below 1e-3, changes m_eff by less than 1e-5). Integrated here by RK4 from the
  // hand formula. The body and wheel equations hold exactly, and the kinetic energy falls by
  // the work of My plus the slip work.
  const vehicles::Vehicle veh =
      vehicles::load_vehicle_from_string(cart(R"(moments="true")"), "c.urdf");
  const core::Model& m = *veh.model;
  core::Simulator sim(m, core::InputSchedule(2), tight());
  const double v0 = 10.0, fz = kMass * 9.81;
  sim.initialize(0.0, rolling(m, v0));
  const auto tir = tyres::load_tir_tyre(kTir);
  const double m_eff = kMass + kIw / (kR0 * kR0);
  const auto vdot = [&](double v) {
    return rolling_resistance_by_hand(*tir, v, fz) / (kR0 * m_eff);
  };
  // The tyre's own transients (slip relaxation, sigma / v ~ 0.03 s, and the sideways drift to
  // the slip angle of zero lateral force) are over by 1 s.
  const double t0 = 1.0;
  sim.advance_to(t0);
  const int ix = m.nv() + m.find_dof("x"), iw = m.nv() + m.find_dof("spin");
  double v = sim.y()[ix];
  const auto kinetic = [&]() {
    return 0.5 * kMass * sim.y()[ix] * sim.y()[ix] + 0.5 * kIw * sim.y()[iw] * sim.y()[iw];
  };
  const double e_start = kinetic();
  double work = 0.0, last_power = 0.0;
  const double h = 0.01;
  for (int i = 0; i <= 300; ++i) {
    if (i > 0) {
      sim.advance_to(t0 + h * i);
      const double k1 = vdot(v), k2 = vdot(v + h / 2 * k1), k3 = vdot(v + h / 2 * k2),
                   k4 = vdot(v + h * k3);
      v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    sim.dae().evaluate(sim.y().data(), sim.inputs());
    const auto& d = sim.dae().data();
    const double Fx = quantity(m, d, "Fx"), My = quantity(m, d, "My");
    const double w = sim.y()[iw], vx = sim.y()[ix];
    // Power into the cart and wheel: Fx vx + (My - R0 Fx) w.
    const double power = Fx * vx + (My - kR0 * Fx) * w;
    if (i > 0) work += 0.5 * h * (power + last_power);
    last_power = power;
    if (i % 100 == 0) {
      EXPECT_NEAR(My, rolling_resistance_by_hand(*tir, vx, fz), 1e-6 * std::abs(My));
      const Eigen::VectorXd& yp = sim.rates();
      EXPECT_NEAR(kMass * yp[ix], Fx, 1e-6 * std::abs(Fx) + 1e-9);
      EXPECT_NEAR(kIw * yp[iw], My - kR0 * Fx, 1e-6 * std::abs(My));
      EXPECT_NEAR(yp[ix], vdot(vx), 2e-4 * std::abs(vdot(vx))) << "t " << sim.time();
    }
  }
  std::printf("speed lost %.6f m/s, by hand %.6f m/s; energy %.6g J, work %.6g J\n",
              v0 - sim.y()[ix], v0 - v, kinetic() - e_start, work);
  EXPECT_NEAR(sim.y()[ix], v, 1e-4 * (v0 - v));  // 3 s: about 0.42 m/s lost
  EXPECT_GT(v0 - v, 0.25);
  EXPECT_NEAR(kinetic() - e_start, work, 1e-4 * std::abs(work));
}

TEST(TyreMoments, WithoutMomentsTheSameCartKeepsItsSpeed) {
  // No rolling resistance without moments="true": after the slip transient the cart rolls on.
  const vehicles::Vehicle veh = vehicles::load_vehicle_from_string(cart(""), "c.urdf");
  const core::Model& m = *veh.model;
  core::Simulator sim(m, core::InputSchedule(2), tight());
  sim.initialize(0.0, rolling(m, 10.0));
  sim.advance_to(1.0);
  const double v = sim.y()[m.nv() + m.find_dof("x")];
  sim.advance_to(4.0);
  EXPECT_NEAR(sim.y()[m.nv() + m.find_dof("x")], v, 1e-6);
}

// --- model-file errors -----------------------------------------------------------------------
std::string load_error(const std::string& xml) {
  try {
    vehicles::load_vehicle_from_string(xml, "c.urdf");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "loaded";
}

TEST(TyrePressureInputErrors, NamesFileLineElementAndWhatWasExpected) {
  std::string xml = cart(R"(pressure_change="dq")");
  EXPECT_THAT(load_error(xml),
              AllOf(HasSubstr("c.urdf:"), HasSubstr("<vsim:tyre name=\"tyre\">"),
                    HasSubstr("attribute 'pressure_change'"),
                    HasSubstr("the name of a declared input (vsim:input) (one of: zr, dp)")));
  xml = cart(R"(pressure_change="dp")");
  xml.replace(xml.find(kTir), kTir.size(), R"(mf1987" radius="0.3)");
  EXPECT_THAT(load_error(xml), AllOf(HasSubstr("attribute 'pressure_change'"),
                                     HasSubstr("with [OPERATING_CONDITIONS] NOMPRES"),
                                     HasSubstr("'mf1987' has none")));
  // A PAC2002 file without pressure terms.
  xml = cart(R"(pressure_change="dp")");
  xml.replace(xml.find(kTir), kTir.size(),
              std::string(VSIM_SOURCE_DIR) + "/tests/tyres/data/Chrono_HMMWV_Pac02Tire.tir");
  EXPECT_THAT(load_error(xml), AllOf(HasSubstr("attribute 'pressure_change'"),
                                     HasSubstr("Chrono_HMMWV_Pac02Tire.tir' has none")));
  xml = cart(R"(moments="true")");
  xml.replace(xml.find(kTir), kTir.size(), R"(mf1987" radius="0.3)");
  EXPECT_THAT(load_error(xml), AllOf(HasSubstr("attribute 'moments'"),
                                     HasSubstr("it has no moments"), HasSubstr("found \"true\"")));
  EXPECT_THAT(load_error(cart(R"(moments="yes")")),
              AllOf(HasSubstr("attribute 'moments'"), HasSubstr("expected true or false")));
}

TEST(TyrePressureInputErrors, ScenarioSaysWhenThePressureWentBad) {
  // A scenario stepping the pressure input to -300 kPa at 0.5 s stops there, naming the tyre.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vsim_tyre_pressure_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "cart.urdf");
    f << cart(R"(pressure_change="dp")");
    std::ofstream s(dir / "sc.yaml");
    s << "name: pressure_drop\nmodel: cart.urdf\nduration: 1\n"
         "inputs:\n  dp: {step: {time: 0.5, value: -300000}}\noutput: {dt: 0.1, signals: [dp]}\n";
  }
  std::string msg = "ran";
  try {
    scenarios::RunOptions o;
    o.out_dir = dir / "out";
    o.quiet = true;
    scenarios::run_scenario(scenarios::load_scenario(dir / "sc.yaml"), o);
  } catch (const std::exception& e) {
    msg = e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_THAT(msg, AllOf(HasSubstr("scenario 'pressure_drop'"), HasSubstr("at t = 0.5 s"),
                         HasSubstr("tyre 'tyre': inflation pressure -40000 Pa (260000 Pa + "
                                   "input 'dp' = -300000 Pa): expected a positive, finite "
                                   "pressure")));
}

}  // namespace
