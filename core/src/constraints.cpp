#include "vsim/core/constraints.hpp"

#include <algorithm>
#include <cmath>

#include "vsim/core/algorithms.hpp"

namespace vsim::core {
namespace {

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Spatial accelerations of all bodies for v' = 0 and no gravity (the velocity-product part,
// RBDA eq. 5.7 with qdd = 0), body coordinates.
void bias_accelerations(const Model& model, const Data& data, std::vector<Vec6>& a) {
  a.resize(model.bodies.size());
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Vec6 ap = b.parent >= 0 ? a[b.parent] : Vec6::Zero();
    a[i] = data.X_up[i].motion_to_child(ap);
    if (b.dof >= 0) a[i] += cross_motion(data.v[i], data.vJ[i]);
  }
}

struct BodyMotion {
  Vec3 w = Vec3::Zero(), alpha0 = Vec3::Zero();  // world angular velocity, bias angular accel
};

BodyMotion body_motion(const Data& data, const std::vector<Vec6>& a0, int body) {
  BodyMotion m;
  if (body < 0) return m;
  m.w = data.pose[body].R * data.v[body].head<3>();
  m.alpha0 = data.pose[body].R * a0[body].head<3>();
  return m;
}

// Classical world acceleration of a body-fixed point for v' = 0 (RBDA eq. 2.11 form).
Vec3 point_bias_acceleration(const Data& data, const std::vector<Vec6>& a0, int body,
                             const Vec3& local) {
  if (body < 0) return Vec3::Zero();
  const Vec3 w = data.v[body].head<3>(), vO = data.v[body].tail<3>();
  const Vec3 wd = a0[body].head<3>(), aO = a0[body].tail<3>();
  return data.pose[body].R * (aO + w.cross(vO) + wd.cross(local) + w.cross(w.cross(local)));
}

// 3 x nv angular-velocity Jacobian of a body (world axes).
void angular_jacobian(const Model& model, const Data& data, int body, Mat3X& J) {
  J.setZero();
  if (body < 0) return;
  for (int dof : model.support(body)) J.col(dof) = data.S_world[dof].head<3>();
}

Vec3 world_direction(const Data& data, int frame_body, const Vec3& d) {
  return frame_body >= 0 ? Vec3(data.pose[frame_body].R * d) : d;
}

Vec3 world_angular_velocity(const Data& data, int body) {
  return body >= 0 ? Vec3(data.pose[body].R * data.v[body].head<3>()) : Vec3::Zero();
}

// A position constraint at the current kinematics: its points, their difference and the world
// direction (g = d.dp - nominal).
struct PositionGeometry {
  Vec3 p1, p2, dp, d;
};

PositionGeometry position_geometry(const Model& model, const Data& data,
                                   const PositionConstraint& c) {
  const Point& P1 = model.points[c.point1];
  const Point& P2 = model.points[c.point2];
  PositionGeometry x;
  x.p1 = body_point_position(data, P1.body, P1.position);
  x.p2 = body_point_position(data, P2.body, P2.position);
  x.dp = x.p2 - x.p1;
  x.d = world_direction(data, c.frame_body, c.direction);
  return x;
}

// G v = d.(v2 - v1) + (w_f x d).(p2 - p1), from the points' velocities.
double position_rate(const Model& model, const Data& data, const PositionConstraint& c,
                     const PositionGeometry& x) {
  const Point& P1 = model.points[c.point1];
  const Point& P2 = model.points[c.point2];
  double gd = x.d.dot(body_point_velocity(data, P2.body, P2.position) -
                      body_point_velocity(data, P1.body, P1.position));
  if (c.frame_body >= 0) gd += world_angular_velocity(data, c.frame_body).cross(x.d).dot(x.dp);
  return gd;
}

// A v = d.(v_p + w x o) of a speed constraint with world direction d.
double speed_rate(const Model& model, const Data& data, const SpeedConstraint& c, const Vec3& d) {
  const Point& P = model.points[c.point];
  return d.dot(body_point_velocity(data, P.body, P.position) +
               world_angular_velocity(data, P.body).cross(c.offset));
}

}  // namespace

