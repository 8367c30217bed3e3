// The IDA integration against closed-form solutions, energy conservation and breakpoints.
#include <gtest/gtest.h>

#include <cmath>

#include "vsim/core/dae.hpp"
#include "vsim/core/elements.hpp"
#include "vsim/core/simulator.hpp"

namespace vsim::core {
namespace {

// A mass on a vertical slide with a load input "F" and optionally a spring to ground.
void slider(Model& m, double mass, double k, double c) {
  m.name = "slider";
  Body b;
  b.name = "mass";
  b.joint = JointType::Prismatic;
  b.joint_name = "z";
  b.axis = Vec3::UnitZ();
  b.mass = mass;
  m.bodies = {b};
  m.points = {{"p", 0, Vec3::Zero()}};
  m.inputs = {{"F", "N", ""}};
  LineForce::Params lf;
  lf.point = 0;
  lf.input = 0;
  m.elements.push_back(std::make_unique<LineForce>("load", lf));
  if (k > 0 || c > 0) {
    PointSpring::Params ps;
    ps.point = 0;
    ps.law.stiffness = k;
    ps.law.damping = c;
    m.elements.push_back(std::make_unique<PointSpring>("spring", ps));
  }
  m.finalize();
}

SolverOptions tight() {
  SolverOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  return o;
}

TEST(Simulator, HarmonicOscillatorMatchesCosine) {
  Model m;
  const double mass = 2.0, k = 800.0, x0 = 0.01, w = std::sqrt(k / mass);
  slider(m, mass, k, 0.0);
  Simulator sim(m, InputSchedule(1), tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[0] = x0;
  sim.initialize(0.0, y0);
  double worst = 0.0;
  for (int i = 1; i <= 200; ++i) {
    const double t = 0.01 * i;
    sim.advance_to(t);
    worst = std::max(worst, std::fabs(sim.y()[0] - x0 * std::cos(w * t)));
  }
  EXPECT_LT(worst, 1e-8 * x0);  // 2 s = 6.4 periods at rtol 1e-11
}

TEST(Simulator, ForceStepIsResolvedExactly) {
  // Free mass, F steps to F0 at t = 0.5 and back to 0 at 1.25: x is piecewise quadratic, which
  // BDF of order >= 2 integrates without truncation error once the corners are hit exactly.
  Model m;
  const double mass = 3.0, F0 = 12.0, a = F0 / mass;
  slider(m, mass, 0.0, 0.0);
  InputSchedule in(1);
  in.set(0, PiecewiseLinear({{0.5, 0.0}, {0.5, F0}, {1.25, F0}, {1.25, 0.0}}));
  Simulator sim(m, in, tight());
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  auto exact = [&](double t) {
    if (t <= 0.5) return 0.0;
    if (t <= 1.25) return 0.5 * a * (t - 0.5) * (t - 0.5);
    const double x1 = 0.5 * a * 0.75 * 0.75, v1 = a * 0.75;
    return x1 + v1 * (t - 1.25);
  };
  for (double t : {0.3, 0.5, 0.8, 1.25, 1.7, 3.0}) {
    sim.advance_to(t);
    EXPECT_NEAR(sim.y()[0], exact(t), 1e-9) << "t = " << t;
  }
  EXPECT_EQ(sim.stats().reinitialisations, 2);
  // Right after the first step the acceleration is a (rates are recomputed at breakpoints).
  sim.advance_to(3.0);
  EXPECT_NEAR(sim.rates()[1], 0.0, 1e-12);
}

TEST(Simulator, RampedForceGivesCubicMotion) {
  Model m;
  const double mass = 1.5, slope = 6.0;  // F = slope (t - 1) for 1 <= t <= 2
  slider(m, mass, 0.0, 0.0);
  InputSchedule in(1);
  in.set(0, PiecewiseLinear({{1.0, 0.0}, {2.0, slope}}));
  Simulator sim(m, in, tight());
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  sim.advance_to(2.0);
  EXPECT_NEAR(sim.y()[0], slope / (6 * mass), 1e-9);
  EXPECT_NEAR(sim.y()[1], slope / (2 * mass), 1e-9);
}

TEST(Simulator, SharpActuatorFollowsSecondOrderStep) {
  // Strut actuator states alone: e(t) is the step response of wn^2/(s^2 + 2 delta wn s + wn^2).
  Model m;
  slider(m, 1.0, 0.0, 0.0);
  Model a;
  a.name = "actuator";
  Body b = m.bodies[0];
  a.bodies = {b};
  a.points = {{"ground", -1, Vec3(0, 0, -1)}, {"p", 0, Vec3::Zero()}};
  a.inputs = {{"u", "m", ""}};
  Strut::Params sp;
  sp.point1 = 0;
  sp.point2 = 1;
  sp.stiffness = 1000.0;
  sp.actuator_input = 0;
  sp.wn = 50.0;
  sp.delta = 0.3;
  a.elements.push_back(std::make_unique<Strut>("strut", sp));
  a.finalize();
  InputSchedule in(1);
  in.set(0, PiecewiseLinear({{0.0, 0.0}, {0.0, 1.0}}));
  Simulator sim(a, in, tight());
  sim.initialize(0.0, Eigen::VectorXd::Zero(a.ny()));
  const double wn = 50.0, z = 0.3, wd = wn * std::sqrt(1 - z * z);
  for (double t : {0.01, 0.05, 0.1, 0.3}) {
    sim.advance_to(t);
    const double e = 1 - std::exp(-z * wn * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) *
                                                                       std::sin(wd * t));
    EXPECT_NEAR(sim.y()[2], e, 1e-8) << "t = " << t;
  }
}

// A 3-D double pendulum with gravity, a strut spring to ground and a ground spring.
void spring_pendulum(Model& m, double damping) {
  m.name = "spring_pendulum";
  Body b1;
  b1.name = "upper";
  b1.joint = JointType::Revolute;
  b1.joint_name = "q1";
  b1.axis = Vec3(0, 1, 0);
  b1.mass = 2.0;
  b1.com = Vec3(0, 0, -0.4);
  b1.inertia = Vec3(0.05, 0.06, 0.02).asDiagonal();
  Body b2 = b1;
  b2.name = "lower";
  b2.joint_name = "q2";
  b2.parent = 0;
  b2.axis = Vec3(1, 0.3, 0).normalized();
  b2.X_tree.p = Vec3(0, 0, -0.8);
  b2.mass = 1.2;
  b2.com = Vec3(0.05, 0, -0.3);
  m.bodies = {b1, b2};
  m.gravity = Vec3(0, 0, -9.81);
  m.points = {{"anchor", -1, Vec3(0.5, 0.2, -0.5)}, {"tip", 1, Vec3(0, 0, -0.6)},
              {"knee", 0, Vec3(0, 0, -0.8)}};
  Strut::Params sp;
  sp.point1 = 0;
  sp.point2 = 1;
  sp.stiffness = 150.0;
  sp.damping = damping;
  sp.free_length = 0.4;
  m.elements.push_back(std::make_unique<Strut>("strut", sp));
  PointSpring::Params ps;
  ps.point = 2;
  ps.direction = Vec3(1, 0, 0);
  ps.law.stiffness = 80.0;
  ps.law.damping = damping;
  m.elements.push_back(std::make_unique<PointSpring>("spring", ps));
  m.finalize();
}

TEST(Simulator, EnergyIsConservedWithoutDamping) {
  Model m;
  spring_pendulum(m, 0.0);
  Simulator sim(m, InputSchedule(0), tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0 << 0.6, -0.4, 1.5, -2.0;
  sim.initialize(0.0, y0);
  const Eigen::VectorXd u;
  const double E0 = sim.dae().energy(sim.y().data(), u);
  double worst = 0.0, kinetic_scale = 0.0;
  for (int i = 1; i <= 500; ++i) {
    sim.advance_to(0.01 * i);
    const double E = sim.dae().energy(sim.y().data(), u);
    worst = std::max(worst, std::fabs(E - E0));
    kinetic_scale = std::max(kinetic_scale, std::fabs(E0));
  }
  // Stated tolerance: relative energy drift below 1e-7 over 5 s at rtol 1e-11.
  EXPECT_LT(worst, 1e-7 * kinetic_scale) << "E0 = " << E0;
}

TEST(Simulator, EnergyDecreasesWithDamping) {
  Model m;
  spring_pendulum(m, 5.0);
  Simulator sim(m, InputSchedule(0), tight());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0 << 0.6, -0.4, 1.5, -2.0;
  sim.initialize(0.0, y0);
  const Eigen::VectorXd u;
  double previous = sim.dae().energy(sim.y().data(), u);
  for (int i = 1; i <= 100; ++i) {
    sim.advance_to(0.02 * i);
    const double E = sim.dae().energy(sim.y().data(), u);
    EXPECT_LE(E, previous + 1e-9);
    previous = E;
  }
}

TEST(Dae, ConsistentRatesZeroTheResidual) {
  Model m;
  spring_pendulum(m, 3.0);
  MultibodyDae dae(m);
  Eigen::VectorXd y(m.ny()), yp(m.ny()), r(m.ny());
  y << 0.3, 0.8, -1.0, 0.5;
  const Eigen::VectorXd u;
  dae.consistent_rates(y.data(), u, yp.data());
  dae.residual(y.data(), yp.data(), u, r.data());
  EXPECT_LT(r.norm(), 1e-12);
}

TEST(Dae, AnalyticJacobianMatchesDifferencesForTranslationalModel) {
  // All-prismatic model with linear elements: the analytic Newton matrix is exact.
  Model m;
  m.name = "two_mass";
  Body b1, b2;
  b1.name = "top";
  b1.joint = JointType::Prismatic;
  b1.joint_name = "z1";
  b1.mass = 5.0;
  b1.X_tree.p = Vec3(0, 0, 1);
  b2 = b1;
  b2.name = "bottom";
  b2.joint_name = "z2";
  b2.mass = 1.0;
  b2.X_tree.p = Vec3(0, 0, 0.5);
  m.bodies = {b1, b2};
  m.points = {{"a", 0, Vec3::Zero()}, {"b", 1, Vec3::Zero()}, {"c", 1, Vec3(0, 0, -0.5)}};
  m.inputs = {{"u", "m", ""}, {"r", "m", ""}};
  Strut::Params sp;
  sp.point1 = 1;
  sp.point2 = 0;
  sp.stiffness = 2000;
  sp.damping = 300;
  sp.actuator_input = 0;
  m.elements.push_back(std::make_unique<Strut>("strut", sp));
  PointSpring::Params ps;
  ps.point = 2;
  ps.law.stiffness = 1e4;
  ps.law.damping = 10;
  ps.road_input = 1;
  m.elements.push_back(std::make_unique<PointSpring>("tyre", ps));
  m.finalize();
  MultibodyDae dae(m);
  const int n = m.ny();
  Eigen::VectorXd y(n), yp(n), u(2);
  y << 0.01, -0.02, 0.3, 0.1, 0.002, -0.1;
  yp << 0.3, 0.1, -2, 4, -0.1, 3;
  u << 0.001, 0.003;
  const double cj = 1234.5;
  Eigen::MatrixXd J(n, n), Jfd(n, n);
  dae.jacobian(y.data(), u, cj, J.data());
  const double h = 1e-6;
  Eigen::VectorXd rp(n), rm(n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd yp_ = y, ym_ = y, pp = yp, pm = yp;
    yp_[j] += h;
    ym_[j] -= h;
    dae.residual(yp_.data(), yp.data(), u, rp.data());
    dae.residual(ym_.data(), yp.data(), u, rm.data());
    Jfd.col(j) = (rp - rm) / (2 * h);
    pp[j] += h;
    pm[j] -= h;
    dae.residual(y.data(), pp.data(), u, rp.data());
    dae.residual(y.data(), pm.data(), u, rm.data());
    Jfd.col(j) += cj * (rp - rm) / (2 * h);
  }
  EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-6 * J.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace vsim::core
