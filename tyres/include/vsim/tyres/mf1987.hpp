// The 1987 Magic Formula of Bakker, Nyborg and Pacejka as used in the thesis (App. E.3):
// longitudinal force only, coefficients a1..a8 with C = 1.65, load in kN and slip in percent
// inside the formula (spec tyres.md §5.1). The TyreModel interface is SI (N, slip ratio).
#pragma once

#include <string>

#include "vsim/tyres/tyre.hpp"

namespace vsim::tyres {

/// The coefficient set of the 1987 formula. The defaults are the thesis's values "as coded".
struct Mf1987Coefficients {
  double a1 = -21.3, a2 = 1144.0;              // D = a1 F^2 + a2 F (N), F in kN
  double a3 = 49.6, a4 = 226.0, a5 = 0.069;    // BCD = (a3 F^2 + a4 F) exp(-a5 F) (N per %)
  double a6 = -0.006, a7 = 0.056, a8 = 0.486;  // E = a6 F^2 + a7 F + a8
  double c = 1.65;                             // shape factor C
};

/// The longitudinal force (N) of the 1987 formula at load fz (N) and slip ratio kappa.
/// Guards (docs/tyres.md): 0 for fz <= 0; B is evaluated in the form with F cancelled, so the
/// force goes continuously to 0 as fz -> 0+; loads above the one of the largest D,
/// F* = -a2/(2 a1), are held at F*; E is limited to <= 1.
double mf1987_fx(const Mf1987Coefficients& k, double fz, double kappa);

/// dFx/dkappa at kappa = 0 (N per unit slip ratio): 100 * BCD with the guards above.
double mf1987_slip_stiffness(const Mf1987Coefficients& k, double fz);

/// The thesis's 1987 formula as a TyreModel: fx from kappa, fy = mz = 0 (the thesis has no
/// lateral force), constant relaxation lengths (docs/decisions.md).
class MagicFormula1987 final : public TyreModel {
 public:
  /// Relaxation length used for both directions when not given (m).
  static constexpr double kDefaultRelaxationLength = 0.3;

  explicit MagicFormula1987(Mf1987Coefficients k = {},
                            double relaxation_length = kDefaultRelaxationLength);

  std::string_view type() const override { return "mf1987"; }
  const std::string& source() const override { return source_; }
  TyreForces forces(const SlipInput& in) const override;
  // No pressure dependence: `pressure` is not used.
  double relaxation_length_x(double fz, double pressure = 0.0) const override;
  double relaxation_length_y(double fz, double pressure = 0.0) const override;
  double longitudinal_slip_stiffness(double fz, double pressure = 0.0) const override;
  double cornering_stiffness(double fz, double pressure = 0.0) const override;

  const Mf1987Coefficients& coefficients() const { return k_; }

 private:
  Mf1987Coefficients k_;
  double sigma_;
  std::string source_ = "built-in mf1987";
};

}  // namespace vsim::tyres
