// RNEA and CRBA against each other and against closed-form equations of motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <Eigen/Eigenvalues>

#include "model_builders.hpp"
#include "vsim/core/algorithms.hpp"
#include "vsim/core/data.hpp"

namespace vsim::core {
namespace {

Eigen::VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

class RandomTreeTest : public ::testing::TestWithParam<unsigned> {
 protected:
  void SetUp() override {
    testing::random_tree(model, 9, GetParam());
    model.finalize();
    q = random_vector(model.nv(), GetParam() + 1);
    v = random_vector(model.nv(), GetParam() + 2);
  }
  Model model;
  Eigen::VectorXd q, v;
};

// update_kinematics() keeps what did not change; the result must be forward_kinematics()'s, bit
// for bit, whichever coordinates and speeds moved (one, several, none, a sign of zero).
TEST_P(RandomTreeTest, UpdateKinematicsEqualsForwardKinematicsBitForBit) {
  const int n = model.nv();
  auto same = [](const auto& a, const auto& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) ==
           0;
  };
  Data inc(model), full(model);
  forward_kinematics(model, inc, q, v);
  Eigen::VectorXd q_old = q, v_old = v;
  std::mt19937 rng(GetParam() + 7);
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q1 = q_old, v1 = v_old;
    const int k = static_cast<int>(rng() % static_cast<unsigned>(n));
    switch (trial % 5) {
      case 0:
        q1[k] += 1e-7;
        break;  // one coordinate
      case 1:
        v1[k] -= 0.3;
        break;  // one speed
      case 2:
        q1 = random_vector(n, GetParam() + 100 + trial);  // all of them
        v1 = random_vector(n, GetParam() + 200 + trial);
        break;
      case 3:
        break;  // nothing
      case 4:
        q1[k] = q1[k] == 0.0 ? -0.0 : 0.0;
        break;  // a zero of either sign
    }
    update_kinematics(model, inc, q1, q_old, v1, v_old);
    forward_kinematics(model, full, q1, v1);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      ASSERT_TRUE(same(inc.pose[b].R, full.pose[b].R)) << "trial " << trial << " body " << b;
      ASSERT_TRUE(same(inc.pose[b].p, full.pose[b].p)) << "trial " << trial << " body " << b;
      ASSERT_TRUE(same(inc.X_up[b].R, full.X_up[b].R)) << "trial " << trial << " body " << b;
      ASSERT_TRUE(same(inc.v[b], full.v[b])) << "trial " << trial << " body " << b;
      ASSERT_TRUE(same(inc.vJ[b], full.vJ[b])) << "trial " << trial << " body " << b;
    }
    q_old = q1;
    v_old = v1;
  }
}

TEST_P(RandomTreeTest, CrbaColumnEqualsRneaWithUnitAccelerationMinusBias) {
  Data d(model);
  forward_kinematics(model, d, q, v);
  const int n = model.nv();
  rnea(model, d, Eigen::VectorXd::Zero(n));
  const Eigen::VectorXd bias = d.tau;
  crba(model, d);
  const Eigen::MatrixXd M = d.M;
  for (int i = 0; i < n; ++i) {
    rnea(model, d, Eigen::VectorXd::Unit(n, i));
    EXPECT_LT((d.tau - bias - M.col(i)).norm(), 1e-12 * M.norm()) << "column " << i;
  }
}

TEST_P(RandomTreeTest, MassMatrixIsSymmetricPositiveDefinite) {
  Data d(model);
  forward_kinematics(model, d, q, v);
  crba(model, d);
  EXPECT_LT((d.M - d.M.transpose()).norm(), 1e-14 * d.M.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.M).eigenvalues().minCoeff(), 0.0);
}

TEST_P(RandomTreeTest, KineticEnergyIsHalfVMv) {
  Data d(model);
  forward_kinematics(model, d, q, v);
  crba(model, d);
  EXPECT_NEAR(kinetic_energy(model, d), 0.5 * v.dot(d.M * v), 1e-12 * v.dot(d.M * v));
}

TEST_P(RandomTreeTest, PointJacobianGivesPointVelocity) {
  Data d(model);
  forward_kinematics(model, d, q, v);
  update_motion_subspaces(model, d);
  const Vec3 local(0.3, -0.2, 0.5);
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, model.nv());
    point_jacobian(model, d, b, body_point_position(d, b, local), J);
    EXPECT_LT((J * v - body_point_velocity(d, b, local)).norm(), 1e-13) << "body " << b;
  }
}

