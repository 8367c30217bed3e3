// Recursive multibody algorithms over (const Model&, Data&), after Featherstone, RBDA (2008).
#pragma once

#include <Eigen/Core>

#include "vsim/core/data.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

/// Positions and velocities of all bodies (RBDA Table 5.1, first loop without accelerations).
void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& v);

/// forward_kinematics() at (q, v) for data that holds the kinematics of (q_old, v_old): only
/// the joints whose coordinate or speed changed (bit for bit) and the bodies after them are
/// recomputed, with the same result as forward_kinematics(q, v) (a difference column of one
/// coordinate recomputes one joint and its subtree).
void update_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& q_old, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& v_old);

/// Inverse dynamics by the recursive Newton-Euler algorithm (RBDA Table 5.1), with gravity as
/// a base acceleration and the external forces data.f_ext. Needs forward_kinematics().
/// Writes data.tau = M(q) qdd + C(q, v) - Q_ext.
void rnea(const Model& model, Data& data, const Eigen::VectorXd& qdd);

/// Joint-space mass matrix by the composite-rigid-body algorithm (RBDA Table 6.2) into data.M.
/// Needs forward_kinematics() (only the X_up part).
void crba(const Model& model, Data& data);

/// World-frame motion subspace of every coordinate into data.S_world. Needs forward_kinematics().
void update_motion_subspaces(const Model& model, Data& data);

/// World position of a model point. Needs forward_kinematics().
Vec3 point_position(const Model& model, const Data& data, int point);
/// World position of a model point at the nominal configuration (q = 0).
Vec3 nominal_point_position(const Model& model, int point);
/// Every point's world position at q = 0 (one forward kinematics for all of them).
std::vector<Vec3> nominal_point_positions(const Model& model);
/// World position of a body-fixed location. (Inline: the residual calls it per constraint point.)
inline Vec3 body_point_position(const Data& data, int body, const Vec3& local) {
  return body >= 0 ? data.pose[static_cast<std::size_t>(body)].apply(local) : local;
}
/// World velocity of a body-fixed location. Needs forward_kinematics().
inline Vec3 body_point_velocity(const Data& data, int body, const Vec3& local) {
  if (body < 0) return Vec3::Zero();
  const Vec6& v = data.v[static_cast<std::size_t>(body)];
  return data.pose[static_cast<std::size_t>(body)].R * (v.tail<3>() + v.head<3>().cross(local));
}

/// 3 x nv Jacobian of the world velocity of the body-fixed point currently at p_world.
/// Needs update_motion_subspaces().
void point_jacobian(const Model& model, const Data& data, int body, const Vec3& p_world,
                    Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J);

/// World acceleration of a body-fixed location for joint accelerations qdd (no gravity offset).
/// Needs forward_kinematics().
Vec3 body_point_acceleration(const Model& model, const Data& data, const Eigen::VectorXd& qdd,
                             int body, const Vec3& local);
/// As above with qdd given as nv contiguous values (no copy; allocation-free).
Vec3 body_point_acceleration(const Model& model, const Data& data, const double* qdd, int body,
                             const Vec3& local);
/// The spatial accelerations (body coordinates, no gravity offset) of bodies 0 .. count-1 in one
/// pass from the root, into a[0 .. count). Needs forward_kinematics().
void body_accelerations(const Model& model, const Data& data, const double* qdd, int count,
                        Vec6* a);
/// body_point_acceleration() with the body's spatial acceleration a_body given.
Vec3 body_point_acceleration(const Data& data, const Vec6& a_body, int body, const Vec3& local);

/// Kinetic energy 1/2 v^T M v, summed over bodies. Needs forward_kinematics().
double kinetic_energy(const Model& model, const Data& data);
/// Gravitational potential energy -sum m g.p_com. Needs forward_kinematics().
double gravity_potential_energy(const Model& model, const Data& data);

}  // namespace vsim::core
