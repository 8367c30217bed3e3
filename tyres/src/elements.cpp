#include "vsim/tyres/elements.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/data.hpp"

namespace vsim::tyres {
namespace {

using core::Data;
using core::Error;
using core::Model;
using core::Vec6;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

using core::add_to_body;
using core::point_force;

Vec3 body_angular_velocity(const Data& data, int body) {
  if (body < 0) return Vec3::Zero();
  return data.pose[body].R * data.v[body].head<3>();
}

// Row w with w v = axis . omega_body (world angular velocity of `body` along a world axis).
void add_angular_row(const Model& model, const Data& data, int body, const Vec3& axis, double sign,
                     Eigen::RowVectorXd& w) {
  if (body < 0) return;
  for (int dof : model.support(body)) w[dof] += sign * axis.dot(data.S_world[dof].head<3>());
}

}  // namespace

// ---------------------------------------------------------------------------------------------
void check_road_contact(const Model& m, const ContactGeometry& c, const ContactLaw& l,
                        const std::string& elem) {
  if (c.centre_point < 0 || c.centre_point >= static_cast<int>(m.points.size()))
    throw Error("tyre '" + elem + "' refers to a missing wheel-centre point");
  if (m.points[c.centre_point].body < 0)
    throw Error("tyre '" + elem + "': the wheel centre must be on a moving link");
  if (c.road_input >= static_cast<int>(m.inputs.size()))
    throw Error("tyre '" + elem + "' refers to a missing road input");
  if (!(c.radius > 0)) throw Error("tyre '" + elem + "': the radius must be positive");
  if (std::fabs(c.up.norm() - 1.0) > 1e-9)
    throw Error("tyre '" + elem + "': up must be a unit vector");
  if (!(l.stiffness >= 0) || !(l.damping >= 0))
    throw Error("tyre '" + elem + "' has negative vertical stiffness or damping");
}

double road_deflection(const Model& model, const Data& data, const ContactGeometry& c,
                       const Vec3& nominal) {
  const double s = c.up.dot(core::point_position(model, data, c.centre_point) - nominal);
  const double road =
      c.road_input >= 0 && c.road_input < data.u.size() ? data.u[c.road_input] : 0.0;
  return road - s;
}

Vec3 nominal_centre(const Model& model, const ContactGeometry& c) {
  return core::nominal_point_position(model, c.centre_point);
}

// ---------------------------------------------------------------------------------------------

std::vector<std::string> VerticalContact::quantity_names() const {
  return {"Fz", "deflection", "road", "centre_height"};
}

void VerticalContact::finalize(const Model& model) {
  finalize_contact(model);
}

void VerticalContact::evaluate(const Model& model, Data& data, const double*,
                               const Eigen::VectorXd& u, double*, double* values) const {
  const auto& c = p_.contact;
  const core::Point& P = model.points[c.centre_point];
  const Vec3 r = core::body_point_position(data, P.body, P.position);
  const double s = c.up.dot(r - nominal_);
  const double s_rate = c.up.dot(core::body_point_velocity(data, P.body, P.position));
  const double road = c.road_input >= 0 ? u[c.road_input] : 0.0;
  const double Fz = p_.law.force(road - s, -s_rate);
  add_to_body(data, P.body, point_force(r - c.radius * c.up, Fz * c.up));
  values[0] = Fz;
  values[1] = road - s;
  values[2] = road;
  values[3] = s;
}

void VerticalContact::add_jacobian(const Model& model, const Data& data, const double*,
                                   const Eigen::VectorXd& u, core::JacobianView& jac) const {
  // Q = g^T Fz with g = up^T J_centre; dFz/dq = -kt g, dFz/dv = -ct g (lever-arm terms dropped).
  const auto& c = p_.contact;
  const int nv = jac.nv;
  const core::Point& P = model.points[c.centre_point];
  const Vec3 r = core::body_point_position(data, P.body, P.position);
  const double s = c.up.dot(r - nominal_);
  const double s_rate = c.up.dot(core::body_point_velocity(data, P.body, P.position));
  const double road = c.road_input >= 0 ? u[c.road_input] : 0.0;
  const auto [kz, cz] = p_.law.slopes(road - s, -s_rate);
  if (kz == 0.0 && cz == 0.0) return;
  auto& J = jac.scratch.J1;
  auto& g = jac.scratch.r1;
  core::point_jacobian(model, data, P.body, r, J);
  g.noalias() = c.up.transpose() * J;
  jac.J.block(nv, 0, nv, nv).noalias() += kz * g.transpose() * g;
  jac.J.block(nv, nv, nv, nv).noalias() += cz * g.transpose() * g;
}

// ---------------------------------------------------------------------------------------------
std::vector<std::string> SlipRelaxationTyre::quantity_names() const {
  return {"Fx", "Fz",         "slip",     "slip_speed", "vx", "spin", "deflection",
          "Fy", "slip_angle", "pressure", "Mx",         "My", "Mz"};
}

std::vector<std::string> SlipRelaxationTyre::state_names() const {
  if (p_.lateral) return {name() + ".kappa", name() + ".alpha"};
  return {name() + ".kappa"};
}

void SlipRelaxationTyre::finalize(const Model& model) {
  finalize_contact(model);
  if (!p_.model) throw Error("tyre '" + name() + "' has no tyre characteristic");
  if (!(p_.low_speed > 0)) throw Error("tyre '" + name() + "': low_speed must be positive");
  if (!(p_.relaxation_length >= 0) || !(p_.relaxation_length_y >= 0))
    throw Error("tyre '" + name() + "': the relaxation length must not be negative");
  if (p_.pressure_input >= static_cast<int>(model.inputs.size()))
    throw Error("tyre '" + name() + "' refers to a missing pressure input");
  if (p_.pressure_input >= 0 && !(p_.model->inflation_pressure() > 0))
    throw Error("tyre '" + name() + "': its characteristic (" + p_.model->source() +
                ") has no inflation pressure dependence (a .tir file with NOMPRES has)");
  const int b = model.points[p_.contact.centre_point].body;
  // Nominal heading: the rolling axis must not be vertical.
  Data d(model);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv());
  core::forward_kinematics(model, d, z, z);
  p_.axis.normalize();
  p_.forward.normalize();
  const double side = (d.pose[b].R * p_.axis).dot(p_.contact.up.cross(p_.forward));
  if (std::fabs(side) < 0.5)
    throw Error("tyre '" + name() +
                "': the wheel's spin axis is not lateral (perpendicular to "
                "forward and up) at the nominal configuration");
  if (side < 0) p_.axis = -p_.axis;
}

