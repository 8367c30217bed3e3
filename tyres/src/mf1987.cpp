// The 1987 Magic Formula (Bakker, Nyborg and Pacejka, SAE 870421), the thesis's App. E.3 set.
#include "vsim/tyres/mf1987.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vsim::tyres {
namespace {

// Load in kN, with the upper guard: beyond F* = -a2/(2 a1) the peak D = a1 F^2 + a2 F falls
// and turns negative at -a2/a1 (53.7 kN for the thesis set, ten times the static load), which
// is outside any fit; holding F at F* keeps the force finite and continuous in the load.
double load_kn(const Mf1987Coefficients& k, double fz) {
  const double f = fz / 1000.0;
  if (k.a1 < 0.0) return std::min(f, -k.a2 / (2.0 * k.a1));
  return f;
}

}  // namespace

double mf1987_fx(const Mf1987Coefficients& k, double fz, double kappa) {
  if (!(fz > 0.0)) return 0.0;  // unloaded (also catches NaN loads)
  const double f = load_kn(k, fz);
  const double d = (k.a1 * f + k.a2) * f;
  // B = (a3 F^2 + a4 F) / (C D e^(a5 F)) with the common factor F cancelled: finite at F -> 0,
  // so Fx = D sin(...) -> 0 continuously as the load vanishes.
  const double b = (k.a3 * f + k.a4) / (k.c * (k.a1 * f + k.a2) * std::exp(k.a5 * f));
  const double e = std::min(1.0, (k.a6 * f + k.a7) * f + k.a8);
  const double s = 100.0 * kappa;  // slip in percent
  const double phi = (1.0 - e) * s + (e / b) * std::atan(b * s);
  return d * std::sin(k.c * std::atan(b * phi));
}

double mf1987_slip_stiffness(const Mf1987Coefficients& k, double fz) {
  if (!(fz > 0.0)) return 0.0;
  const double f = load_kn(k, fz);
  return 100.0 * (k.a3 * f + k.a4) * f * std::exp(-k.a5 * f);  // BCD, N/% -> N per unit ratio
}

MagicFormula1987::MagicFormula1987(Mf1987Coefficients k, double relaxation_length)
    : k_(k), sigma_(relaxation_length) {
  if (!(k_.a2 > 0.0) || !(k_.a4 > 0.0) || !(k_.c > 0.0))
    throw std::invalid_argument("mf1987: expected a2 > 0, a4 > 0 and C > 0");
  if (!(sigma_ > 0.0) || !std::isfinite(sigma_))
    throw std::invalid_argument("mf1987: expected a positive relaxation length, found " +
                                std::to_string(sigma_));
}

TyreForces MagicFormula1987::forces(const SlipInput& in) const {
  return {mf1987_fx(k_, in.fz, in.kappa), 0.0, 0.0};
}

double MagicFormula1987::relaxation_length_x(double, double) const {
  return sigma_;
}
double MagicFormula1987::relaxation_length_y(double, double) const {
  return sigma_;
}

double MagicFormula1987::longitudinal_slip_stiffness(double fz, double) const {
  return mf1987_slip_stiffness(k_, fz);
}

double MagicFormula1987::cornering_stiffness(double, double) const {
  return 0.0;
}

}  // namespace vsim::tyres
