// Identities of the spatial algebra (Featherstone, RBDA Ch. 2).
#include <gtest/gtest.h>

#include <random>

#include "vsim/core/spatial.hpp"

namespace vsim::core {
namespace {

class SpatialTest : public ::testing::Test {
 protected:
  std::mt19937 rng{42};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Vec6 random6() {
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = u(rng);
    return v;
  }
  Transform random_transform() {
    return {Eigen::AngleAxisd(3 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized())
                .toRotationMatrix(),
            Vec3(u(rng), u(rng), u(rng))};
  }
};

TEST_F(SpatialTest, MotionTransformRoundTrip) {
  for (int k = 0; k < 20; ++k) {
    const Transform T = random_transform();
    const Vec6 m = random6();
    EXPECT_LT((T.motion_to_parent(T.motion_to_child(m)) - m).norm(), 1e-14);
    EXPECT_LT((T.force_to_parent(T.force_to_child(m)) - m).norm(), 1e-14);
  }
}

TEST_F(SpatialTest, MotionMatrixMatchesFunction) {
  const Transform T = random_transform();
  const Vec6 m = random6(), f = random6();
  const Mat6 X = T.motion_matrix();
  EXPECT_LT((X * m - T.motion_to_child(m)).norm(), 1e-14);
  // Forces transform with X^-T (RBDA eq. 2.26): parent force = X^T child force.
  EXPECT_LT((X.transpose() * f - T.force_to_parent(f)).norm(), 1e-14);
}

TEST_F(SpatialTest, PowerIsInvariant) {
  // m . f is the same in every frame (RBDA eq. 2.26).
  const Transform T = random_transform();
  const Vec6 m = random6(), f = random6();
  EXPECT_NEAR(T.motion_to_child(m).dot(T.force_to_child(f)), m.dot(f), 1e-14);
}

TEST_F(SpatialTest, CompositionMatchesSequentialTransforms) {
  const Transform A = random_transform(), B = random_transform();
  const Vec6 m = random6();
  EXPECT_LT(((A * B).motion_to_child(m) - B.motion_to_child(A.motion_to_child(m))).norm(), 1e-13);
  EXPECT_LT(((A * A.inverse()).p).norm(), 1e-14);
}

TEST_F(SpatialTest, CrossProductDuality) {
  // (v x m) . f = -m . (v x* f) (RBDA eq. 2.35).
  const Vec6 v = random6(), m = random6(), f = random6();
  EXPECT_NEAR(cross_motion(v, m).dot(f), -m.dot(cross_force(v, f)), 1e-14);
  EXPECT_LT(cross_motion(v, v).norm(), 1e-15);
}

TEST_F(SpatialTest, InertiaEnergyMatchesClassicalFormula) {
  // 1/2 v^T I v = 1/2 m |v_c|^2 + 1/2 w^T I_c w, with v_c the centre-of-mass velocity.
  const double mass = 3.0;
  const Vec3 c(0.2, -0.4, 0.7);
  Mat3 Ic;
  Ic << 2, 0.1, 0.2, 0.1, 3, -0.3, 0.2, -0.3, 4;
  const Vec6 v = random6();
  const Vec3 w = v.head<3>(), vo = v.tail<3>();
  const Vec3 vc = vo + w.cross(c);
  const double classical = 0.5 * mass * vc.squaredNorm() + 0.5 * w.dot(Ic * w);
  EXPECT_NEAR(0.5 * v.dot(spatial_inertia(mass, c, Ic) * v), classical, 1e-13);
}

TEST_F(SpatialTest, RpyMatchesUrdfConvention) {
  // URDF: fixed-axis roll about X, then pitch about Y, then yaw about Z.
  const Vec3 rpy(0.1, -0.2, 0.3);
  const Mat3 R = rpy_rotation(rpy);
  const Mat3 expected = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) *
                         Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                         Eigen::AngleAxisd(0.1, Vec3::UnitX()))
                            .toRotationMatrix();
  EXPECT_LT((R - expected).norm(), 1e-15);
  EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), 1e-15);
}

}  // namespace
}  // namespace vsim::core