SlipRelaxationTyre::Kinematics SlipRelaxationTyre::kinematics(const Model& model,
                                                              const Data& data) const {
  const auto& c = p_.contact;
  const core::Point& P = model.points[c.centre_point];
  const int b = P.body;
  Kinematics k;
  const Vec3 axle = data.pose[b].R * p_.axis;
  k.heading = axle.cross(c.up).normalized();
  k.lateral = c.up.cross(k.heading);
  k.centre = core::body_point_position(data, b, P.position);
  k.contact = k.centre - c.radius * c.up;
  const Vec3 v_centre = core::body_point_velocity(data, b, P.position);
  const Vec3 w = body_angular_velocity(data, b);
  const Vec3 v_contact = v_centre + w.cross(k.contact - k.centre);  // material point of the wheel
  k.s = c.up.dot(k.centre - nominal_);
  k.s_rate = c.up.dot(v_centre);
  k.vx = k.heading.dot(v_centre);
  k.slip_speed = -k.heading.dot(v_contact);  // r omega - vx
  k.lateral_speed = k.lateral.dot(v_contact);
  k.spin = axle.dot(w);
  return k;
}

double SlipRelaxationTyre::sigma(double fz, double pressure) const {
  if (p_.relaxation_length > 0) return p_.relaxation_length;
  // The model's relaxation length at the current load, with the load floored so that an
  // unloaded (lifted) tyre keeps a finite, positive relaxation length.
  return std::max(p_.model->relaxation_length_x(std::max(fz, 500.0), pressure), 1e-3);
}

double SlipRelaxationTyre::sigma_y(double fz, double pressure) const {
  if (p_.relaxation_length_y > 0) return p_.relaxation_length_y;
  return std::max(p_.model->relaxation_length_y(std::max(fz, 500.0), pressure), 1e-3);
}

double SlipRelaxationTyre::low_speed_weight(double vx) const {
  const double a = std::fabs(vx) / p_.low_speed;
  return a < 1.0 ? 0.5 * (1.0 + std::cos(std::numbers::pi * a)) : 0.0;
}

double SlipRelaxationTyre::pressure(const Model& model, const Eigen::VectorXd& u) const {
  if (p_.pressure_input < 0) return 0.0;  // the characteristic's own
  const double base = p_.model->inflation_pressure();
  const double dp = u[p_.pressure_input];
  const double p = base + dp;
  if (!(p > 0) || !std::isfinite(p)) {
    std::ostringstream os;
    os << "tyre '" << name() << "': inflation pressure " << p << " Pa (" << base << " Pa + input '"
       << model.inputs[static_cast<std::size_t>(p_.pressure_input)].name << "' = " << dp
       << " Pa): expected a positive, finite pressure";
    throw Error(os.str());
  }
  return p;
}

