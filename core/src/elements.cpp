#include "vsim/core/elements.hpp"

#include <cmath>

#include "vsim/core/algorithms.hpp"

namespace vsim::core {
namespace {


void check_point(const Model& m, int p, const std::string& elem) {
  if (p < 0 || p >= static_cast<int>(m.points.size()))
    throw Error("element '" + elem + "' refers to a missing point");
}
void check_input(const Model& m, int i, const std::string& elem) {
  if (i >= static_cast<int>(m.inputs.size()))
    throw Error("element '" + elem + "' refers to a missing input");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
Strut::Strut(std::string name, Params p) : ForceElement(std::move(name)), p_(p) {}

std::vector<std::string> Strut::state_names() const {
  if (p_.actuator_input < 0) return {};
  return {name() + ".e", name() + ".e_dot"};
}
std::vector<std::string> Strut::quantity_names() const {
  return {"length", "deflection", "rate", "force", "actuator_extension", "spring_deflection"};
}

namespace {
// s tanh(x/s) and its derivative; the identity for s = inf.
double smooth_limit(double x, double s) {
  return std::isinf(s) ? x : s * std::tanh(x / s);
}
double smooth_limit_slope(double x, double s) {
  if (std::isinf(s)) return 1.0;
  const double t = std::tanh(x / s);
  return 1.0 - t * t;
}
}  // namespace

void Strut::rest_states(const Eigen::VectorXd& u, double* x) const {
  if (p_.actuator_input < 0) return;
  x[0] = smooth_limit(u[p_.actuator_input], p_.stroke);
  x[1] = 0.0;
}

double Strut::actuator_acceleration(double u, double e, double ed, double* d_u, double* d_e,
                                    double* d_ed) const {
  const double wn = p_.wn, dl = p_.delta;
  const double us = smooth_limit(u, p_.stroke), dus = smooth_limit_slope(u, p_.stroke);
  const double r = wn * (us - e) / (2 * dl);
  const double rs = smooth_limit(r, p_.rate_limit), drs = smooth_limit_slope(r, p_.rate_limit);
  // e'' = 2 delta wn (rs - e'); without limits wn^2 (u - e) - 2 delta wn e'.
  if (d_u) *d_u = 2 * dl * wn * drs * wn * dus / (2 * dl);
  if (d_e) *d_e = -2 * dl * wn * drs * wn / (2 * dl);
  if (d_ed) *d_ed = -2 * dl * wn;
  return 2 * dl * wn * (rs - ed);
}

void Strut::finalize(const Model& model) {
  check_point(model, p_.point1, name());
  check_point(model, p_.point2, name());
  check_input(model, p_.actuator_input, name());
  check_input(model, p_.force_input, name());
  if (p_.stiffness < 0 || p_.damping < 0)
    throw Error("strut '" + name() + "' has negative stiffness or damping");
  if (p_.actuator_input >= 0 && (!(p_.wn > 0) || !(p_.delta > 0)))
    throw Error("strut '" + name() + "': actuator wn and delta must be positive");
  if (!(p_.stroke > 0) || !(p_.rate_limit > 0))
    throw Error("strut '" + name() + "': actuator stroke and rate limit must be positive");
  nominal_length_ =
      (nominal_point_position(model, p_.point2) - nominal_point_position(model, p_.point1)).norm();
  if (nominal_length_ < 1e-9)
    throw Error("strut '" + name() + "' has coincident end points at the nominal configuration");
  free_length_ = std::isnan(p_.free_length) ? nominal_length_ : p_.free_length;
}

Strut::Geometry Strut::geometry(const Model& model, const Data& data) const {
  const Point& P1 = model.points[p_.point1];
  const Point& P2 = model.points[p_.point2];
  Geometry g;
  g.r1 = body_point_position(data, P1.body, P1.position);
  g.r2 = body_point_position(data, P2.body, P2.position);
  g.length = (g.r2 - g.r1).norm();
  g.n = (g.r2 - g.r1) / g.length;
  return g;
}

void Strut::evaluate(const Model& model, Data& data, const double* x, const Eigen::VectorXd& u,
                     double* xdot, double* values) const {
  const Point& P1 = model.points[p_.point1];
  const Point& P2 = model.points[p_.point2];
  const auto [r1, r2, len, n] = geometry(model, data);
  const double rate = n.dot(body_point_velocity(data, P2.body, P2.position) -
                            body_point_velocity(data, P1.body, P1.position));
  double e = 0.0;
  if (p_.actuator_input >= 0) {
    e = x[0];
    const double ed = x[1];
    xdot[0] = ed;
    xdot[1] = actuator_acceleration(u[p_.actuator_input], e, ed, nullptr, nullptr, nullptr);
  }
  double f = p_.preload - p_.stiffness * (len - free_length_ - e) - p_.damping * rate;
  if (p_.force_input >= 0) f += u[p_.force_input];
  add_to_body(data, P2.body, point_force(r2, f * n));
  add_to_body(data, P1.body, point_force(r1, -f * n));
  values[0] = len;
  values[1] = len - nominal_length_;
  values[2] = rate;
  values[3] = f;
  values[4] = e;
  values[5] = len - nominal_length_ - e;
}

void Strut::add_jacobian(const Model& model, const Data& data, const double* x,
                         const Eigen::VectorXd& u, JacobianView& jac) const {
  // Q = G^T n f with G = J2 - J1. Kept terms: dQ/dq = G^T (df/dx n n^T + f/x (I - n n^T)) G,
  // dQ/dv = G^T (df/dv) n n^T G, dQ/de = G^T n k; dropped: f dG/dq and df/dv dv_rel/dq
  // (second order about a static configuration; IDA needs only an approximate Newton matrix).
  const int nv = jac.nv;
  const Point& P1 = model.points[p_.point1];
  const Point& P2 = model.points[p_.point2];
  const auto [r1, r2, len, n] = geometry(model, data);
  auto& J1 = jac.scratch.J1;
  auto& G = jac.scratch.J2;
  auto& TG = jac.scratch.J3;
  auto& g = jac.scratch.r1;
  point_jacobian(model, data, P1.body, r1, J1);
  point_jacobian(model, data, P2.body, r2, G);
  G -= J1;  // G = J2 - J1
  g.noalias() = n.transpose() * G;
  const double e = p_.actuator_input >= 0 ? x[0] : 0.0;
  const double f = p_.preload - p_.stiffness * (len - free_length_ - e);
  const Mat3 T = (f / len) * (Mat3::Identity() - n * n.transpose());
  auto Jqq = jac.J.block(nv, 0, nv, nv);
  auto Jqv = jac.J.block(nv, nv, nv, nv);
  TG.noalias() = T * G;
  Jqq.noalias() += p_.stiffness * g.transpose() * g;
  Jqq.noalias() -= G.transpose() * TG;
  Jqv.noalias() += p_.damping * g.transpose() * g;
  if (p_.actuator_input >= 0) {
    const int xo = jac.x_offset;
    jac.J.block(nv, xo, nv, 1) -= p_.stiffness * g.transpose();
    // Rows of the actuator states: x0' - x1 = 0; x1' - e''(u, x0, x1) = 0.
    double du = 0, de = 0, ded = 0;
    actuator_acceleration(u[p_.actuator_input], x[0], x[1], &du, &de, &ded);
    jac.J(xo, xo + 1) -= 1.0;
    jac.J(xo + 1, xo) -= de;
    jac.J(xo + 1, xo + 1) -= ded;
  }
}

double Strut::potential_energy(const Model& model, const Data& data, const double* x) const {
  const double len = geometry(model, data).length;
  const double e = p_.actuator_input >= 0 ? x[0] : 0.0;
  const double s = len - free_length_ - e;
  return 0.5 * p_.stiffness * s * s - p_.preload * len;
}

// ---------------------------------------------------------------------------------------------
PointSpring::PointSpring(std::string name, Params p) : ForceElement(std::move(name)), p_(p) {
  p_.direction.normalize();
}

std::vector<std::string> PointSpring::quantity_names() const {
  return {"force", "compression", "displacement"};
}

void PointSpring::finalize(const Model& model) {
  check_point(model, p_.point, name());
  check_input(model, p_.road_input, name());
  if (!(p_.law.stiffness >= 0) || !(p_.law.damping >= 0))
    throw Error("spring '" + name() + "' has negative stiffness or damping");
  nominal_ = nominal_point_position(model, p_.point);
}

void PointSpring::evaluate(const Model& model, Data& data, const double*, const Eigen::VectorXd& u,
                           double*, double* values) const {
  const Point& P = model.points[p_.point];
  const Vec3 r = body_point_position(data, P.body, P.position);
  const double s = p_.direction.dot(r - nominal_);
  const double sd = p_.direction.dot(body_point_velocity(data, P.body, P.position));
  const double road = p_.road_input >= 0 ? u[p_.road_input] : 0.0;
  const double F = p_.law.force(road - s, -sd);
  add_to_body(data, P.body, point_force(r, F * p_.direction));
  values[0] = F;
  values[1] = road - s;
  values[2] = s;
}

void PointSpring::add_jacobian(const Model& model, const Data& data, const double*,
                               const Eigen::VectorXd& u, JacobianView& jac) const {
  const int nv = jac.nv;
  const Point& P = model.points[p_.point];
  const Vec3 r = body_point_position(data, P.body, P.position);
  const double road = p_.road_input >= 0 ? u[p_.road_input] : 0.0;
  // The rate matters only where lift-off can clamp the force.
  const double sd =
      p_.law.lift_off ? p_.direction.dot(body_point_velocity(data, P.body, P.position)) : 0.0;
  const auto [k, c] = p_.law.slopes(road - p_.direction.dot(r - nominal_), -sd);
  if (k == 0.0 && c == 0.0) return;
  auto& Jp = jac.scratch.J1;
  auto& g = jac.scratch.r1;
  point_jacobian(model, data, P.body, r, Jp);
  g.noalias() = p_.direction.transpose() * Jp;
  jac.J.block(nv, 0, nv, nv).noalias() += k * g.transpose() * g;
  jac.J.block(nv, nv, nv, nv).noalias() += c * g.transpose() * g;
}

double PointSpring::potential_energy(const Model& model, const Data& data, const double*) const {
  // The law's energy of the deflection road - s (the road counts as frozen).
  const double s = p_.direction.dot(point_position(model, data, p_.point) - nominal_);
  const double road =
      p_.road_input >= 0 && p_.road_input < data.u.size() ? data.u[p_.road_input] : 0.0;
  return p_.law.potential_energy(road - s);
}

// ---------------------------------------------------------------------------------------------
LineForce::LineForce(std::string name, Params p) : ForceElement(std::move(name)), p_(p) {
  p_.direction.normalize();
}

void LineForce::finalize(const Model& model) {
  check_point(model, p_.point, name());
  check_input(model, p_.input, name());
}

void LineForce::evaluate(const Model& model, Data& data, const double*, const Eigen::VectorXd& u,
                         double*, double* values) const {
  const Point& P = model.points[p_.point];
  const double mag = p_.constant + (p_.input >= 0 ? p_.gain * u[p_.input] : 0.0);
  const Vec3 dir =
      (p_.body_frame && P.body >= 0) ? Vec3(data.pose[P.body].R * p_.direction) : p_.direction;
  add_to_body(data, P.body, point_force(body_point_position(data, P.body, P.position), mag * dir));
  values[0] = mag;
}

// ---------------------------------------------------------------------------------------------
Moment::Moment(std::string name, Params p) : ForceElement(std::move(name)), p_(p) {
  p_.axis.normalize();
}

void Moment::finalize(const Model& model) {
  const int nb = static_cast<int>(model.bodies.size());
  if (p_.body1 < 0 || p_.body1 >= nb || p_.body2 >= nb)
    throw Error("moment '" + name() + "' refers to a missing body");
  check_input(model, p_.input, name());
}

void Moment::evaluate(const Model&, Data& data, const double*, const Eigen::VectorXd& u, double*,
                      double* values) const {
  const double mag = p_.constant + (p_.input >= 0 ? p_.gain * u[p_.input] : 0.0);
  const Vec3 axis = p_.body_frame ? Vec3(data.pose[p_.body1].R * p_.axis) : p_.axis;
  Vec6 m = Vec6::Zero();
  m.head<3>() = mag * axis;
  add_to_body(data, p_.body1, m);
  add_to_body(data, p_.body2, -m);
  values[0] = mag;
}

}  // namespace vsim::core
