// Linearisation, equilibrium and modal analysis against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "vsim/core/elements.hpp"
#include "vsim/core/linearise.hpp"

namespace vsim::core {
namespace {

TEST(DerivativeStep, RichardsonCentralDifferenceIsAccurateToRounding) {
  // The rule h = eps^(1/5) max(|x|, 1) assumes f varies on the scale max(|x|, 1): sin(x s)
  // with s = 1/max(|x|, 1), exp(x/10) and a cubic, at small, order-one and large arguments.
  for (double x0 : {1e-3, 0.3, 2.0, 40.0}) {
    const double s = 1.0 / std::max(std::fabs(x0), 1.0);
    auto f = [s](const Eigen::VectorXd& x) {
      Eigen::VectorXd r(3);
      r << std::sin(s * x[0]), std::exp(x[0] / 10), x[0] * x[0] * x[0] - 2 * x[0];
      return r;
    };
    const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, x0);
    const Eigen::VectorXd d = richardson_derivative(f, x, 0, derivative_step(x0));
    EXPECT_NEAR(d[0], s * std::cos(s * x0), 1e-10 * s) << x0;
    EXPECT_NEAR(d[1], std::exp(x0 / 10) / 10, 1e-10 * std::exp(x0 / 10)) << x0;
    EXPECT_NEAR(d[2], 3 * x0 * x0 - 2, 1e-10 * (3 * x0 * x0 + 2)) << x0;
  }
}

// A pendulum about +y with its centre of mass a distance l below the pivot, gravity along -z,
// a moment input "M" about +y and a horizontal load "F" (along -x) at the bob.
struct Pendulum {
  double m = 2.0, l = 0.7, Ic = 0.05, g = 9.81;
  Model model;
  Pendulum() {
    Body b;
    b.name = "bob";
    b.joint = JointType::Revolute;
    b.joint_name = "theta";
    b.axis = Vec3::UnitY();
    b.mass = m;
    b.com = Vec3(0, 0, -l);
    b.inertia = Vec3(Ic, Ic, Ic).asDiagonal();
    model.name = "pendulum";
    model.bodies = {b};
    model.gravity = Vec3(0, 0, -g);
    model.points = {{"bob", 0, Vec3(0, 0, -l)}};
    model.inputs = {{"M", "N*m", ""}, {"F", "N", ""}};
    Moment::Params mp;
    mp.body1 = 0;
    mp.axis = Vec3::UnitY();
    mp.input = 0;
    model.elements.push_back(std::make_unique<Moment>("moment", mp));
    LineForce::Params lf;
    lf.point = 0;
    lf.direction = -Vec3::UnitX();
    lf.input = 1;
    model.elements.push_back(std::make_unique<LineForce>("push", lf));
    Output th, thdd;
    th.name = "theta";
    th.kind = OutputKind::JointPosition;
    th.index = 0;
    thdd.name = "theta_ddot";
    thdd.kind = OutputKind::JointAcceleration;
    thdd.index = 0;
    model.outputs = {th, thdd};
    model.finalize();
  }
  double Ip() const { return Ic + m * l * l; }
};

TEST(Linearise, PendulumAwayFromEquilibriumMatchesClosedForm) {
  Pendulum p;
  OperatingPoint op = nominal_point(p.model, Eigen::VectorXd::Zero(2));
  op.y << 0.7, 0.3;  // a moving state, not an equilibrium
  const lti::StateSpace L = linearise(p.model, op, {0, 1}, {0, 1});
  // theta'' = (-m g l sin(theta) + M + F l cos(theta)) / Ip
  const double a21 = -p.m * p.g * p.l * std::cos(0.7) / p.Ip();
  EXPECT_NEAR(L.A(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(L.A(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(L.A(1, 0), a21, 1e-10 * std::fabs(a21));
  EXPECT_NEAR(L.A(1, 1), 0.0, 1e-10);
  EXPECT_NEAR(L.B(1, 0), 1.0 / p.Ip(), 1e-10 / p.Ip());
  EXPECT_NEAR(L.B(1, 1), p.l * std::cos(0.7) / p.Ip(), 1e-10);
  EXPECT_NEAR(L.C(1, 0), a21, 1e-10 * std::fabs(a21));  // theta_ddot output
  EXPECT_NEAR(L.D(1, 0), 1.0 / p.Ip(), 1e-10 / p.Ip());
  EXPECT_EQ(L.states, (std::vector<std::string>{"theta", "theta_dot"}));
}

TEST(Equilibrium, PendulumUnderSideLoadLeansToAtanOfLoadOverWeight) {
  Pendulum p;
  Eigen::VectorXd u(2);
  u << 0.0, 8.0;
  const OperatingPoint op = static_equilibrium(p.model, nominal_point(p.model, u));
  EXPECT_NEAR(op.y[0], std::atan(8.0 / (p.m * p.g)), 1e-10);
  EXPECT_LT(rate_norm(p.model, op), 1e-9);
  // And the linearisation there has the restoring stiffness of the leaning pendulum.
  const lti::StateSpace L = linearise(p.model, op, {}, {});
  const double th = op.y[0];
  const double k = (p.m * p.g * p.l * std::cos(th) + 8.0 * p.l * std::sin(th)) / p.Ip();
  EXPECT_NEAR(L.A(1, 0), -k, 1e-9 * k);
}

TEST(Equilibrium, FreeCoordinateHasNoEquilibrium) {
  Model m;
  Body b;
  b.name = "mass";
  b.joint = JointType::Prismatic;
  b.joint_name = "x";
  b.axis = Vec3::UnitX();
  b.mass = 1.0;
  m.bodies = {b};
  m.points = {{"p", 0, Vec3::Zero()}};
  m.inputs = {{"F", "N", ""}};
  LineForce::Params lf;
  lf.point = 0;
  lf.direction = Vec3::UnitX();
  lf.input = 0;
  m.elements.push_back(std::make_unique<LineForce>("push", lf));
  m.finalize();
  Eigen::VectorXd u(1);
  u << 1.0;
  EXPECT_THROW(static_equilibrium(m, nominal_point(m, u)), Error);
}

}  // namespace
}  // namespace vsim::core