void SlipRelaxationTyre::evaluate(const Model& model, Data& data, const double* x,
                                  const Eigen::VectorXd& u, double* xdot, double* values) const {
  const auto& c = p_.contact;
  const Kinematics k = kinematics(model, data);
  const double road = c.road_input >= 0 ? u[c.road_input] : 0.0;
  const double d = road - k.s;
  const double Fz = p_.law.force(d, -k.s_rate);
  const double p = pressure(model, u);
  const double kappa = x[0];
  xdot[0] = (k.slip_speed - std::fabs(k.vx) * kappa) / sigma(Fz, p);
  const double wl = low_speed_weight(k.vx);
  const double kappa_eff = kappa + wl * k.slip_speed / p_.low_speed;
  double alpha = 0.0, alpha_eff = 0.0;
  if (p_.lateral) {
    alpha = x[1];
    xdot[1] = (k.lateral_speed - std::fabs(k.vx) * alpha) / sigma_y(Fz, p);
    alpha_eff = alpha + wl * k.lateral_speed / p_.low_speed;
  }
  TyreForces f;
  if (Fz > 0) f = p_.model->forces({Fz, kappa_eff, alpha_eff, 0.0, k.vx, p});
  const double Fx = f.fx, Fy = p_.lateral ? f.fy : 0.0;
  const int b = model.points[c.centre_point].body;
  add_to_body(data, b, point_force(k.contact, Fx * k.heading + Fy * k.lateral + Fz * c.up));
  if (p_.moments) {  // a couple: the same about any point
    Vec6 m = Vec6::Zero();
    m.head<3>() = f.mx * k.heading + f.my * k.lateral + f.mz * c.up;
    add_to_body(data, b, m);
  }
  values[0] = Fx;
  values[1] = Fz;
  values[2] = kappa;
  values[3] = k.slip_speed;
  values[4] = k.vx;
  values[5] = k.spin;
  values[6] = d;
  values[7] = Fy;
  values[8] = alpha;
  values[9] = p > 0 ? p : p_.model->inflation_pressure();
  values[10] = f.mx;
  values[11] = f.my;
  values[12] = f.mz;
}

