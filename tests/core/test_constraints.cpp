// Constraints: exact Jacobians against differences, the GGL integration of a closed loop
// against the four-bar's closed-form kinematics, drift bounds, energy, and rolling.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model_builders.hpp"
#include "vsim/core/algorithms.hpp"
#include "vsim/core/constraints.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/elements.hpp"
#include "vsim/core/simulator.hpp"

namespace vsim::core {
namespace {

// A random tree with position constraints (world and body directions) and speed constraints
// (with and without an offset, world and body directions) between random points.
void constrained_tree(Model& m, unsigned seed) {
  testing::random_tree(m, 7, seed);
  m.points = {{"a", 2, Vec3(0.1, -0.2, 0.3)},
              {"b", 5, Vec3(-0.3, 0.2, 0.1)},
              {"c", 6, Vec3(0.2, 0.1, -0.4)},
              {"w", -1, Vec3(0.5, 0.5, 0.0)}};
  PositionConstraint p1{"p1", 0, 1, Vec3(1, 2, 2).normalized(), -1, 0.0, {}};
  PositionConstraint p2{"p2", 1, 2, Vec3(0, 1, 0), 4, 0.0, {}};
  PositionConstraint p3{"p3", 3, 2, Vec3(1, 0, 0), 6, 0.0, {}};
  m.position_constraints = {p1, p2, p3};
  SpeedConstraint s1{"s1", 2, Vec3(0, 0, -0.3), Vec3(1, 0, 0), -1, {}};
  SpeedConstraint s2{"s2", 1, Vec3::Zero(), Vec3(0, 0.6, 0.8), 3, {}};
  m.speed_constraints = {s1, s2};
  // Enough mass for the KKT system: random_tree gives every body mass.
  m.finalize();
}

double g_value(const Model& m, const Eigen::VectorXd& q, int k) {
  Data d(m);
  forward_kinematics(m, d, q, Eigen::VectorXd::Zero(m.nv()));
  const PositionConstraint& c = m.position_constraints[k];
  const Vec3 dir = c.frame_body >= 0 ? Vec3(d.pose[c.frame_body].R * c.direction) : c.direction;
  return dir.dot(point_position(m, d, c.point2) - point_position(m, d, c.point1)) - c.nominal;
}

// d.(v_p + w x o) from the engine's point and body velocities (not from A).
double speed_value(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v, int k) {
  Data d(m);
  forward_kinematics(m, d, q, v);
  const SpeedConstraint& c = m.speed_constraints[k];
  const Point& P = m.points[c.point];
  const Vec3 dir = c.frame_body >= 0 ? Vec3(d.pose[c.frame_body].R * c.direction) : c.direction;
  const Vec3 w = d.pose[P.body].R * d.v[P.body].head<3>();
  return dir.dot(body_point_velocity(d, P.body, P.position) + w.cross(c.offset));
}

ConstraintTerms terms_at(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Data d(m);
  forward_kinematics(m, d, q, v);
  update_motion_subspaces(m, d);
  ConstraintTerms t;
  evaluate_constraints(m, d, t, true);
  return t;
}

TEST(Constraints, PositionJacobianMatchesCentralDifferences) {
  Model m;
  constrained_tree(m, 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd q(m.nv()), v(m.nv());
  for (int i = 0; i < m.nv(); ++i) q[i] = u(rng), v[i] = u(rng);
  const ConstraintTerms t = terms_at(m, q, v);
  const double h = 1e-6;
  for (int k = 0; k < m.num_position_constraints(); ++k) {
    EXPECT_NEAR(t.g[k], g_value(m, q, k), 1e-14);
    for (int j = 0; j < m.nv(); ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      EXPECT_NEAR(t.G(k, j), (g_value(m, qp, k) - g_value(m, qm, k)) / (2 * h), 1e-8);
    }
  }
}

TEST(Constraints, SpeedMatrixMatchesPointVelocities) {
  Model m;
  constrained_tree(m, 4);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd q(m.nv()), v(m.nv());
  for (int i = 0; i < m.nv(); ++i) q[i] = u(rng), v[i] = u(rng);
  const ConstraintTerms t = terms_at(m, q, v);
  for (int k = 0; k < m.num_speed_constraints(); ++k)
    EXPECT_NEAR(t.A.row(k).dot(v), speed_value(m, q, v, k), 1e-13);
}

TEST(Constraints, DriftEqualsTheJacobiansTimesTheSpeeds) {
  // constraint_drift() uses point velocities; G v and A v use the Jacobians.
  for (unsigned seed : {3u, 4u, 5u}) {  // the trees of the tests above (independent constraints)
    Model m;
    constrained_tree(m, seed);
    std::mt19937 rng(seed + 20);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd q(m.nv()), v(m.nv());
    for (int i = 0; i < m.nv(); ++i) q[i] = u(rng), v[i] = u(rng);
    const ConstraintTerms t = terms_at(m, q, v);
    Data d(m);
    forward_kinematics(m, d, q, v);
    const auto [pos, vel] = constraint_drift(m, d);
    const double vel_ref =
        std::max((t.G * v).cwiseAbs().maxCoeff(), (t.A * v).cwiseAbs().maxCoeff());
    EXPECT_NEAR(pos, t.g.cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(vel, vel_ref, 1e-13 * std::max(1.0, vel_ref));
    EXPECT_GT(vel, 1e-3);  // a random state is far from the constraint manifold's tangent
  }
}

TEST(Constraints, ResidualTermsEqualTheJacobianProducts) {
  // constraint_residual() applies the multipliers as point forces and projects them through the
  // tree; evaluate_constraints() forms G and A. g, G v, A v, G^T mu and G^T lambda + A^T lambda_a
  // must agree to rounding, and the results are added to what rq and rv already hold.
  for (unsigned seed : {3u, 4u, 5u}) {
    Model m;
    constrained_tree(m, seed);
    const int nv = m.nv(), ng = m.num_position_constraints(), na = m.num_speed_constraints();
    std::mt19937 rng(seed + 40);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd q(nv), v(nv), lambda(ng), mu(ng), lambda_a(na), rq0(nv), rv0(nv);
    for (int i = 0; i < nv; ++i) q[i] = u(rng), v[i] = u(rng), rq0[i] = u(rng), rv0[i] = u(rng);
    for (int k = 0; k < ng; ++k) lambda[k] = 100 * u(rng), mu[k] = 10 * u(rng);
    for (int k = 0; k < na; ++k) lambda_a[k] = 100 * u(rng);
    const ConstraintTerms t = terms_at(m, q, v);
    Data d(m);
    forward_kinematics(m, d, q, v);
    update_motion_subspaces(m, d);
    ConstraintTerms scratch;
    Eigen::VectorXd rq = rq0, rv = rv0, g(ng), gv(ng), av(na);
    constraint_residual(m, d, lambda.data(), mu.data(), lambda_a.data(), scratch, rq.data(),
                        rv.data(), g.data(), gv.data(), av.data());
    const Eigen::VectorXd rq_ref = rq0 + t.G.transpose() * mu;
    const Eigen::VectorXd rv_ref = rv0 + t.G.transpose() * lambda + t.A.transpose() * lambda_a;
    EXPECT_LT((g - t.g).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((gv - t.G * v).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((av - t.A * v).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((rq - rq_ref).cwiseAbs().maxCoeff(), 1e-12 * rq_ref.cwiseAbs().maxCoeff());
    EXPECT_LT((rv - rv_ref).cwiseAbs().maxCoeff(), 1e-12 * rv_ref.cwiseAbs().maxCoeff());
    EXPECT_GT((rv - rv0).norm(), 1.0);  // the multipliers' forces are not negligible
  }
}

TEST(Constraints, VelocityProductTermsMatchDifferencesAlongTheMotion) {
  // Gdot_v = d/dt (G(q) v) with v held: central difference of G(q +- h v) v.
  Model m;
  constrained_tree(m, 5);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd q(m.nv()), v(m.nv());
  for (int i = 0; i < m.nv(); ++i) q[i] = u(rng), v[i] = u(rng);
  const ConstraintTerms t = terms_at(m, q, v);
  const double h = 1e-6;
  const ConstraintTerms tp = terms_at(m, q + h * v, v), tm = terms_at(m, q - h * v, v);
  for (int k = 0; k < m.num_position_constraints(); ++k)
    EXPECT_NEAR(t.Gdot_v[k], (tp.G.row(k).dot(v) - tm.G.row(k).dot(v)) / (2 * h), 1e-7);
  for (int k = 0; k < m.num_speed_constraints(); ++k)
    EXPECT_NEAR(t.Adot_v[k], (tp.A.row(k).dot(v) - tm.A.row(k).dot(v)) / (2 * h), 1e-7);
}

// Planar four-bar in the world x-z plane, all pins about +y: crank O2-A, coupler A-B, rocker
// O4-B, ground link O2-O4 along x. The coupler's and rocker's B points are joined by two
// no-movement constraints (x and z). Gravity along -z, no damping.
struct FourBar {
  double a = 0.3, b = 1.0, c = 0.8, d = 0.9, theta0 = 1.0;  // theta0: nominal crank angle
  Vec3 O2 = Vec3::Zero(), O4{0.9, 0, 0}, A0, B0;
};

// Intersection of circles |B - A| = b and |B - O4| = c in the x-z plane, on the side of
// `near` (loop closure solved by hand, independent of the engine).
Vec3 circle_intersection(const Vec3& A, double b, const Vec3& O4, double c, const Vec3& near) {
  const Eigen::Vector2d p(A.x(), A.z()), o(O4.x(), O4.z());
  const double dist = (o - p).norm();
  const double l = (b * b - c * c + dist * dist) / (2 * dist);
  const double h = std::sqrt(b * b - l * l);
  const Eigen::Vector2d e = (o - p) / dist, n(-e.y(), e.x());
  const Eigen::Vector2d s1 = p + l * e + h * n, s2 = p + l * e - h * n;
  const Eigen::Vector2d nr(near.x(), near.z());
  const Eigen::Vector2d s = (s1 - nr).norm() < (s2 - nr).norm() ? s1 : s2;
  return {s.x(), 0.0, s.y()};
}

// Rotation about +y by q applied to the x-z vector r (R_y(q) r).
Vec3 rot_y(double q, const Vec3& r) {
  return {std::cos(q) * r.x() + std::sin(q) * r.z(), r.y(),
          -std::sin(q) * r.x() + std::cos(q) * r.z()};
}

void four_bar(Model& m, FourBar& fb) {
  fb.A0 = fb.O2 + fb.a * Vec3(std::cos(fb.theta0), 0, std::sin(fb.theta0));
  fb.B0 = circle_intersection(fb.A0, fb.b, fb.O4, fb.c, fb.A0 + Vec3(0.5, 0, 0.8));
  m.name = "four_bar";
  m.gravity = Vec3(0, 0, -9.81);
  auto link = [&](const std::string& n, int parent, const Vec3& origin, const Vec3& tip,
                  double mass) {
    Body b;
    b.name = n;
    b.parent = parent;
    b.joint = JointType::Revolute;
    b.joint_name = "q_" + n;
    b.axis = Vec3::UnitY();
    b.X_tree.p = origin;
    b.mass = mass;
    b.com = 0.5 * tip;
    const double L2 = tip.squaredNorm();
    b.inertia = (mass * L2 / 12.0) * Vec3(1, 1, 1).asDiagonal().toDenseMatrix();
    m.bodies.push_back(b);
  };
  link("crank", -1, fb.O2, fb.A0 - fb.O2, 1.0);
  link("coupler", 0, fb.A0 - fb.O2, fb.B0 - fb.A0, 2.0);
  link("rocker", -1, fb.O4, fb.B0 - fb.O4, 1.5);
  m.points = {{"B_coupler", 1, fb.B0 - fb.A0}, {"B_rocker", 2, fb.B0 - fb.O4}};
  m.position_constraints = {{"loop_x", 0, 1, Vec3::UnitX(), -1, 0.0, {}},
                            {"loop_z", 0, 1, Vec3::UnitZ(), -1, 0.0, {}}};
  m.finalize();
}

TEST(Constraints, FourBarFollowsLoopClosureKinematicsWithBoundedDriftAndConstantEnergy) {
  Model m;
  FourBar fb;
  four_bar(m, fb);
  ASSERT_EQ(m.ny(), 2 * 3 + 2 * 2);
  SolverOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  Simulator sim(m, InputSchedule(0), o);
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[3] = 2.0;  // crank spin; the others follow from G v = 0
  sim.initialize(0.0, y0, {}, {true, false, false});
  const Eigen::VectorXd u;
  const double E0 = sim.dae().energy(sim.y().data(), u);
  double worst_kin = 0, worst_g = 0, worst_gv = 0, worst_E = 0;
  Vec3 B_prev = fb.B0;
  for (int i = 1; i <= 1000; ++i) {
    sim.advance_to(0.01 * i);  // 10 s
    const Eigen::VectorXd& y = sim.y();
    // Independent kinematics: the crank angle fixes A; B by circle intersection; compare
    // with the rocker tip from the rocker coordinate.
    const Vec3 A = fb.O2 + rot_y(y[0], fb.A0 - fb.O2);
    const Vec3 B = circle_intersection(A, fb.b, fb.O4, fb.c, B_prev);
    const Vec3 B_rocker = fb.O4 + rot_y(y[2], fb.B0 - fb.O4);
    worst_kin = std::max(worst_kin, (B - B_rocker).norm());
    B_prev = B;
    const auto [g, gv] = sim.constraint_violation();
    worst_g = std::max(worst_g, g);
    worst_gv = std::max(worst_gv, gv);
    worst_E = std::max(worst_E, std::fabs(sim.dae().energy(y.data(), u) - E0));
  }
  RecordProperty("kinematics_error_m", std::to_string(worst_kin));
  RecordProperty("max_g_m", std::to_string(worst_g));
  RecordProperty("max_Gv_m_per_s", std::to_string(worst_gv));
  RecordProperty("energy_drift_J", std::to_string(worst_E));
  EXPECT_LT(worst_kin, 1e-8);
  EXPECT_LT(worst_g, 1e-8);
  EXPECT_LT(worst_gv, 1e-6);
  EXPECT_LT(worst_E, 1e-6 * std::fabs(E0) + 1e-6);
  EXPECT_GT(std::fabs(sim.y()[0]), 1.0);  // it did move
}

TEST(Constraints, ConsistentInitialisationClosesAnOpenLoopAndKeepsTheGivenCoordinate) {
  Model m;
  FourBar fb;
  four_bar(m, fb);
  Simulator sim(m, InputSchedule(0), SolverOptions{});
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.ny());
  y0[0] = 0.2;  // crank turned; coupler and rocker must follow
  sim.initialize(0.0, y0, {true, false, false}, {});
  const Eigen::VectorXd& y = sim.y();
  EXPECT_DOUBLE_EQ(y[0], 0.2);
  const Vec3 A = fb.O2 + rot_y(0.2, fb.A0 - fb.O2);
  const Vec3 B = circle_intersection(A, fb.b, fb.O4, fb.c, fb.B0);
  EXPECT_LT((fb.O4 + rot_y(y[2], fb.B0 - fb.O4) - B).norm(), 1e-10);
  EXPECT_LT(sim.constraint_violation().first, 1e-12);
}

TEST(Constraints, RollingDiscTravelsRadiusTimesAngleAndAcceleratesAsClosedForm) {
  // A disc of mass m, inertia I, radius r on a horizontal slide (x), spinning about +y, rolling
  // on ground with up +z: x' = r theta'. A torque T gives theta'' = T / (I + m r^2).
  Model m;
  m.name = "disc";
  const double mass = 3.0, I = 0.05, r = 0.25, T = 1.5;
  Body cart;
  cart.name = "cart";
  cart.joint = JointType::Prismatic;
  cart.joint_name = "x";
  cart.axis = Vec3::UnitX();
  Body disc;
  disc.name = "disc";
  disc.parent = 0;
  disc.joint = JointType::Revolute;
  disc.joint_name = "theta";
  disc.axis = Vec3::UnitY();
  disc.mass = mass;
  disc.inertia = Vec3(I, I, I).asDiagonal();
  m.bodies = {cart, disc};
  m.points = {{"centre", 1, Vec3::Zero()}};
  m.speed_constraints = {{"roll", 0, Vec3(0, 0, -r), Vec3::UnitX(), -1, {1}}};
  Moment::Params mp;
  mp.body1 = 1;
  mp.axis = Vec3::UnitY();
  mp.constant = T;
  m.elements.push_back(std::make_unique<Moment>("drive", mp));
  m.finalize();
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  Simulator sim(m, InputSchedule(0), o);
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  const double alpha = T / (I + mass * r * r);
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.1 * i;
    sim.advance_to(t);
    EXPECT_NEAR(sim.y()[1], 0.5 * alpha * t * t, 1e-8 * (1 + 0.5 * alpha * t * t));
    EXPECT_NEAR(sim.y()[0], r * sim.y()[1], 1e-9);
    EXPECT_NEAR(sim.rates()[3], alpha, 1e-9 * alpha);  // exact acceleration from the KKT solve
  }
  // The tangential contact force -A^T lambda_A equals m x'' (the only horizontal force).
  EXPECT_NEAR(-sim.y()[m.lambda_a_offset()], mass * r * alpha, 1e-8);
}

TEST(Constraints, RedundantConstraintsAreRejectedAtFinalize) {
  Model m;
  m.name = "x";
  Body b;
  b.name = "slider";
  b.joint = JointType::Prismatic;
  b.joint_name = "x";
  b.axis = Vec3::UnitX();
  b.mass = 1;
  m.bodies = {b};
  m.points = {{"p", 0, Vec3::Zero()}, {"g", -1, Vec3::Zero()}};
  m.position_constraints = {{"c1", 1, 0, Vec3::UnitX(), -1, 0.0, {}},
                            {"c2", 1, 0, Vec3::UnitX(), -1, 0.0, {}}};
  try {
    m.finalize();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not independent"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsim::core
