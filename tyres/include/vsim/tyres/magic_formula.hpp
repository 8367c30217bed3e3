// Magic Formula 5.2 and 6.1 tyres from .tir property files: steady-state longitudinal, lateral
// and combined-slip forces and the aligning moment, after Pacejka, Tyre and Vehicle Dynamics
// (3rd ed., 2012, §4.3.2 and App. 3, eqs. 4.E1-4.E78; MF 5.2 as in the 2nd ed.'s §4.3 and the
// MF-Tyre 5.2 documentation). docs/tyres.md lists the coefficients used, read and rejected.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vsim/tyres/tir.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::tyres {

enum class MfVersion { mf52, mf61 };

/// A Magic Formula tyre with its coefficients read from a .tir file.
class MagicFormulaTyre final : public TyreModel {
 public:
  /// Validates the file's sections, keys and units and reads the coefficients. Throws
  /// std::runtime_error naming file:line and the key (or the file and the missing key).
  explicit MagicFormulaTyre(const TirFile& file);

  std::string_view type() const override;
  const std::string& source() const override { return source_; }
  TyreForces forces(const SlipInput& in) const override;
  double unloaded_radius() const override;
  double relaxation_length_x(double fz) const override;
  double relaxation_length_y(double fz) const override;
  double longitudinal_slip_stiffness(double fz) const override;
  double cornering_stiffness(double fz) const override;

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
  double c(int index) const { return c_[static_cast<std::size_t>(index)]; }
  double kx_per_fz(double dfz, double dpi) const;
  double kya_per_fz(double fz, double dfz, double dpi, double gamma) const;

  MfVersion version_;
  std::string source_;
  std::vector<double> c_;
  double dpi_ = 0.0;  // (INFLPRES - NOMPRES) / NOMPRES, MF 6.1 only
  bool carcass_relaxation_ = false, ptx_ = false, pty_ = false;
  std::string relaxation_source_;
};

/// Reads a .tir file and builds its tyre (make_tyre does this for a path).
std::unique_ptr<MagicFormulaTyre> load_tir_tyre(const std::string& path);

}  // namespace vsim::tyres