void SlipRelaxationTyre::add_jacobian(const Model& model, const Data& data, const double* x,
                                      const Eigen::VectorXd& u, core::JacobianView& jac) const {
  // Rows: a = h^T J_contact (slip speed -a v), b = h^T J_centre (vx = b v), g = up^T J_centre.
  // Q = a^T Fx + g^T Fz. Kept: dFx/dkappa_eff (C1), dFx/dFz (C2), the vertical law's slopes and
  // the relaxation equation's dependence on v and kappa; dropped: lever-arm and heading terms
  // and the moments' slopes (with `moments`; My is about 1 % of r Fz, Mx and Mz a few to ten
  // per cent of r Fy: an approximate Newton matrix only costs iterations).
  const auto& c = p_.contact;
  const int nv = jac.nv, xo = jac.x_offset;
  const Kinematics k = kinematics(model, data);
  const int b = model.points[c.centre_point].body;
  const double road = c.road_input >= 0 ? u[c.road_input] : 0.0;
  const double d = road - k.s;
  const double Fz = p_.law.force(d, -k.s_rate);
  const auto [kz, cz] = p_.law.slopes(d, -k.s_rate);
  const double p = pressure(model, u);
  auto& Jc = jac.scratch.J1;
  auto& Jr = jac.scratch.J2;
  auto& a = jac.scratch.r1;
  auto& bx = jac.scratch.r2;
  auto& g = jac.scratch.r3;
  auto& row = jac.scratch.r4;
  core::point_jacobian(model, data, b, k.contact, Jc);
  core::point_jacobian(model, data, b, k.centre, Jr);
  a.noalias() = k.heading.transpose() * Jc;
  bx.noalias() = k.heading.transpose() * Jr;
  g.noalias() = c.up.transpose() * Jr;
  const double kappa = x[0];
  const double w = low_speed_weight(k.vx);
  const double kappa_eff = kappa + w * k.slip_speed / p_.low_speed;
  double C1 = 0.0, C2 = 0.0;
  if (Fz > 0) {
    const double e = 1e-6;
    auto fx = [&](double fz, double kap) {
      return p_.model->forces({fz, kap, 0.0, 0.0, k.vx, p}).fx;
    };
    C1 = (fx(Fz, kappa_eff + e) - fx(Fz, kappa_eff - e)) / (2 * e);
    const double dz = 1e-4 * std::max(Fz, 1.0);
    C2 = (fx(Fz + dz, kappa_eff) - fx(std::max(Fz - dz, 0.0), kappa_eff)) /
         (Fz + dz - std::max(Fz - dz, 0.0));
  }
  auto Jqq = jac.J.block(nv, 0, nv, nv);
  auto Jqv = jac.J.block(nv, nv, nv, nv);
  // Fx = F(kappa + w (-a v)/v_low, Fz(q, v)):  dFx/dv = -C1 w/v_low a - C2 cz g, dFx/dq = -C2 kz g.
  row = C1 * w / p_.low_speed * a + C2 * cz * g;
  Jqv.noalias() += a.transpose() * row;
  Jqv.noalias() += cz * g.transpose() * g;
  Jqq.noalias() += (C2 * kz) * a.transpose() * g;
  Jqq.noalias() += kz * g.transpose() * g;
  jac.J.block(nv, xo, nv, 1) -= C1 * a.transpose();
  // State row: kappa' = (-a v - |vx| kappa) / sigma.
  const double sg = sigma(Fz, p);
  const double sgn = k.vx > 0 ? 1.0 : (k.vx < 0 ? -1.0 : 0.0);
  jac.J.block(xo, nv, 1, nv) += (a + sgn * kappa * bx) / sg;  // (lazy: no temporary)
  jac.J(xo, xo) += std::fabs(k.vx) / sg;
  if (!p_.lateral) return;
  // Lateral: Fy = F(alpha + w V_sy/v_low), V_sy = ay v; state alpha' = (ay v - |vx| alpha)/sigma_y.
  const double alpha = x[1];
  auto& ay = jac.scratch.r4;  // row is free again
  ay.noalias() = k.lateral.transpose() * Jc;
  const double alpha_eff = alpha + w * k.lateral_speed / p_.low_speed;
  double Cy = 0.0;
  if (Fz > 0) {
    const double e = 1e-6;
    auto fy = [&](double al) { return p_.model->forces({Fz, kappa_eff, al, 0.0, k.vx, p}).fy; };
    Cy = (fy(alpha_eff + e) - fy(alpha_eff - e)) / (2 * e);
  }
  Jqv.noalias() -= (Cy * w / p_.low_speed) * ay.transpose() * ay;
  jac.J.block(nv, xo + 1, nv, 1) -= Cy * ay.transpose();
  const double sy = sigma_y(Fz, p);
  jac.J.block(xo + 1, nv, 1, nv) -= (ay - sgn * alpha * bx) / sy;
  jac.J(xo + 1, xo + 1) += std::fabs(k.vx) / sy;
}

// ---------------------------------------------------------------------------------------------
WheelTorque::WheelTorque(std::string name, Params p)
    : ForceElement(std::move(name)), p_(std::move(p)) {
  p_.axis.normalize();
  p_.forward.normalize();
}

std::vector<std::string> WheelTorque::quantity_names() const {
  return {"torque", "drive", "brake", "spin", "speed", "brake_state"};
}

std::vector<std::string> WheelTorque::state_names() const {
  if (p_.brake_input < 0) return {};
  return {name() + ".brake_z"};
}

void WheelTorque::finalize(const Model& model) {
  const int nb = static_cast<int>(model.bodies.size());
  if (p_.wheel_body < 0 || p_.wheel_body >= nb || p_.reaction_body >= nb)
    throw Error("wheel torque '" + name() + "' refers to a missing body");
  if (p_.reaction_body == p_.wheel_body ||
      (p_.outboard > 0 && p_.brake_reaction_body == p_.wheel_body))
    throw Error("wheel torque '" + name() + "': the reaction body must differ from the wheel");
  if (p_.brake_reaction_body >= nb)
    throw Error("wheel torque '" + name() + "' refers to a missing brake reaction body");
  if (!(p_.outboard >= 0 && p_.outboard <= 1))
    throw Error("wheel torque '" + name() + "': outboard must be in [0, 1]");
  const int ni = static_cast<int>(model.inputs.size());
  if (p_.drive_input >= ni || p_.brake_input >= ni)
    throw Error("wheel torque '" + name() + "' refers to a missing input");
  if (!(p_.brake_stick_angle > 0))
    throw Error("wheel torque '" + name() + "': the brake stick angle must be positive");
  Data d(model);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv());
  core::forward_kinematics(model, d, z, z);
  const double side = (d.pose[p_.wheel_body].R * p_.axis).dot(p_.up.normalized().cross(p_.forward));
  if (std::fabs(side) < 0.5)
    throw Error("wheel torque '" + name() +
                "': the wheel's spin axis is not lateral "
                "(perpendicular to forward and up) at the nominal configuration");
  if (side < 0) p_.axis = -p_.axis;
}

