// Spatial (6-D) vector algebra after R. Featherstone, "Rigid Body Dynamics Algorithms",
// Springer 2008 (RBDA), Ch. 2. Motion vectors are m = [w; v] (angular first), force vectors
// f = [n; f]. Notation (docs/notation.md): a Transform T_AB is the pose of frame B in frame A,
// R_AB its rotation (columns: B's axes in A coordinates) and p_AB the position of B's origin in A.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vsim::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Skew-symmetric matrix [a]x such that [a]x b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

/// Rigid transform T_AB (pose of B in A). As a Plücker transform it maps A-coordinates to
/// B-coordinates with E = R_AB^T, r = p_AB (RBDA eq. 2.24).
struct Transform {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static Transform identity() { return {}; }
  /// T_AC = T_AB * T_BC.
  Transform operator*(const Transform& bc) const { return {R * bc.R, p + R * bc.p}; }
  Transform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  /// A point given in B coordinates, expressed in A.
  Vec3 apply(const Vec3& x_B) const { return p + R * x_B; }

  /// Motion vector from A coordinates to B coordinates (RBDA eq. 2.24: w' = E w, v' = E(v - r x w)).
  Vec6 motion_to_child(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = R.transpose() * m.head<3>();
    out.tail<3>() = R.transpose() * (m.tail<3>() - p.cross(m.head<3>()));
    return out;
  }
  /// Motion vector from B coordinates to A coordinates (inverse of motion_to_child).
  Vec6 motion_to_parent(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = R * m.head<3>();
    out.tail<3>() = R * m.tail<3>() + p.cross(out.head<3>());
    return out;
  }
  /// Force vector from B coordinates to A coordinates (X^T for the motion transform A->B).
  Vec6 force_to_parent(const Vec6& f) const {
    Vec6 out;
    out.tail<3>() = R * f.tail<3>();
    out.head<3>() = R * f.head<3>() + p.cross(out.tail<3>());
    return out;
  }
  /// Force vector from A coordinates to B coordinates (RBDA eq. 2.25).
  Vec6 force_to_child(const Vec6& f) const {
    Vec6 out;
    out.tail<3>() = R.transpose() * f.tail<3>();
    out.head<3>() = R.transpose() * (f.head<3>() - p.cross(f.tail<3>()));
    return out;
  }
  /// 6x6 Plücker matrix of the motion transform A -> B (RBDA eq. 2.24).
  Mat6 motion_matrix() const {
    Mat6 X;
    const Mat3 E = R.transpose();
    X.topLeftCorner<3, 3>() = E;
    X.topRightCorner<3, 3>().setZero();
    X.bottomLeftCorner<3, 3>() = -E * skew(p);
    X.bottomRightCorner<3, 3>() = E;
    return X;
  }
};

/// Rotation matrix R_AB for a rotation by angle q about the unit axis a (right-hand rule).
inline Mat3 axis_rotation(const Vec3& axis, double q) {
  return Eigen::AngleAxisd(q, axis).toRotationMatrix();
}

/// URDF roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Mat3 rpy_rotation(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

/// Spatial cross product for motion vectors, v x m (RBDA eq. 2.31).
inline Vec6 cross_motion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  const Vec3 w = v.head<3>(), vl = v.tail<3>();
  out.head<3>() = w.cross(m.head<3>());
  out.tail<3>() = w.cross(m.tail<3>()) + vl.cross(m.head<3>());
  return out;
}

/// Spatial cross product for force vectors, v x* f (RBDA eq. 2.32).
inline Vec6 cross_force(const Vec6& v, const Vec6& f) {
  Vec6 out;
  const Vec3 w = v.head<3>(), vl = v.tail<3>();
  out.head<3>() = w.cross(f.head<3>()) + vl.cross(f.tail<3>());
  out.tail<3>() = w.cross(f.tail<3>());
  return out;
}

/// Spatial inertia of a rigid body about its frame origin, from mass m, centre of mass c and
/// rotational inertia I_c about the centre of mass, all in body coordinates (RBDA eq. 2.63).
inline Mat6 spatial_inertia(double m, const Vec3& c, const Mat3& I_c) {
  Mat6 I;
  const Mat3 C = skew(c);
  I.topLeftCorner<3, 3>() = I_c + m * C * C.transpose();
  I.topRightCorner<3, 3>() = m * C;
  I.bottomLeftCorner<3, 3>() = m * C.transpose();
  I.bottomRightCorner<3, 3>() = m * Mat3::Identity();
  return I;
}

}  // namespace vsim::core