std::pair<double, double> constraint_drift(const Model& model, const Data& data) {
  double pos = 0.0, vel = 0.0;
  for (const PositionConstraint& c : model.position_constraints) {
    const PositionGeometry x = position_geometry(model, data, c);
    pos = std::max(pos, std::abs(x.d.dot(x.dp) - c.nominal));
    vel = std::max(vel, std::abs(position_rate(model, data, c, x)));
  }
  for (const SpeedConstraint& c : model.speed_constraints) {
    const Vec3 d = world_direction(data, c.frame_body, c.direction);
    vel = std::max(vel, std::abs(speed_rate(model, data, c, d)));
  }
  return {pos, vel};
}

void constraint_residual(const Model& model, const Data& data, const double* lambda,
                         const double* mu, const double* lambda_a, ConstraintTerms& scratch,
                         double* rq, double* rv, double* g, double* gv, double* av) {
  const std::size_t nb = model.bodies.size();
  std::vector<Vec6>& wl = scratch.w_lambda;
  std::vector<Vec6>& wm = scratch.w_mu;
  wl.assign(nb, Vec6::Zero());  // no allocation once sized
  wm.assign(nb, Vec6::Zero());
  auto add_force = [](std::vector<Vec6>& w, int body, const Vec3& p, const Vec3& F) {
    if (body < 0) return;
    w[static_cast<std::size_t>(body)].head<3>() += p.cross(F);
    w[static_cast<std::size_t>(body)].tail<3>() += F;
  };
  auto add_moment = [](std::vector<Vec6>& w, int body, const Vec3& m) {
    if (body >= 0) w[static_cast<std::size_t>(body)].head<3>() += m;
  };
  const int ng = model.num_position_constraints(), na = model.num_speed_constraints();
  // G row k = d^T (J2 - J1) + (d x dp)^T Jw_f: G^T x is the force x d at p2, -x d at p1 and the
  // moment x (d x dp) on the frame body.
  for (int k = 0; k < ng; ++k) {
    const PositionConstraint& c = model.position_constraints[k];
    const int b1 = model.points[c.point1].body, b2 = model.points[c.point2].body;
    const PositionGeometry x = position_geometry(model, data, c);
    const Vec3& d = x.d;
    g[k] = d.dot(x.dp) - c.nominal;
    gv[k] = position_rate(model, data, c, x);
    add_force(wl, b2, x.p2, lambda[k] * d);
    add_force(wl, b1, x.p1, -lambda[k] * d);
    add_force(wm, b2, x.p2, mu[k] * d);
    add_force(wm, b1, x.p1, -mu[k] * d);
    if (c.frame_body >= 0) {
      const Vec3 n = d.cross(x.dp);
      add_moment(wl, c.frame_body, lambda[k] * n);
      add_moment(wm, c.frame_body, mu[k] * n);
    }
  }
  // A row k = d^T Jp + (o x d)^T Jw: A^T x is the force x d at p and the moment x (o x d).
  for (int k = 0; k < na; ++k) {
    const SpeedConstraint& c = model.speed_constraints[k];
    const Point& P = model.points[c.point];
    const Vec3 p = body_point_position(data, P.body, P.position);
    const Vec3 d = world_direction(data, c.frame_body, c.direction);
    av[k] = speed_rate(model, data, c, d);
    add_force(wl, P.body, p, lambda_a[k] * d);
    add_moment(wl, P.body, lambda_a[k] * c.offset.cross(d));
  }
  // Subtree sums (world forces about one origin add directly), projected on each joint.
  for (std::size_t i = nb; i-- > 0;) {
    const Body& b = model.bodies[i];
    if (b.dof >= 0) {
      rq[b.dof] += data.S_world[b.dof].dot(wm[i]);
      rv[b.dof] += data.S_world[b.dof].dot(wl[i]);
    }
    if (b.parent >= 0) {
      wl[static_cast<std::size_t>(b.parent)] += wl[i];
      wm[static_cast<std::size_t>(b.parent)] += wm[i];
    }
  }
}

double position_constraint_nominal(const Model& model, const PositionConstraint& c) {
  Data d(model);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv());
  forward_kinematics(model, d, z, z);
  const Vec3 dir = world_direction(d, c.frame_body, c.direction);
  return dir.dot(point_position(model, d, c.point2) - point_position(model, d, c.point1));
}

