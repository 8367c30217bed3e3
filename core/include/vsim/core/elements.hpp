// The basic force elements of core. Tyre models live in tyres/, controllers in controllers/.
#pragma once

#include <limits>

#include "vsim/core/contact_law.hpp"
#include "vsim/core/element.hpp"

namespace vsim::core {

/// Spring-damper strut between two points, optionally with a Sharp length actuator in series
/// with the spring (thesis Ch. 5, eqs. 5.1-5.2). With length x, nominal length x_n, free length
/// x0, rate v = dx/dt and actuator extension e, the force magnitude is (positive pushes the
/// points apart, like AutoSim's add-strut):
///   f = preload - k (x - x0 - e) - c v + f_cmd.
/// The actuator extension follows its command u through gamma(s) = wn^2/(s^2 + 2 delta wn s + wn^2),
/// as two states (e, e'). A positive u lengthens the actuator (thesis sign; AutoSim's E = -e).
/// Optional limits, as smooth saturations (tanh, so the residual stays differentiable for
/// IDA's Newton iteration), exact linear behaviour for small signals:
///   stroke S:     the command is u_s = S tanh(u/S) (|e| stays near S at most; an overshoot of
///                 the second-order response can pass it slightly);
///   rate limit R: e'' = 2 delta wn (R tanh(r/R) - e'), r = wn (u_s - e)/(2 delta), the rate
///                 demand of the linear law e'' = wn^2 (u_s - e) - 2 delta wn e', so |e'| <= R.
/// The passive strut is the strut without an actuator (or with u = 0).
class Strut final : public ForceElement {
 public:
  struct Params {
    int point1 = -1, point2 = -1;
    double stiffness = 0.0, damping = 0.0;
    double free_length = std::numeric_limits<double>::quiet_NaN();  ///< NaN: nominal length
    double preload = 0.0;
    int actuator_input = -1;  ///< input index of the actuator command (m), -1: no actuator
    double wn = 100.0, delta = 0.7071;
    double stroke = std::numeric_limits<double>::infinity();      ///< m, > 0
    double rate_limit = std::numeric_limits<double>::infinity();  ///< m/s, > 0
    int force_input = -1;     ///< optional extra force command (N, pushing apart)
  };
  Strut(std::string name, Params p);
  std::string_view type() const override { return "strut"; }
  int num_states() const override { return p_.actuator_input >= 0 ? 2 : 0; }
  std::vector<std::string> state_names() const override;
  std::vector<std::string> quantity_names() const override;
  /// At rest the actuator extension equals its command.
  void rest_states(const Eigen::VectorXd& u, double* x) const override;
  void finalize(const Model& model) override;
  void evaluate(const Model& model, Data& data, const double* x, const Eigen::VectorXd& u,
                double* xdot, double* values) const override;
  void add_jacobian(const Model& model, const Data& data, const double* x,
                    const Eigen::VectorXd& u, JacobianView& jac) const override;
  double potential_energy(const Model& model, const Data& data, const double* x) const override;
  const Params& params() const { return p_; }
  double nominal_length() const { return nominal_length_; }
  /// Changes the preload (used by preload_to_nominal before a model is used).
  void set_preload(double f) { p_.preload = f; }
  bool set_static_preload(double f) override {
    set_preload(f);
    return true;
  }
  /// e'' of the actuator for command u and states (e, e'), with the limits; the partial
  /// derivatives into d_u, d_e, d_ed when not null.
  double actuator_acceleration(double u, double e, double ed, double* d_u, double* d_e,
                               double* d_ed) const;

  /// End points, length and unit direction (point1 -> point2) for the kinematics in `data`.
  struct Geometry {
    Vec3 r1, r2;
    double length;
    Vec3 n;
  };
  Geometry geometry(const Model& model, const Data& data) const;

 private:
  Params p_;
  double nominal_length_ = 0.0, free_length_ = 0.0;
};

/// Linear spring-damper between a body point and a ground point that moves along a world
/// direction d (a road or a base input): with s = d.(p - p_nominal), road input r and the
/// deflection r - s, the force along d at the point is the ContactLaw's (contact_law.hpp):
///   F = preload + k (r - s) - c ds/dt,
/// and with lift_off no force at all while preload + k (r - s) <= 0 (the tyres' law). The
/// linear thesis tyres are this element without lift-off (they can pull).
class PointSpring final : public ForceElement {
 public:
  struct Params {
    int point = -1;
    Vec3 direction = Vec3::UnitZ();
    ContactLaw law;  ///< stiffness, damping, preload, lift_off (default: no lift-off)
    int road_input = -1;
  };
  PointSpring(std::string name, Params p);
  std::string_view type() const override { return "point_spring"; }
  std::vector<std::string> quantity_names() const override;
  void finalize(const Model& model) override;
  void evaluate(const Model& model, Data& data, const double* x, const Eigen::VectorXd& u,
                double* xdot, double* values) const override;
  void add_jacobian(const Model& model, const Data& data, const double* x,
                    const Eigen::VectorXd& u, JacobianView& jac) const override;
  double potential_energy(const Model& model, const Data& data, const double* x) const override;
  const Params& params() const { return p_; }
  void set_preload(double f) { p_.law.preload = f; }
  bool set_static_preload(double f) override {
    set_preload(f);
    return true;
  }

 private:
  Params p_;
  Vec3 nominal_ = Vec3::Zero();
};

/// A force of magnitude gain*u[input] + constant along a direction at a point; the reaction
/// goes to ground (AutoSim add-line-force). The direction is fixed in the world or in the body.
class LineForce final : public ForceElement {
 public:
  struct Params {
    int point = -1;
    Vec3 direction = Vec3::UnitZ();
    bool body_frame = false;
    int input = -1;
    double gain = 1.0, constant = 0.0;
  };
  LineForce(std::string name, Params p);
  std::string_view type() const override { return "line_force"; }
  std::vector<std::string> quantity_names() const override { return {"force"}; }
  void finalize(const Model& model) override;
  void evaluate(const Model& model, Data& data, const double* x, const Eigen::VectorXd& u,
                double* xdot, double* values) const override;
  void add_jacobian(const Model&, const Data&, const double*, const Eigen::VectorXd&,
                    JacobianView&) const override {}

 private:
  Params p_;
};

/// A moment of magnitude gain*u[input] + constant about an axis on body1, and the opposite
/// moment on body2 (ground when -1) (AutoSim add-moment).
class Moment final : public ForceElement {
 public:
  struct Params {
    int body1 = -1, body2 = -1;
    Vec3 axis = Vec3::UnitZ();
    bool body_frame = false;  ///< axis fixed in body1 instead of the world
    int input = -1;
    double gain = 1.0, constant = 0.0;
  };
  Moment(std::string name, Params p);
  std::string_view type() const override { return "moment"; }
  std::vector<std::string> quantity_names() const override { return {"moment"}; }
  void finalize(const Model& model) override;
  void evaluate(const Model& model, Data& data, const double* x, const Eigen::VectorXd& u,
                double* xdot, double* values) const override;
  void add_jacobian(const Model&, const Data&, const double*, const Eigen::VectorXd&,
                    JacobianView&) const override {}

 private:
  Params p_;
};

}  // namespace vsim::core
