#include "vsim/core/algorithms.hpp"

#include <bit>
#include <cstdint>

namespace vsim::core {
namespace {

// Joint transform T_{joint frame, body} for coordinate value q (RBDA Table 4.1).
Transform joint_transform(const Body& b, double q) {
  switch (b.joint) {
    case JointType::Revolute:
      return {axis_rotation(b.axis, q), Vec3::Zero()};
    case JointType::Prismatic:
      return {Mat3::Identity(), b.axis * q};
    case JointType::Fixed:
      break;
  }
  return Transform::identity();
}

// Motion subspace S of a single-axis joint in body coordinates.
Vec6 motion_subspace(const Body& b) {
  Vec6 s = Vec6::Zero();
  if (b.joint == JointType::Revolute) s.head<3>() = b.axis;
  if (b.joint == JointType::Prismatic) s.tail<3>() = b.axis;
  return s;
}

}  // namespace

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& v) {
  const auto n = model.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    const double qi = b.dof >= 0 ? q[b.dof] : 0.0;
    data.X_up[i] = b.X_tree * joint_transform(b, qi);
    data.vJ[i] = b.dof >= 0 ? Vec6(motion_subspace(b) * v[b.dof]) : Vec6::Zero();
    if (b.parent >= 0) {
      data.pose[i] = data.pose[b.parent] * data.X_up[i];
      data.v[i] = data.X_up[i].motion_to_child(data.v[b.parent]) + data.vJ[i];
    } else {
      data.pose[i] = data.X_up[i];
      data.v[i] = data.vJ[i];
    }
  }
}

void update_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& q_old, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& v_old) {
  // A body's joint transform depends on its own coordinate, its pose on its parent's pose, its
  // velocity on its parent's velocity and its own speed: each is recomputed only where one of
  // those changed, so that everything is bit for bit what forward_kinematics(q, v) gives.
  constexpr unsigned char kPose = 1, kSpeed = 2;
  const auto n = model.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    const unsigned char from_parent = b.parent >= 0 ? data.changed[b.parent] : 0;
    unsigned char c = from_parent;
    if (b.dof >= 0 && !same_bits(q[b.dof], q_old[b.dof])) {
      data.X_up[i] = b.X_tree * joint_transform(b, q[b.dof]);
      c |= kPose;
    }
    if (b.dof >= 0 && !same_bits(v[b.dof], v_old[b.dof])) {
      data.vJ[i] = Vec6(motion_subspace(b) * v[b.dof]);
      c |= kSpeed;
    }
    if (c & kPose) data.pose[i] = b.parent >= 0 ? data.pose[b.parent] * data.X_up[i] : data.X_up[i];
    if (c != 0)
      data.v[i] = b.parent >= 0 ? Vec6(data.X_up[i].motion_to_child(data.v[b.parent]) + data.vJ[i])
                                : data.vJ[i];
    data.changed[i] = c;
  }
}

namespace {
// The spatial inertia times a motion (w, v) about the body origin, from the mass, centre of mass
// c and rotational inertia I_c: p = m (v + w x c), (I_c w + c x p, p). The same as b.I * m
// (RBDA eq. 2.63) up to rounding, in 33 flops instead of 66.
Vec6 inertia_times(const Body& b, const Vec6& m) {
  const Vec3 w = m.head<3>();
  const Vec3 p = b.mass * (m.tail<3>() + w.cross(b.com));
  Vec6 h;
  h.head<3>() = b.inertia * w + b.com.cross(p);
  h.tail<3>() = p;
  return h;
}
}  // namespace

void rnea(const Model& model, Data& data, const Eigen::VectorXd& qdd) {
  // RBDA Table 5.1: a_0 = -g, forward pass for accelerations and body forces, backward pass
  // projecting forces onto the joint axes. External forces (world coordinates) are mapped to
  // body coordinates with the force transform of T_{W,i}.
  const int n = static_cast<int>(model.bodies.size());
  Vec6 a0 = Vec6::Zero();
  a0.tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    const Vec6 a_parent = b.parent >= 0 ? data.a[b.parent] : a0;
    Vec6 ai = data.X_up[i].motion_to_child(a_parent);
    if (b.dof >= 0) ai += motion_subspace(b) * qdd[b.dof] + cross_motion(data.v[i], data.vJ[i]);
    data.a[i] = ai;
    if (b.mass == 0.0 && b.inertia.isZero()) {  // a massless link: I = 0, only applied forces
      data.f[i] = Vec6::Zero() - data.pose[i].force_to_child(data.f_ext[i]);
      continue;
    }
    const Vec6 Iv = inertia_times(b, data.v[i]);
    data.f[i] = inertia_times(b, ai) + cross_force(data.v[i], Iv) -
                data.pose[i].force_to_child(data.f_ext[i]);
  }
  for (int i = n - 1; i >= 0; --i) {
    const Body& b = model.bodies[i];
    if (b.dof >= 0) data.tau[b.dof] = motion_subspace(b).dot(data.f[i]);
    if (b.parent >= 0) data.f[b.parent] += data.X_up[i].force_to_parent(data.f[i]);
  }
}

