// Tyre and wheel force elements that plug into core (docs/tyres.md, "Tyre elements"):
//   VerticalContact   - wheel radius, road height, and core's ContactLaw (linear, damped,
//   lift-off); SlipRelaxationTyre - VerticalContact plus the longitudinal force of a TyreModel at
//   the
//                       contact patch, with first-order slip relaxation (one state);
//   WheelTorque       - drive and brake torque between a wheel and a reaction body, gated by
//                       tables of the wheel's spin and forward speed (thesis tables TB, FB, dz).
// The rigid rolling disc (T3) and the rigid wheel (T4) are a VerticalContact (or a height
// constraint) plus core's no-slip speed constraint; the loader assembles them.
// ISO 8855 axes (x forward, y left, z up) and SI units throughout.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vsim/core/contact_law.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::tyres {

using core::Vec3;

/// Where a wheel touches the road: the wheel centre (origin of a point on the wheel body), the
/// unloaded radius and the road's up direction. The road surface is the plane through the
/// nominal contact point (nominal centre - radius * up), raised by the road input along up.
struct ContactGeometry {
  int centre_point = -1;    ///< model point at the wheel centre (on the wheel body)
  double radius = 0.0;      ///< unloaded radius (m), > 0
  Vec3 up = Vec3::UnitZ();  ///< world up direction of the road, unit
  int road_input = -1;      ///< input index of the road height (m, along up), -1: flat
};

/// The vertical law of every compliant tyre is core's one contact law (core/contact_law.hpp),
/// applied along up at the contact point (equivalently at the centre: the lever arm is along
/// up) with the deflection d = r - s of the centre displacement s = up.(p - p_nominal) below
/// the road height r. Tyres lift off by default (lift_off="true"); never a pull, also not
/// through the damper.
using core::ContactLaw;

/// Checks a road contact for its element's finalize (core::Error naming `element`).
void check_road_contact(const core::Model& model, const ContactGeometry& contact,
                        const ContactLaw& law, const std::string& element);
/// The deflection d = r - s of the contact at the configuration in `data`, with the road r
/// frozen at the inputs `data` holds.
double road_deflection(const core::Model& model, const core::Data& data,
                       const ContactGeometry& contact, const Vec3& nominal_centre);
/// The wheel centre's position at the nominal configuration.
Vec3 nominal_centre(const core::Model& model, const ContactGeometry& contact);

/// What every tyre on the road shares (VerticalContact, SlipRelaxationTyre): Params with the
/// contact geometry (`contact`) and core's contact law (`law`), the nominal centre, and what
/// follows from them alone: the spring's potential energy and the static preload.
template <class P>
class RoadContact : public core::ForceElement {
 public:
  using Params = P;
  RoadContact(std::string name, Params p) : ForceElement(std::move(name)), p_(std::move(p)) {}
  double potential_energy(const core::Model& model, const core::Data& data,
                          const double*) const override {
    return p_.law.potential_energy(road_deflection(model, data, p_.contact, nominal_));
  }
  bool set_static_preload(double f) override {
    p_.law.preload = f;
    return true;
  }
  const Params& params() const { return p_; }

 protected:
  /// The first step of finalize: checks the contact and the law, records the nominal centre.
  void finalize_contact(const core::Model& model) {
    check_road_contact(model, p_.contact, p_.law, name());
    nominal_ = nominal_centre(model, p_.contact);
  }
  Params p_;
  Vec3 nominal_ = Vec3::Zero();
};

struct VerticalContactParams {
  ContactGeometry contact;
  ContactLaw law{0.0, 0.0, 0.0, true};
};

/// A wheel's vertical contact with the road alone (the rigid rolling disc T3 adds core's no-slip
/// constraint): Fz of the contact law along up at the contact point.
class VerticalContact final : public RoadContact<VerticalContactParams> {
 public:
  using RoadContact::RoadContact;
  std::string_view type() const override { return "vertical_contact"; }
  /// Fz (N, up), deflection (m, positive compressed), road (m), centre_height (m, s).
  std::vector<std::string> quantity_names() const override;
  void finalize(const core::Model& model) override;
  void evaluate(const core::Model& model, core::Data& data, const double* x,
                const Eigen::VectorXd& u, double* xdot, double* values) const override;
  void add_jacobian(const core::Model& model, const core::Data& data, const double* x,
                    const Eigen::VectorXd& u, core::JacobianView& jac) const override;
};

