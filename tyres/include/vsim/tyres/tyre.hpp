// The steady-state tyre characteristic: contact forces from load and slip.
//
// Axes and signs are ISO 8855 / TYDEX W-axes at the contact point: x forward along the wheel
// heading, y left, z up. All quantities SI:
//   fz     vertical load (N, compression positive; fz <= 0 means the wheel is off the ground)
//   kappa  longitudinal slip ratio (-), (r_e omega - vx) / |vx|: positive when driving
//   alpha  slip angle (rad), atan(vy / |vx|) of the contact-point velocity: positive when the
//          contact point moves to the left; a positive alpha gives a negative (rightward) fy
//   gamma  inclination (camber) angle (rad), positive when the top of the wheel leans right
//   vx     forward speed of the wheel centre (m/s), used only by speed-dependent terms
//   pressure  inflation pressure (Pa); 0: the characteristic's own (option or INFLPRES)
// Forces: fx forward (N), fy left (N), mz aligning moment about +z (N m); mx overturning moment
// about +x and my rolling-resistance moment about +y (N m; Magic Formula .tir tyres only).
//
// A TyreModel is the memoryless characteristic. The dynamics (slip relaxation, low-speed
// behaviour) and the coupling to the multibody model are the force elements' business.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace vsim::tyres {

struct SlipInput {
  double fz = 0.0;
  double kappa = 0.0;
  double alpha = 0.0;
  double gamma = 0.0;
  double vx = 0.0;
  double pressure = 0.0;
};

struct TyreForces {
  double fx = 0.0;
  double fy = 0.0;
  double mz = 0.0;
  double mx = 0.0;
  double my = 0.0;
};

/// Options of a .tir characteristic (docs/tyres.md, "Options"); mf1987 accepts only the
/// defaults.
struct TyreOptions {
  /// "mf-tyre" (default): the equations of TNO MF-Tyre 5.2/6.1/6.2 as MFeval reproduces them;
  /// "book": the forms of Pacejka's book (3rd ed., 4.E1-4.E78), differences tabled in the docs.
  std::string equations = "mf-tyre";
  /// "tan" (alpha* = tan(alpha), gamma* = sin(gamma), the book's 4.E3/4.E4) or "plain"
  /// (alpha, gamma as given, what MF-Tyre does); empty: plain for "mf-tyre", and for "book"
  /// tan in MF 6.x and plain in MF 5.2.
  std::string alpha_star;
  /// Validity ranges of the file ([VERTICAL_FORCE_RANGE] ...): "clip" (default: inputs
  /// outside are evaluated at the limit, as MF-Tyre does), "warn" (clip and say so once) or
  /// "off" (evaluate as given).
  std::string limits = "clip";
  /// Inflation pressure (Pa); 0: the file's INFLPRES.
  double pressure = 0.0;
  /// Turn slip is not modelled: true is refused with a message.
  bool turn_slip = false;
};
class TyreModel {
 public:
  virtual ~TyreModel() = default;

  /// "mf1987", "mf52", "mf61" ...
  virtual std::string_view type() const = 0;
  /// Where the characteristic came from: "built-in mf1987" or the .tir file's path.
  virtual const std::string& source() const = 0;

  /// Forces for the given load and slip. Zero for fz <= 0; finite and continuous everywhere.
  virtual TyreForces forces(const SlipInput& in) const = 0;

  /// Unloaded radius (m) if the characteristic defines one (.tir UNLOADED_RADIUS), else 0.
  virtual double unloaded_radius() const { return 0.0; }

  /// The inflation pressure (Pa) evaluated when SlipInput::pressure is 0: the option, else the
  /// file's INFLPRES, else NOMPRES. 0 when the characteristic has no pressure dependence
  /// (mf1987, a .tir file without NOMPRES): then SlipInput::pressure is not used.
  virtual double inflation_pressure() const { return 0.0; }

  /// Longitudinal and lateral relaxation lengths (m) at load fz, for slip-relaxation elements,
  /// at the inflation pressure `pressure` (Pa; 0: the characteristic's own).
  /// Models that do not define them return the defaults documented in docs/tyres.md.
  virtual double relaxation_length_x(double fz, double pressure = 0.0) const = 0;
  virtual double relaxation_length_y(double fz, double pressure = 0.0) const = 0;

  /// Slopes at zero slip: dfx/dkappa (N) and dfy/dalpha (N/rad) at load fz and inflation
  /// pressure `pressure` (Pa; 0: the characteristic's own).
  virtual double longitudinal_slip_stiffness(double fz, double pressure = 0.0) const = 0;
  virtual double cornering_stiffness(double fz, double pressure = 0.0) const = 0;

  /// What loading the characteristic found worth telling (e.g. the .tir keys it accepted but
  /// does not model), one message per entry, "FILE: warning: ..."; printed once by the caller.
  virtual std::vector<std::string> warnings() const { return {}; }
};

/// "mf1987" (the thesis's 1987 Bakker-Nyborg-Pacejka set, App. E.3) or a path to a .tir
/// property file (MF 5.2 / PAC2002 / 6.1 / 6.2). Relative paths are taken as given (the caller
/// resolves them against the file that names the tyre). Throws std::runtime_error naming the file,
/// the line and what was expected (a .tir file's problems all at once, one line each). `options`
/// are those of a .tir characteristic; "mf1987" refuses any but the defaults.
std::unique_ptr<TyreModel> make_tyre(const std::string& name_or_path,
                                     const TyreOptions& options = {});

}  // namespace vsim::tyres