TEST_P(RandomTreeTest, ExternalForceMapsThroughTransposedJacobian) {
  // tau(f_ext) - tau(0) = -J^T F for a force F at a body point (virtual work).
  Data d(model);
  forward_kinematics(model, d, q, v);
  update_motion_subspaces(model, d);
  const int b = static_cast<int>(model.bodies.size()) - 1;
  const Vec3 p = body_point_position(d, b, Vec3(0.1, 0.2, -0.3));
  const Vec3 F(3.0, -1.0, 2.0);
  const Eigen::VectorXd a = random_vector(model.nv(), 7);
  rnea(model, d, a);
  const Eigen::VectorXd tau0 = d.tau;
  d.f_ext[b].head<3>() = p.cross(F);
  d.f_ext[b].tail<3>() = F;
  rnea(model, d, a);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, model.nv());
  point_jacobian(model, d, b, p, J);
  EXPECT_LT((d.tau - tau0 + J.transpose() * F).norm(), 1e-12);
}

TEST_P(RandomTreeTest, PointAccelerationMatchesDifferentiatedVelocity) {
  // Along q(t) = q + v t + a t^2 / 2, d/dt of the point velocity at t = 0 by central
  // differences (error O(h^2) ~ 1e-10).
  const Eigen::VectorXd a = random_vector(model.nv(), 11);
  const Vec3 local(0.2, 0.1, -0.4);
  const int b = static_cast<int>(model.bodies.size()) - 1;
  Data d(model);
  const double h = 1e-5;
  auto vel = [&](double t) {
    forward_kinematics(model, d, q + v * t + 0.5 * a * t * t, v + a * t);
    return body_point_velocity(d, b, local);
  };
  const Vec3 fd = (vel(h) - vel(-h)) / (2 * h);
  forward_kinematics(model, d, q, v);
  EXPECT_LT((body_point_acceleration(model, d, a, b, local) - fd).norm(), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomTreeTest, ::testing::Values(1u, 2u, 3u, 4u));

// Two-link planar arm about z with gravity along -y; closed form from M. W. Spong, S.
// Hutchinson, M. Vidyasagar, "Robot Modeling and Control", 2006, §7.4.2.
TEST(ClosedForm, TwoLinkArmInverseDynamics) {
  const double m1 = 2.0, m2 = 1.5, l1 = 0.8, lc1 = 0.35, lc2 = 0.4, I1 = 0.12, I2 = 0.07, g = 9.81;
  Model model;
  Body b1, b2;
  b1.name = "link1";
  b1.joint = JointType::Revolute;
  b1.joint_name = "q1";
  b1.mass = m1;
  b1.com = Vec3(lc1, 0, 0);
  b1.inertia = Vec3(0.01, 0.01, I1).asDiagonal();
  b2 = b1;
  b2.name = "link2";
  b2.joint_name = "q2";
  b2.parent = 0;
  b2.X_tree.p = Vec3(l1, 0, 0);
  b2.mass = m2;
  b2.com = Vec3(lc2, 0, 0);
  b2.inertia = Vec3(0.01, 0.01, I2).asDiagonal();
  model.bodies = {b1, b2};
  model.gravity = Vec3(0, -g, 0);
  model.finalize();

  const Eigen::Vector2d q(0.4, -1.1), qd(0.7, 1.3), qdd(-0.5, 2.0);
  const double c2 = std::cos(q[1]), h = -m2 * l1 * lc2 * std::sin(q[1]);
  const double d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2;
  const double d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2, d22 = m2 * lc2 * lc2 + I2;
  const double phi1 =
      (m1 * lc1 + m2 * l1) * g * std::cos(q[0]) + m2 * lc2 * g * std::cos(q[0] + q[1]);
  const double phi2 = m2 * lc2 * g * std::cos(q[0] + q[1]);
  const double tau1 =
      d11 * qdd[0] + d12 * qdd[1] + h * qd[1] * qd[1] + 2 * h * qd[0] * qd[1] + phi1;
  const double tau2 = d12 * qdd[0] + d22 * qdd[1] - h * qd[0] * qd[0] + phi2;

  Data d(model);
  forward_kinematics(model, d, q, qd);
  rnea(model, d, qdd);
  EXPECT_NEAR(d.tau[0], tau1, 1e-12 * std::fabs(tau1));
  EXPECT_NEAR(d.tau[1], tau2, 1e-12 * std::fabs(tau2));
  crba(model, d);
  EXPECT_NEAR(d.M(0, 0), d11, 1e-13);
  EXPECT_NEAR(d.M(0, 1), d12, 1e-13);
  EXPECT_NEAR(d.M(1, 1), d22, 1e-13);
}

TEST(ModelChecks, CoordinateThatMovesNoMassIsRejected) {
  Model model;
  Body b;
  b.name = "massless";
  b.joint = JointType::Prismatic;
  b.joint_name = "x";
  model.bodies = {b};
  try {
    model.finalize();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("coordinate 'x' moves no mass"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vsim::core