struct SlipRelaxationParams {
  ContactGeometry contact;
  ContactLaw law{0.0, 0.0, 0.0, true};
  std::shared_ptr<const TyreModel> model;
  Vec3 axis = Vec3::UnitY();  ///< rolling axis in the wheel body's frame, unit
  /// World forward direction at the nominal configuration: finalize() flips `axis` so that
  /// axis x up points forward there (forward rolling is then a positive spin).
  Vec3 forward = Vec3::UnitX();
  double relaxation_length = 0.0;  ///< sigma (m); 0: the model's at the current load
  double low_speed = 1.0;          ///< v_low (m/s), > 0
  /// Lateral force too: a second state, the relaxed slip angle a, with
  /// sigma_y a' + |vx| a = V_sy (contact-point velocity along up x h, left), the same
  /// low-speed term, and Fy = model.fy(Fz, k_eff, a_eff) along up x h.
  bool lateral = false;
  double relaxation_length_y = 0.0;  ///< sigma_y (m); 0: the model's at the current load
  /// Input index of the change of inflation pressure dp (Pa), -1: none. The model is then
  /// evaluated at p = model.inflation_pressure() + u[pressure_input], which must stay
  /// positive and finite (an error naming the tyre otherwise); the model must have a
  /// pressure dependence (inflation_pressure() > 0).
  int pressure_input = -1;
  /// Also apply the model's moments at the contact point, in the W-axes: Mx about the
  /// heading h, My (rolling resistance) about the lateral axis up x h (the spin axis when
  /// the wheel is upright) and Mz about up, as a couple on the wheel, reaction on ground.
  bool moments = false;
};

/// Magic Formula tyre element (tyres.md T5, with slip relaxation instead of the thesis's FB gate):
/// the force element that applies a TyreModel (mf1987 or a .tir characteristic).
/// With rolling axis a (unit, wheel body frame; forward rolling is a positive spin about a),
/// heading h = unit(a x up), contact point c = centre - radius up:
///   vx    = h . v_centre                        (forward speed of the wheel centre)
///   V_sx  = h . v_c(material) = vx - r omega    (slip speed; omega is the ABSOLUTE spin,
///                                                thesis FLAG T-a, through the body's full
///                                                angular velocity)
///   sigma dk/dt + |vx| k = -V_sx                 (first-order relaxation, state k)
///   k_eff = k - w(vx) V_sx / v_low,  w = (1 + cos(pi |vx| / v_low)) / 2 for |vx| < v_low
///   Fx    = model.fx(Fz, k_eff)
/// At speed k -> (r omega - vx)/|vx|, the slip ratio. At standstill k = -(deflection)/sigma is a
/// longitudinal spring C/sigma and the low-speed term a damper C/v_low in parallel (C the slip
/// stiffness), so braking to rest ends at rest without oscillation and nothing divides by vx.
/// Fx acts along h at c, Fz along up at c, on the wheel; the reaction goes to ground.
class SlipRelaxationTyre final : public RoadContact<SlipRelaxationParams> {
 public:
  using RoadContact::RoadContact;
  std::string_view type() const override { return "magic_formula_tyre"; }
  int num_states() const override { return p_.lateral ? 2 : 1; }
  std::vector<std::string> state_names() const override;
  /// Fx, Fz, slip (state k), slip_speed (-V_sx = r omega - vx), vx, spin, deflection, Fy,
  /// slip_angle (state a; 0 without lateral), pressure (Pa, as given to the model, before its
  /// PRESMIN..PRESMAX clip; 0 for a model without pressure dependence), Mx, My, Mz (the model's
  /// moments; applied only with `moments`).
  std::vector<std::string> quantity_names() const override;
  void finalize(const core::Model& model) override;
  void evaluate(const core::Model& model, core::Data& data, const double* x,
                const Eigen::VectorXd& u, double* xdot, double* values) const override;
  void add_jacobian(const core::Model& model, const core::Data& data, const double* x,
                    const Eigen::VectorXd& u, core::JacobianView& jac) const override;
  /// The kinematics one evaluation needs (also used by the tests).
  struct Kinematics {
    Vec3 centre, contact, heading, lateral;
    double s = 0.0, s_rate = 0.0;  ///< centre displacement and rate along up
    double vx = 0.0, slip_speed = 0.0, spin = 0.0;
    double lateral_speed = 0.0;  ///< V_sy, contact-point velocity along `lateral` (left)
  };
  Kinematics kinematics(const core::Model& model, const core::Data& data) const;

