// Magic Formula 5.2 (and PAC2002), 6.1 and 6.2 tyres from .tir property files: steady-state
// longitudinal, lateral and combined-slip forces, the aligning, overturning and rolling-resistance
// moments. By default the equations of TNO MF-Tyre (Besselink, Schmeitz and Pacejka, Vehicle
// System Dynamics 48 S1, 2010, as reproduced by MFeval), with the forms of Pacejka, Tyre and
// Vehicle Dynamics (3rd ed., 2012, 4.E1-4.E78) behind the option equations = "book".
// docs/tyres.md lists the coefficients used, accepted and refused, and the differences.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vsim/tyres/tir.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::tyres {

enum class MfVersion { mf52, mf61, mf62 };

/// A Magic Formula tyre with its coefficients read from a .tir file.
class MagicFormulaTyre final : public TyreModel {
 public:
  /// Validates the file's sections, keys and units and reads the coefficients. Throws
  /// std::runtime_error with all of the file's problems, one "file:line: ..." line each.
  explicit MagicFormulaTyre(const TirFile& file, const TyreOptions& options = {});

  std::string_view type() const override;
  const std::string& source() const override { return source_; }
  TyreForces forces(const SlipInput& in) const override;
  double unloaded_radius() const override;
  double inflation_pressure() const override;
  double relaxation_length_x(double fz, double pressure = 0.0) const override;
  double relaxation_length_y(double fz, double pressure = 0.0) const override;
  double longitudinal_slip_stiffness(double fz, double pressure = 0.0) const override;
  double cornering_stiffness(double fz, double pressure = 0.0) const override;
  std::vector<std::string> warnings() const override { return warnings_; }

  /// What `vsim tyre --check` prints: the version, the options, the keys used, accepted
  /// without being modelled and defaulted, and the validity ranges applied.
  std::string check_report() const;
  /// The inputs a call of forces() would clip (empty: none), e.g. "fz 12000 > FZMAX 10000".
  std::vector<std::string> clipped(const SlipInput& in) const;
  /// Vertical stiffness (N/m) at FNOMIN from [DEFLECTION_LOAD_CURVE] (the slope of the curve
  /// there) or VERTICAL_STIFFNESS; 0 when the file has neither.
  double vertical_stiffness() const { return vertical_stiffness_; }

  MfVersion version() const { return version_; }
  /// A coefficient as used (the file's value or its default), by .tir key (e.g. "PKX1").
  /// Throws std::out_of_range for a key the model does not use.
  double coefficient(std::string_view key) const;
  /// Where the relaxation lengths come from: "PTX/PTY", "carcass stiffness" or "default".
  const std::string& relaxation_source() const { return relaxation_source_; }

  /// The smallest relaxation length returned (m), so that a relaxation equation stays
  /// non-stiff as the load vanishes.
  static constexpr double kMinRelaxationLength = 0.01;
  /// Loads above kMaxLoadFactor * FNOMIN * LFZO are evaluated at that load: the polynomials
  /// and exponentials in dfz stay finite (docs/tyres.md).
  static constexpr double kMaxLoadFactor = 10.0;

 private:
  struct Limited;  // inputs after the validity ranges
  double c(int index) const { return c_[static_cast<std::size_t>(index)]; }
  double kx_per_fz(double dfz, double dpi) const;
  double kya_per_fz(double fz, double dfz, double dpi, double gamma) const;
  Limited limit(const SlipInput& in) const;
  double pressure_used(double pressure) const;  // the given or own pressure, within the range
  double dpi_at(double pressure) const;         // (p - NOMPRES) / NOMPRES for that pressure
  TyreForces forces_book(const Limited& in) const;
  TyreForces forces_mftyre(const Limited& in) const;
  void moments_x_y(const Limited& in, TyreForces& f) const;

  MfVersion version_ = MfVersion::mf61;
  std::string source_;
  std::vector<double> c_;
  std::vector<bool> given_;
  double pressure_ = 0.0;  // the inflation pressure evaluated (Pa), 0 when the file has none
  double dpi_ = 0.0;       // (pressure - NOMPRES) / NOMPRES
  bool book_ = false, tan_alpha_ = false;
  enum class Limits { clip, warn, off } limits_ = Limits::clip;
  bool carcass_relaxation_ = false, ptx_ = false, pty_ = false;
  std::string relaxation_source_;
  std::string version_note_;
  std::vector<std::string> warnings_, accepted_;
  double vertical_stiffness_ = 0.0;
  std::string stiffness_source_;
};

/// Reads a .tir file and builds its tyre (make_tyre does this for a path).
std::unique_ptr<MagicFormulaTyre> load_tir_tyre(const std::string& path,
                                                const TyreOptions& options = {});

}  // namespace vsim::tyres