void evaluate_constraints(const Model& model, const Data& data, ConstraintTerms& out,
                          bool with_bias) {
  const int nv = model.nv(), ng = model.num_position_constraints(),
            na = model.num_speed_constraints();
  out.g.resize(ng);
  out.G.resize(ng, nv);
  out.A.resize(na, nv);
  out.Gdot_v.setZero(ng);
  out.Adot_v.setZero(na);
  std::vector<Vec6>& a0 = out.a0;
  if (with_bias) bias_accelerations(model, data, a0);
  out.J1.resize(3, nv);  // no-ops after the first call
  out.J2.resize(3, nv);
  out.Jw.resize(3, nv);
  auto& J1 = out.J1;
  auto& J2 = out.J2;
  auto& Jw = out.Jw;

  // g = d.(p2 - p1) - g0. With d = R_f d_f: gdot = d.(v2 - v1) + (w_f x d).(p2 - p1), so
  // G = d^T (J2 - J1) + (d x (p2 - p1))^T Jw_f, and at v' = 0
  // gddot = d.(a2 - a1) + 2 (w_f x d).(v2 - v1) + (alpha_f x d + w_f x (w_f x d)).(p2 - p1).
  for (int k = 0; k < ng; ++k) {
    const PositionConstraint& c = model.position_constraints[k];
    const Point& P1 = model.points[c.point1];
    const Point& P2 = model.points[c.point2];
    const PositionGeometry x = position_geometry(model, data, c);
    const Vec3 &p1 = x.p1, &p2 = x.p2, &dp = x.dp, &d = x.d;
    out.g[k] = d.dot(dp) - c.nominal;
    point_jacobian(model, data, P1.body, p1, J1);
    point_jacobian(model, data, P2.body, p2, J2);
    J2 -= J1;  // in place: no temporary for the difference
    out.G.row(k).noalias() = d.transpose() * J2;
    if (c.frame_body >= 0) {
      angular_jacobian(model, data, c.frame_body, Jw);
      out.G.row(k).noalias() += d.cross(dp).transpose() * Jw;
    }
    if (with_bias) {
      const Vec3 da = point_bias_acceleration(data, a0, P2.body, P2.position) -
                      point_bias_acceleration(data, a0, P1.body, P1.position);
      double gdd = d.dot(da);
      if (c.frame_body >= 0) {
        const Vec3 dv = body_point_velocity(data, P2.body, P2.position) -
                        body_point_velocity(data, P1.body, P1.position);
        const BodyMotion f = body_motion(data, a0, c.frame_body);
        const Vec3 dd = f.w.cross(d);
        gdd += 2.0 * dd.dot(dv) + (f.alpha0.cross(d) + f.w.cross(dd)).dot(dp);
      }
      out.Gdot_v[k] = gdd;
    }
  }

  // s = d.(v_p + w x o) = A v with A = d^T Jp + (o x d)^T Jw (o fixed in the world); at v' = 0
  // sdot = d.(a_p + alpha x o) + (w_f x d).(v_p + w x o).
  for (int k = 0; k < na; ++k) {
    const SpeedConstraint& c = model.speed_constraints[k];
    const Point& P = model.points[c.point];
    const Vec3 p = body_point_position(data, P.body, P.position);
    const Vec3 d = world_direction(data, c.frame_body, c.direction);
    point_jacobian(model, data, P.body, p, J1);
    angular_jacobian(model, data, P.body, Jw);
    out.A.row(k).noalias() = d.transpose() * J1;
    out.A.row(k).noalias() += c.offset.cross(d).transpose() * Jw;
    if (with_bias) {
      const BodyMotion b = body_motion(data, a0, P.body);
      double sd =
          d.dot(point_bias_acceleration(data, a0, P.body, P.position) + b.alpha0.cross(c.offset));
      if (c.frame_body >= 0) {
        const BodyMotion f = body_motion(data, a0, c.frame_body);
        sd += f.w.cross(d).dot(body_point_velocity(data, P.body, P.position) + b.w.cross(c.offset));
      }
      out.Adot_v[k] = sd;
    }
  }
}

}  // namespace vsim::core
