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
// Forces: fx forward (N), fy left (N), mz aligning moment about +z (N m).
//
// A TyreModel is the memoryless characteristic. The dynamics (slip relaxation, low-speed
// behaviour) and the coupling to the multibody model are the force elements' business.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace vsim::tyres {

struct SlipInput {
  double fz = 0.0;
  double kappa = 0.0;
  double alpha = 0.0;
  double gamma = 0.0;
  double vx = 0.0;
};

struct TyreForces {
  double fx = 0.0;
  double fy = 0.0;
  double mz = 0.0;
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

  /// Longitudinal and lateral relaxation lengths (m) at load fz, for slip-relaxation elements.
  /// Models that do not define them return the defaults documented in docs/tyres.md.
  virtual double relaxation_length_x(double fz) const = 0;
  virtual double relaxation_length_y(double fz) const = 0;

  /// Slopes at zero slip: dfx/dkappa (N) and dfy/dalpha (N/rad) at load fz.
  virtual double longitudinal_slip_stiffness(double fz) const = 0;
  virtual double cornering_stiffness(double fz) const = 0;
};

/// "mf1987" (the thesis's 1987 Bakker-Nyborg-Pacejka set, App. E.3) or a path to a .tir
/// property file (MF 5.2 / 6.1). Relative paths are taken as given (the caller resolves them
/// against the file that names the tyre). Throws std::runtime_error naming the file, the line
/// and what was expected.
std::unique_ptr<TyreModel> make_tyre(const std::string& name_or_path);

}  // namespace vsim::tyres