WheelTorque::Parts WheelTorque::parts(const Data& data, const Eigen::VectorXd& u) const {
  Parts pt;
  pt.axis_world = data.pose[p_.wheel_body].R * p_.axis;
  pt.spin = pt.axis_world.dot(body_angular_velocity(data, p_.wheel_body) -
                              body_angular_velocity(data, p_.reaction_body));
  const double f = p_.outboard;
  pt.brake_spin = pt.axis_world.dot(body_angular_velocity(data, p_.wheel_body) -
                                    (1 - f) * body_angular_velocity(data, p_.reaction_body) -
                                    f * body_angular_velocity(data, p_.brake_reaction_body));
  pt.speed = p_.forward.dot(core::body_point_velocity(data, p_.wheel_body, Vec3::Zero()));
  pt.drive = 0.0;
  if (p_.drive_input >= 0) {
    pt.drive = p_.drive_gain * u[p_.drive_input];
    if (p_.has_drive_spin) pt.drive *= p_.drive_spin_gate.value(pt.spin);
    if (p_.has_drive_speed) pt.drive *= p_.drive_speed_gate.value(pt.speed);
  }
  pt.brake_magnitude = 0.0;
  if (p_.brake_input >= 0) {
    double B = std::fabs(p_.brake_gain * u[p_.brake_input]);
    if (p_.has_brake_spin) B *= p_.brake_spin_gate.value(pt.brake_spin);
    if (p_.has_brake_speed) B *= p_.brake_speed_gate.value(pt.speed);
    pt.brake_magnitude = B;
  }
  return pt;
}

void WheelTorque::evaluate(const Model&, Data& data, const double* x, const Eigen::VectorXd& u,
                           double* xdot, double* values) const {
  const Parts pt = parts(data, u);
  double brake = 0.0, z = 0.0;
  if (p_.brake_input >= 0) {
    z = x[0];
    xdot[0] = (pt.brake_spin - std::fabs(pt.brake_spin) * z) / p_.brake_stick_angle;
    brake = -pt.brake_magnitude * z;
  }
  const double T = pt.drive + brake;
  Vec6 m = Vec6::Zero();
  m.head<3>() = pt.axis_world;
  const double f = p_.outboard;
  add_to_body(data, p_.wheel_body, T * m);
  add_to_body(data, p_.reaction_body, -(pt.drive + (1 - f) * brake) * m);
  if (f > 0) add_to_body(data, p_.brake_reaction_body, -(f * brake) * m);
  values[0] = T;
  values[1] = pt.drive;
  values[2] = brake;
  values[3] = pt.spin;
  values[4] = pt.speed;
  values[5] = z;
}

void WheelTorque::add_jacobian(const Model& model, const Data& data, const double* x,
                               const Eigen::VectorXd& u, core::JacobianView& jac) const {
  // Brake part of Q = w^T (-|B| z) with w v = wB; state row z' = (w v - |w v| z) / theta_b.
  if (p_.brake_input < 0) return;
  const Parts pt = parts(data, u);
  const int nv = jac.nv, xo = jac.x_offset;
  auto& w = jac.scratch.r1;
  w.setZero();
  add_angular_row(model, data, p_.wheel_body, pt.axis_world, 1.0, w);
  add_angular_row(model, data, p_.reaction_body, pt.axis_world, -(1 - p_.outboard), w);
  if (p_.outboard > 0)
    add_angular_row(model, data, p_.brake_reaction_body, pt.axis_world, -p_.outboard, w);
  const double z = x[0], th = p_.brake_stick_angle;
  jac.J.block(nv, xo, nv, 1) += pt.brake_magnitude * w.transpose();
  const double sgn = pt.brake_spin > 0 ? 1.0 : (pt.brake_spin < 0 ? -1.0 : 0.0);
  jac.J.block(xo, nv, 1, nv) -= (1.0 - sgn * z) / th * w;
  jac.J(xo, xo) += std::fabs(pt.brake_spin) / th;
}

}  // namespace vsim::tyres