void crba(const Model& model, Data& data) {
  // RBDA Table 6.2.
  const int n = static_cast<int>(model.bodies.size());
  for (int i = 0; i < n; ++i) data.Ic[i] = model.bodies[i].I;
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.bodies[i].parent;
    if (p >= 0) {
      const Mat6 X = data.X_up[i].motion_matrix();
      data.Ic[p] += X.transpose() * data.Ic[i] * X;
    }
  }
  data.M.setZero();
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    if (b.dof < 0) continue;
    Vec6 F = data.Ic[i] * motion_subspace(b);
    data.M(b.dof, b.dof) = motion_subspace(b).dot(F);
    int j = i;
    while (model.bodies[j].parent >= 0) {
      F = data.X_up[j].force_to_parent(F);
      j = model.bodies[j].parent;
      const Body& bj = model.bodies[j];
      if (bj.dof >= 0) {
        const double h = F.dot(motion_subspace(bj));
        data.M(b.dof, bj.dof) = h;
        data.M(bj.dof, b.dof) = h;
      }
    }
  }
}

void update_motion_subspaces(const Model& model, Data& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    if (b.dof >= 0) data.S_world[b.dof] = data.pose[i].motion_to_parent(motion_subspace(b));
  }
}

Vec3 point_position(const Model& model, const Data& data, int point) {
  const Point& p = model.points[point];
  return p.body >= 0 ? data.pose[p.body].apply(p.position) : p.position;
}

Vec3 nominal_point_position(const Model& model, int point) {
  Data d(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  forward_kinematics(model, d, zero, zero);
  return point_position(model, d, point);
}

std::vector<Vec3> nominal_point_positions(const Model& model) {
  Data d(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  forward_kinematics(model, d, zero, zero);
  std::vector<Vec3> out;
  out.reserve(model.points.size());
  for (std::size_t p = 0; p < model.points.size(); ++p)
    out.push_back(point_position(model, d, static_cast<int>(p)));
  return out;
}

void point_jacobian(const Model& model, const Data& data, int body, const Vec3& p_world,
                    Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) {
  J.setZero();
  if (body < 0) return;
  for (int dof : model.support(body)) {
    const Vec6& s = data.S_world[dof];
    J.col(dof) = s.tail<3>() + s.head<3>().cross(p_world);
  }
}

namespace {
// Spatial acceleration of body i for joint accelerations qdd without the gravity offset (RBDA
// eq. 5.7), body coordinates: down the chain from the root, without a heap-allocated path.
Vec6 body_acceleration(const Model& model, const Data& data, const double* qdd, int i) {
  if (i < 0) return Vec6::Zero();
  const Body& b = model.bodies[i];
  Vec6 a = data.X_up[i].motion_to_child(body_acceleration(model, data, qdd, b.parent));
  if (b.dof >= 0) a += motion_subspace(b) * qdd[b.dof] + cross_motion(data.v[i], data.vJ[i]);
  return a;
}
}  // namespace

Vec3 body_point_acceleration(const Model& model, const Data& data, const double* qdd, int body,
                             const Vec3& local) {
  if (body < 0) return Vec3::Zero();
  return body_point_acceleration(data, body_acceleration(model, data, qdd, body), body, local);
}

void body_accelerations(const Model& model, const Data& data, const double* qdd, int count,
                        Vec6* a) {
  for (int i = 0; i < count; ++i) {
    const Body& b = model.bodies[static_cast<std::size_t>(i)];
    a[i] = b.parent < 0 ? Vec6::Zero().eval() : data.X_up[i].motion_to_child(a[b.parent]);
    if (b.dof >= 0) a[i] += motion_subspace(b) * qdd[b.dof] + cross_motion(data.v[i], data.vJ[i]);
  }
}

Vec3 body_point_acceleration(const Data& data, const Vec6& a, int body, const Vec3& local) {
  if (body < 0) return Vec3::Zero();
  // The classical acceleration of a body-fixed point: a_p = a_O + w x v_O + wd x c + w x (w x c)
  // (RBDA 2.11).
  const Vec3 w = data.v[body].head<3>(), vO = data.v[body].tail<3>();
  const Vec3 wd = a.head<3>(), aO = a.tail<3>();
  const Vec3 acc = aO + w.cross(vO) + wd.cross(local) + w.cross(w.cross(local));
  return data.pose[body].R * acc;
}

Vec3 body_point_acceleration(const Model& model, const Data& data, const Eigen::VectorXd& qdd,
                             int body, const Vec3& local) {
  return body_point_acceleration(model, data, qdd.data(), body, local);
}

double kinetic_energy(const Model& model, const Data& data) {
  double T = 0.0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i)
    T += 0.5 * data.v[i].dot(model.bodies[i].I * data.v[i]);
  return T;
}

double gravity_potential_energy(const Model& model, const Data& data) {
  double U = 0.0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    if (b.mass > 0) U -= b.mass * model.gravity.dot(data.pose[i].apply(b.com));
  }
  return U;
}

}  // namespace vsim::core