 private:
  double sigma(double fz, double pressure) const;
  double sigma_y(double fz, double pressure) const;
  double low_speed_weight(double vx) const;
  // Pa, 0 without a pressure input; throws for a non-positive or non-finite one.
  double pressure(const core::Model& model, const Eigen::VectorXd& u) const;
};

/// Drive and brake torque on a wheel about its rolling axis a, with the reaction on another
/// body (the sprung mass for inboard brakes and drive, the arm or hub for outboard brakes):
///   T = D gD_spin(w) gD_speed(v) - |B| gB_spin(wB) gB_speed(v) z
/// D = drive_gain u[drive] (positive drives forward), B = brake_gain u[brake] (its sign is
/// ignored: a brake opposes the spin), w = a.(omega_wheel - omega_reaction) the spin relative
/// to the reaction body, wB = a.(omega_wheel - (1-f) omega_reaction - f omega_brake_reaction)
/// with f = outboard, v = forward.v_centre, g* piecewise-linear gate tables (1 when not given).
/// The brake is a Dahl friction law (P. R. Dahl, "Solid friction damping of mechanical
/// vibrations", AIAA J. 14, 1976) with one state z in [-1, 1]:
///   theta_b z' = wB - |wB| z,
/// so z -> sign(wB) while the brake slips (torque -|B| sign(wB), opposing the spin) and z is
/// held at rest: a braked wheel at rest holds up to |B| without creeping and without a switch
/// at zero spin; theta_b (brake_stick_angle) is the pad compliance, the wheel rotation over
/// which the brake torque builds up.
class WheelTorque final : public core::ForceElement {
 public:
  struct Params {
    int wheel_body = -1, reaction_body = -1;  ///< reaction -1: ground
    /// The brake's reaction is shared: (1 - outboard) on reaction_body, outboard on
    /// brake_reaction_body (the arm or hub of outboard brakes); the brake opposes the spin
    /// relative to that weighted reaction. outboard in [0, 1]; 0 when there is no brake body.
    int brake_reaction_body = -1;
    double outboard = 0.0;
    Vec3 axis = Vec3::UnitY();     ///< rolling axis in the wheel body's frame
    Vec3 forward = Vec3::UnitX();  ///< world direction of the gate speed v
    /// World up: finalize() flips `axis` so that axis x up is `forward` at the nominal
    /// configuration (positive torque drives forward, positive spin rolls forward).
    Vec3 up = Vec3::UnitZ();
    int drive_input = -1, brake_input = -1;
    double drive_gain = 1.0, brake_gain = 1.0;
    double brake_stick_angle = 1e-3;  ///< theta_b (rad), > 0
    core::PiecewiseLinear drive_spin_gate, drive_speed_gate, brake_spin_gate, brake_speed_gate;
    bool has_drive_spin = false, has_drive_speed = false, has_brake_spin = false,
         has_brake_speed = false;
  };
  WheelTorque(std::string name, Params p);
  std::string_view type() const override { return "wheel_torque"; }
  int num_states() const override { return p_.brake_input >= 0 ? 1 : 0; }
  std::vector<std::string> state_names() const override;
  /// torque (N m, about a on the wheel), drive, brake (both as applied, signed), spin (rad/s,
  /// relative to the reaction), speed (m/s), brake_state (z).
  std::vector<std::string> quantity_names() const override;
  void finalize(const core::Model& model) override;
  void evaluate(const core::Model& model, core::Data& data, const double* x,
                const Eigen::VectorXd& u, double* xdot, double* values) const override;
  void add_jacobian(const core::Model& model, const core::Data& data, const double* x,
                    const Eigen::VectorXd& u, core::JacobianView& jac) const override;
  const Params& params() const { return p_; }

 private:
  Params p_;
  struct Parts {
    Vec3 axis_world;
    double spin, brake_spin, speed, drive, brake_magnitude;
  };
  Parts parts(const core::Data& data, const Eigen::VectorXd& u) const;
};

}  // namespace vsim::tyres
