// Magic Formula 5.2 / 6.1 steady-state characteristic (Pacejka, Tyre and Vehicle Dynamics, 3rd
// ed. 2012, §4.3.2 and App. 3: eqs. 4.E1-4.E78 for MF 6.1; the MF 5.2 forms of the 2nd ed. 2006
// §4.3 / MF-Tyre 5.2 documentation where 5.2 differs). Turn slip (zeta factors) is not
// modelled: every zeta is 1.
#include "vsim/tyres/magic_formula.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vsim::tyres {
namespace {

enum Versions { kBoth, k52, k61 };
enum Need { kOptional, kRequired };

// name, section, default, versions that read it, required. Scaling factors default to 1,
// everything else to 0 (a missing shift or variation is no shift or variation).
#define VSIM_MF_KEYS(X)                                      \
  X(FNOMIN, "VERTICAL", 0, kBoth, kRequired)                 \
  X(UNLOADED_RADIUS, "DIMENSION", 0, kBoth, kRequired)       \
  X(INFLPRES, "OPERATING_CONDITIONS", 0, k61, kOptional)     \
  X(NOMPRES, "OPERATING_CONDITIONS", 0, k61, kOptional)      \
  X(LONGITUDINAL_STIFFNESS, "STRUCTURAL", 0, k61, kOptional) \
  X(LATERAL_STIFFNESS, "STRUCTURAL", 0, k61, kOptional)      \
  X(LFZO, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LCX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LMUX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LEX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LKX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LHX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LVX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LGAX, "SCALING_COEFFICIENTS", 1, k52, kOptional)         \
  X(LCY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LMUY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LEY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LKY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LKYC, "SCALING_COEFFICIENTS", 1, k61, kOptional)         \
  X(LKZC, "SCALING_COEFFICIENTS", 1, k61, kOptional)         \
  X(LHY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LVY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LGAY, "SCALING_COEFFICIENTS", 1, k52, kOptional)         \
  X(LTR, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LRES, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LGAZ, "SCALING_COEFFICIENTS", 1, k52, kOptional)         \
  X(LXAL, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LYKA, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LVYKA, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)      \
  X(LS, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LSGKP, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)      \
  X(LSGAL, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)      \
  X(PCX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kRequired)  \
  X(PDX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kRequired)  \
  X(PDX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PDX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PEX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PEX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PEX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PEX4, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PKX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kRequired)  \
  X(PKX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PKX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PHX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PHX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PVX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PVX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PPX1, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)    \
  X(PPX2, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)    \
  X(PPX3, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)    \
  X(PPX4, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)    \
  X(RBX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(RBX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(RBX3, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)    \
  X(RCX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(REX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(REX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(RHX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PTX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PTX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PTX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)  \
  X(PCY1, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)       \
  X(PDY1, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)       \
  X(PDY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PDY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PEY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PEY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PEY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PEY4, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PEY5, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PKY1, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)       \
  X(PKY2, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)       \
  X(PKY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PKY4, "LATERAL_COEFFICIENTS", 0, k61, kRequired)         \
  X(PKY5, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PKY6, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PKY7, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PHY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PHY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PHY3, "LATERAL_COEFFICIENTS", 0, k52, kOptional)         \
  X(PVY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PVY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PVY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PVY4, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PPY1, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PPY2, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PPY3, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(PPY4, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(RBY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RBY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RBY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RBY4, "LATERAL_COEFFICIENTS", 0, k61, kOptional)         \
  X(RCY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(REY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(REY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RHY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RHY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RVY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RVY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RVY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RVY4, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RVY5, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(RVY6, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PTY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PTY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QBZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QBZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QBZ4, "ALIGNING_COEFFICIENTS", 0, k52, kOptional)        \
  X(QBZ5, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QBZ6, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)        \
  X(QBZ9, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QBZ10, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)     \
  X(QCZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ6, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ7, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ8, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ9, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QDZ10, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)       \
  X(QDZ11, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)       \
  X(QEZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QEZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QEZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QEZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QEZ5, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QHZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QHZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QHZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QHZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(PPZ1, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)        \
  X(PPZ2, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)        \
  X(SSZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(SSZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(SSZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(SSZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)

enum Key {
#define VSIM_MF_ENUM(name, section, def, versions, need) name,
  VSIM_MF_KEYS(VSIM_MF_ENUM)
#undef VSIM_MF_ENUM
      kKeyCount
};

struct KeyInfo {
  const char* name;
  const char* section;
  double def;
  Versions versions;
  Need need;
};

constexpr std::array<KeyInfo, kKeyCount> kKeys{{
#define VSIM_MF_INFO(name, section, def, versions, need) {#name, section, def, versions, need},
    VSIM_MF_KEYS(VSIM_MF_INFO)
#undef VSIM_MF_INFO
}};

// Standard MF-Tyre / Adams keys that vsim reads past without using them (steady-state forces do
// not depend on them, or they belong to models vsim does not have: overturning and rolling
// moments, turn slip, contact patch, belt dynamics, validity ranges). docs/tyres.md lists them.
struct SectionKeys {
  const char* section;
  std::vector<std::string_view> keys;
};

const std::vector<SectionKeys>& ignored_keys() {
  static const std::vector<SectionKeys> k = {
      {"MDI_HEADER", {"FILE_TYPE", "FILE_VERSION", "FILE_FORMAT"}},
      {"UNITS", {"LENGTH", "FORCE", "ANGLE", "MASS", "TIME"}},
      {"MODEL",
       {"FITTYP", "PROPERTY_FILE_FORMAT", "TYPE", "TYRESIDE", "LONGVL", "VXLOW", "ROAD_INCREMENT",
        "ROAD_DIRECTION", "USE_MODE", "HMAX_LOCAL", "TIME_SWITCH_INTEG", "FUNCTION_NAME",
        "SWITCH_INTEG", "USER_SUB_ID", "N_TIRE_STATES", "MF_VERSION", "USE_MODE_DESC"}},
      {"DIMENSION", {"WIDTH", "ASPECT_RATIO", "RIM_RADIUS", "RIM_WIDTH"}},
      {"OPERATING_CONDITIONS", {}},
      {"INERTIA", {"MASS", "IXX", "IYY", "BELT_MASS", "BELT_IXX", "BELT_IYY", "GRAVITY"}},
      {"VERTICAL",
       {"VERTICAL_STIFFNESS",
        "VERTICAL_DAMPING",
        "MC_CONTOUR_A",
        "MC_CONTOUR_B",
        "BREFF",
        "DREFF",
        "FREFF",
        "Q_RE0",
        "Q_V1",
        "Q_V2",
        "Q_FZ1",
        "Q_FZ2",
        "Q_FCX",
        "Q_FCY",
        "Q_FCY2",
        "Q_CAM",
        "Q_CAM1",
        "Q_CAM2",
        "Q_CAM3",
        "Q_FYS1",
        "Q_FYS2",
        "Q_FYS3",
        "PFZ1",
        "BOTTOM_OFFST",
        "BOTTOM_STIFF",
        "BOTTOM_TRNSF"}},
      {"STRUCTURAL", {"YAW_STIFFNESS", "FREQ_LONG", "FREQ_LAT", "FREQ_YAW",    "FREQ_WINDUP",
                      "DAMP_LONG",     "DAMP_LAT",  "DAMP_YAW", "DAMP_WINDUP", "DAMP_RESIDUAL",
                      "DAMP_VLOW",     "Q_BVX",     "Q_BVT",    "PCFX1",       "PCFX2",
                      "PCFX3",         "PCFY1",     "PCFY2",    "PCFY3",       "PCMZ1"}},
      {"CONTACT_PATCH",
       {"Q_RA1", "Q_RA2", "Q_RB1", "Q_RB2", "ELLIPS_SHIFT", "ELLIPS_LENGTH", "ELLIPS_HEIGHT",
        "ELLIPS_ORDER", "ELLIPS_MAX_STEP", "ELLIPS_NWIDTH", "ELLIPS_NLENGTH", "ENV_C1", "ENV_C2"}},
      {"INFLATION_PRESSURE_RANGE", {"PRESMIN", "PRESMAX"}},
      {"VERTICAL_FORCE_RANGE", {"FZMIN", "FZMAX"}},
      {"LONG_SLIP_RANGE", {"KPUMIN", "KPUMAX"}},
      {"SLIP_ANGLE_RANGE", {"ALPMIN", "ALPMAX"}},
      {"INCLINATION_ANGLE_RANGE", {"CAMMIN", "CAMMAX"}},
      {"SCALING_COEFFICIENTS",
       {"LMUV", "LMX", "LVMX", "LMY", "LMP", "LGYR", "LMPHI", "LCZ", "LKYG", "LKZG", "LGAX", "LGAY",
        "LGAZ", "LKYC", "LKZC"}},
      {"LONGITUDINAL_COEFFICIENTS", {"PPX1", "PPX2", "PPX3", "PPX4", "RBX3"}},
      {"OVERTURNING_COEFFICIENTS",
       {"QSX1", "QSX2", "QSX3", "QSX4", "QSX5", "QSX6", "QSX7", "QSX8", "QSX9", "QSX10", "QSX11",
        "QSX12", "QSX13", "QSX14", "PPMX1"}},
      {"LATERAL_COEFFICIENTS",
       {"PEY5", "PKY4", "PKY5", "PKY6", "PKY7", "PHY3", "PPY1", "PPY2", "PPY3", "PPY4", "PPY5",
        "RBY4"}},
      {"ROLLING_COEFFICIENTS", {"QSY1", "QSY2", "QSY3", "QSY4", "QSY5", "QSY6", "QSY7", "QSY8"}},
      {"ALIGNING_COEFFICIENTS",
       {"QBZ4", "QBZ6", "QBZ8", "QDZ5", "QDZ10", "QDZ11", "QTZ1", "MBELT", "PPZ1", "PPZ2"}},
      {"TURNSLIP_COEFFICIENTS",
       {"PDXP1", "PDXP2", "PDXP3", "PKYP1", "PDYP1", "PDYP2", "PDYP3", "PDYP4", "PHYP1", "PHYP2",
        "PHYP3", "PHYP4", "PECP1", "PECP2", "QDTP1", "QCRP1", "QCRP2", "QBRP1", "QDRP1", "QDRP2"}},
  };
  return k;
}

std::string upper(std::string_view s) {
  std::string r(s);
  for (auto& ch : r) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return r;
}

bool applies(Versions v, MfVersion version) {
  return v == kBoth || (v == k52) == (version == MfVersion::mf52);
}

// Keeps a denominator away from zero with its sign (the epsilon terms of 4.E6, 4.E18, 4.E25).
double nonzero(double x, double eps = 1e-12) {
  return std::abs(x) < eps ? (std::signbit(x) ? -eps : eps) : x;
}

double sgn(double x) {
  return x < 0.0 ? -1.0 : 1.0;
}

// The Magic Formula weighting function cos(C atan(B x - E (B x - atan(B x)))) (4.E54, 4.E62).
double weight(double b, double cc, double e, double x) {
  const double bx = b * x;
  return std::cos(cc * std::atan(bx - e * (bx - std::atan(bx))));
}

// sin(n atan(x)) / x, finite at x = 0 (its series there: n - x^2 (n/3 + n^3/6)).
double sin_n_atan_over_x(double n, double x) {
  if (std::abs(x) < 1e-4) return n - x * x * (n / 3.0 + n * n * n / 6.0);
  return std::sin(n * std::atan(x)) / x;
}

}  // namespace

MagicFormulaTyre::MagicFormulaTyre(const TirFile& file) : source_(file.path), c_(kKeyCount, 0.0) {
  const auto at = [&](int line) { return file.where(line); };

  // Units: SI only. A missing [UNITS] section or key means the MF-Tyre default, SI.
  if (const TirSection* units = file.section("UNITS")) {
    struct Unit {
      const char* key;
      const char* si;
      std::vector<std::string> accepted;  // upper case
    };
    const std::vector<Unit> si = {{"LENGTH", "meter", {"METER", "METRE", "M"}},
                                  {"FORCE", "newton", {"NEWTON", "N"}},
                                  {"ANGLE", "radian", {"RADIAN", "RADIANS", "RAD"}},
                                  {"MASS", "kg", {"KG", "KILOGRAM"}},
                                  {"TIME", "second", {"SECOND", "S", "SEC"}}};
    for (const auto& u : si)
      if (const TirEntry* e = units->find(u.key))
        if (std::find(u.accepted.begin(), u.accepted.end(), upper(e->text)) == u.accepted.end())
          throw std::runtime_error(at(e->line) + "key '" + e->key + "' in [UNITS]: unit '" +
                                   e->text +
                                   "' is not supported; vsim reads SI .tir files only "
                                   "(expected '" +
                                   u.si + "')");
  }

  // Version: [MODEL] FITTYP, 52 (MF 5.2) or 61 (MF 6.1).
  const TirSection* model = file.section("MODEL");
  const TirEntry* fittyp = model ? model->find("FITTYP") : nullptr;
  if (!fittyp)
    throw std::runtime_error(file.path +
                             ": missing key 'FITTYP' in [MODEL]: expected 52 (MF 5.2) or 61 "
                             "(MF 6.1)");
  const double fit = file.number(*model, *fittyp);
  if (fit == 52.0)
    version_ = MfVersion::mf52;
  else if (fit == 61.0)
    version_ = MfVersion::mf61;
  else
    throw std::runtime_error(at(fittyp->line) + "key 'FITTYP' in [MODEL]: Magic Formula version " +
                             fittyp->text +
                             " is not supported; expected 52 (MF 5.2) or 61 (MF 6.1)");
  if (const TirSection* h = file.section("MDI_HEADER"))
    if (const TirEntry* v = h->find("FILE_VERSION")) {
      const double fv = file.number(*h, *v);
      if (fv < 2.0 || fv >= 4.0)
        throw std::runtime_error(at(v->line) + "key 'FILE_VERSION' in [MDI_HEADER]: version " +
                                 v->text + " is not supported; expected 2.x or 3.x");
    }

  // Every key of a known section must be a standard one; read the ones used.
  std::vector<bool> given(kKeyCount, false);
  for (const TirSection& s : file.sections) {
    const auto sec = std::find_if(ignored_keys().begin(), ignored_keys().end(),
                                  [&](const SectionKeys& k) { return s.name == k.section; });
    if (sec == ignored_keys().end()) continue;  // vendor sections ([GOODYEAR] ...), [SHAPE]
    for (const TirEntry& e : s.entries) {
      const std::string key = upper(e.key);
      bool used = false;
      for (int i = 0; i < kKeyCount; ++i)
        if (s.name == kKeys[i].section && key == kKeys[i].name &&
            applies(kKeys[i].versions, version_)) {
          c_[static_cast<std::size_t>(i)] = file.number(s, e);
          given[static_cast<std::size_t>(i)] = true;
          used = true;
        }
      if (used || std::find(sec->keys.begin(), sec->keys.end(), key) != sec->keys.end()) continue;
      bool elsewhere = false;
      for (const auto& k : kKeys) elsewhere = elsewhere || (key == k.name && s.name != k.section);
      throw std::runtime_error(at(e.line) + "unknown key '" + e.key + "' in [" + s.name + "]" +
                               (elsewhere ? ": this key belongs in another section"
                                          : ": not a Magic Formula 5.2/6.1 key"));
    }
  }
  for (int i = 0; i < kKeyCount; ++i) {
    const auto& k = kKeys[static_cast<std::size_t>(i)];
    if (given[static_cast<std::size_t>(i)] || !applies(k.versions, version_)) continue;
    if (k.need == kRequired)
      throw std::runtime_error(file.path + ": missing key '" + k.name + "' in [" + k.section +
                               "] (required by MF " +
                               (version_ == MfVersion::mf52 ? "5.2" : "6.1") + ")");
    c_[static_cast<std::size_t>(i)] = k.def;
  }
  // Combined slip: all of a group or none (none means no combined-slip reduction).
  const auto all_or_none = [&](std::initializer_list<Key> group) {
    const bool any = std::any_of(group.begin(), group.end(), [&](Key k) { return given[k]; });
    for (Key k : group)
      if (any && !given[k])
        throw std::runtime_error(file.path + ": missing key '" + kKeys[k].name + "' in [" +
                                 kKeys[k].section + "] (combined-slip coefficients are given)");
  };
  all_or_none({RBX1, RBX2, RCX1});
  all_or_none({RBY1, RBY2, RCY1});

  // Physical checks, at the line of the offending value.
  const auto check = [&](Key k, bool ok, const char* expected) {
    if (ok) return;
    const TirSection* s = file.section(kKeys[k].section);
    const TirEntry* e = s ? s->find(kKeys[k].name) : nullptr;
    char found[32];
    std::snprintf(found, sizeof found, "%g", c(k));
    throw std::runtime_error((e ? at(e->line) : file.path + ": ") + "key '" + kKeys[k].name +
                             "' in [" + kKeys[k].section + "]: expected " + expected + ", found " +
                             found);
  };
  for (Key k : {FNOMIN, UNLOADED_RADIUS, PCX1, PCY1, LFZO})
    check(k, c(k) > 0.0, "a positive value");
  check(PKY2, c(PKY2) != 0.0, "a non-zero value");
  if (version_ == MfVersion::mf61) check(PKY4, c(PKY4) != 0.0, "a non-zero value");

  if (version_ == MfVersion::mf61 && c(NOMPRES) > 0.0 && given[INFLPRES])
    dpi_ = (c(INFLPRES) - c(NOMPRES)) / c(NOMPRES);
  ptx_ = given[PTX1];
  pty_ = given[PTY1];
  if (ptx_ && version_ == MfVersion::mf52) {
    relaxation_source_ = "PTX/PTY";
  } else if (version_ == MfVersion::mf61 && c(LONGITUDINAL_STIFFNESS) > 0.0 &&
             c(LATERAL_STIFFNESS) > 0.0) {
    carcass_relaxation_ = true;
    relaxation_source_ = "carcass stiffness";
  } else if (ptx_ || pty_) {
    relaxation_source_ = "PTX/PTY";
  } else {
    relaxation_source_ = "default";
  }
}

std::string_view MagicFormulaTyre::type() const {
  return version_ == MfVersion::mf52 ? "mf52" : "mf61";
}

double MagicFormulaTyre::coefficient(std::string_view key) const {
  const std::string k = upper(key);
  for (int i = 0; i < kKeyCount; ++i)
    if (k == kKeys[static_cast<std::size_t>(i)].name) return c(i);
  throw std::out_of_range("not a Magic Formula coefficient vsim uses: " + std::string(key));
}

double MagicFormulaTyre::unloaded_radius() const {
  return c(UNLOADED_RADIUS);
}

// Kx / Fz (4.E15 with the pressure term of MF 6.1).
double MagicFormulaTyre::kx_per_fz(double dfz, double dpi) const {
  return (c(PKX1) + c(PKX2) * dfz) * std::exp(c(PKX3) * dfz) *
         (1.0 + c(PPX1) * dpi + c(PPX2) * dpi * dpi) * c(LKX);
}

// K_y alpha / Fz, written so that it is finite as Fz -> 0 (4.E25; MF 5.2: PKY4 = 2, no PKY5).
double MagicFormulaTyre::kya_per_fz(double fz, double dfz, double dpi, double g) const {
  (void)dfz;
  const double fz0 = c(FNOMIN) * c(LFZO);
  if (version_ == MfVersion::mf52) {
    const double x = fz / (c(PKY2) * fz0);
    return 2.0 * c(PKY1) / (c(PKY2) * (1.0 + x * x)) * (1.0 - c(PKY3) * std::abs(g)) * c(LKY);
  }
  const double den = nonzero((c(PKY2) + c(PKY5) * g * g) * (1.0 + c(PPY2) * dpi));
  const double x = fz / (den * fz0);
  return c(PKY1) * (1.0 + c(PPY1) * dpi) * (1.0 - c(PKY3) * std::abs(g)) *
         sin_n_atan_over_x(c(PKY4), x) / den * c(LKY);
}

TyreForces MagicFormulaTyre::forces(const SlipInput& in) const {
  if (!(in.fz > 0.0)) return {};  // lift-off (or NaN): no contact forces
  const double fz = std::min(in.fz, kMaxLoadFactor * c(FNOMIN) * c(LFZO));
  const bool v61 = version_ == MfVersion::mf61;
  const double pi = std::numbers::pi;
  const double fz0 = c(FNOMIN) * c(LFZO);  // 4.E1
  const double dfz = (fz - fz0) / fz0;     // 4.E2a
  const double dpi = dpi_;                 // 4.E2b
  // |kappa| beyond 1e6 changes no force by more than ~1e-6 (every kappa term saturates in an
  // atan); the clamp keeps infinities out of B x - E (B x - atan(B x)).
  const double kappa = std::clamp(in.kappa, -1e6, 1e6);
  const double alpha = std::clamp(in.alpha, -pi / 2.0, pi / 2.0);
  const double a = v61 ? std::tan(alpha) : alpha;  // 4.E3: alpha* = tan(alpha)
  // Camber as used: MF 6.1 gamma* = sin(gamma) (4.E4); MF 5.2 gamma times LGAX/LGAY/LGAZ.
  const double gs = std::sin(in.gamma);
  const double gx = v61 ? gs : in.gamma * c(LGAX);
  const double gy = v61 ? gs : in.gamma * c(LGAY);
  const double gz = v61 ? gs : in.gamma * c(LGAZ);
  // 4.E8: lambda'_mu = A lambda / (1 + (A - 1) lambda), A = 10 (MF 6.1 shifts only).
  const auto degressive = [&](double l) { return v61 ? 10.0 * l / (1.0 + 9.0 * l) : l; };

  // Longitudinal force, pure slip (4.E9-4.E18).
  const double shx = (c(PHX1) + c(PHX2) * dfz) * c(LHX);
  const double kx = kappa + shx;
  const double cx = c(PCX1) * c(LCX);
  const double mux = (c(PDX1) + c(PDX2) * dfz) * (1.0 + c(PPX3) * dpi + c(PPX4) * dpi * dpi) *
                     (1.0 - c(PDX3) * gx * gx) * c(LMUX);
  const double ex = std::min(
      1.0, (c(PEX1) + c(PEX2) * dfz + c(PEX3) * dfz * dfz) * (1.0 - c(PEX4) * sgn(kx)) * c(LEX));
  const double kxk = kx_per_fz(dfz, dpi);  // Kx / Fz
  const double bx = kxk / nonzero(cx * mux);
  const double svx = fz * (c(PVX1) + c(PVX2) * dfz) * c(LVX) * degressive(c(LMUX));
  const double bxk = bx * kx;
  const double fx0 = fz * mux * std::sin(cx * std::atan(bxk - ex * (bxk - std::atan(bxk)))) + svx;

  // Lateral force, pure slip (4.E19-4.E30; MF 5.2 shifts and camber where 5.2 differs).
  const double kya = kya_per_fz(fz, dfz, dpi, gy);  // K_y alpha / Fz
  double shy = 0.0, svy = 0.0;                      // svy / Fz below
  if (v61) {
    const double kyg0 = (c(PKY6) + c(PKY7) * dfz) * (1.0 + c(PPZ2) * dpi) * c(LKYC);     // 4.E30
    const double svyg = (c(PVY3) + c(PVY4) * dfz) * gs * c(LKYC) * degressive(c(LMUY));  // 4.E28
    svy = (c(PVY1) + c(PVY2) * dfz) * c(LVY) * degressive(c(LMUY)) + svyg;               // 4.E29
    shy = (c(PHY1) + c(PHY2) * dfz) * c(LHY) + (kyg0 * gs - svyg) / nonzero(kya);        // 4.E27
  } else {
    shy = (c(PHY1) + c(PHY2) * dfz) * c(LHY) + c(PHY3) * gy;
    svy = ((c(PVY1) + c(PVY2) * dfz) * c(LVY) + (c(PVY3) + c(PVY4) * dfz) * gy) * c(LMUY);
  }
  const double ay = a + shy;
  const double cy = c(PCY1) * c(LCY);
  const double muy = (c(PDY1) + c(PDY2) * dfz) *
                     (v61 ? 1.0 + c(PPY3) * dpi + c(PPY4) * dpi * dpi : 1.0) *
                     (1.0 - c(PDY3) * gy * gy) * c(LMUY);
  const double ey = std::min(
      1.0, (c(PEY1) + c(PEY2) * dfz) *
               ((v61 ? 1.0 + c(PEY5) * gs * gs : 1.0) - (c(PEY3) + c(PEY4) * gy) * sgn(ay)) *
               c(LEY));
  const double by = kya / nonzero(cy * muy);
  const double bya = by * ay;
  const double fy0 =
      fz * muy * std::sin(cy * std::atan(bya - ey * (bya - std::atan(bya)))) + fz * svy;

  // Combined slip (4.E50-4.E67): weighting functions, 1 at pure slip.
  const double shxa = c(RHX1);
  const double bxa =
      (c(RBX1) + (v61 ? c(RBX3) * gs * gs : 0.0)) * std::cos(std::atan(c(RBX2) * kappa)) * c(LXAL);
  const double exa = std::min(1.0, c(REX1) + c(REX2) * dfz);
  const double gxa =
      weight(bxa, c(RCX1), exa, a + shxa) / std::max(1e-9, weight(bxa, c(RCX1), exa, shxa));
  const double fx = gxa * fx0;

  const double shyk = c(RHY1) + c(RHY2) * dfz;
  const double byk = (c(RBY1) + (v61 ? c(RBY4) * gs * gs : 0.0)) *
                     std::cos(std::atan(c(RBY2) * (a - c(RBY3)))) * c(LYKA);
  const double eyk = std::min(1.0, c(REY1) + c(REY2) * dfz);
  const double gyk =
      weight(byk, c(RCY1), eyk, kappa + shyk) / std::max(1e-9, weight(byk, c(RCY1), eyk, shyk));
  const double dvyk =
      muy * fz * (c(RVY1) + c(RVY2) * dfz + c(RVY3) * gy) * std::cos(std::atan(c(RVY4) * a));
  const double svyk = dvyk * std::sin(c(RVY5) * std::atan(c(RVY6) * kappa)) * c(LVYKA);
  const double fy = gyk * fy0 + svyk;

  // Aligning moment (4.E31-4.E49 pure slip, 4.E71-4.E78 combined): -t Fy' + Mzr + s Fx.
  const double r0 = c(UNLOADED_RADIUS);
  const double sgn_vx = sgn(in.vx);
  const double cos_a = std::cos(alpha);  // cos'(alpha) = Vcx / Vc
  const double sht = c(QHZ1) + c(QHZ2) * dfz + (c(QHZ3) + c(QHZ4) * dfz) * gz;
  const double at = a + sht;
  const double bt = (c(QBZ1) + c(QBZ2) * dfz + c(QBZ3) * dfz * dfz) *
                    (v61 ? 1.0 + c(QBZ5) * std::abs(gz) + c(QBZ6) * gz * gz
                         : 1.0 + c(QBZ4) * gz + c(QBZ5) * std::abs(gz)) *
                    c(LKY) / c(LMUY);
  const double ct = c(QCZ1);
  const double dt = fz * (r0 / fz0) * (c(QDZ1) + c(QDZ2) * dfz) *
                    (v61 ? 1.0 - c(PPZ1) * dpi : 1.0) * c(LTR) * sgn_vx *
                    (1.0 + c(QDZ3) * (v61 ? std::abs(gz) : gz) + c(QDZ4) * gz * gz);
  const double et =
      std::min(1.0, (c(QEZ1) + c(QEZ2) * dfz + c(QEZ3) * dfz * dfz) *
                        (1.0 + (c(QEZ4) + c(QEZ5) * gz) * (2.0 / pi) * std::atan(bt * ct * at)));
  const double shf = shy + svy / nonzero(kya);
  const double ar = a + shf;
  const double br = c(QBZ9) * c(LKY) / c(LMUY) + c(QBZ10) * by * cy;
  const double dr = fz * r0 * c(LMUY) * sgn_vx * cos_a *
                    ((c(QDZ6) + c(QDZ7) * dfz) * c(LRES) +
                     (v61 ? ((c(QDZ8) + c(QDZ9) * dfz) * (1.0 + c(PPZ2) * dpi) +
                             (c(QDZ10) + c(QDZ11) * dfz) * std::abs(gz)) *
                                c(LKZC)
                          : (c(QDZ8) + c(QDZ9) * dfz)) *
                         gz);
  // Equivalent slip angles: kappa's contribution scaled by Kx / K_y alpha.
  const double kk = kxk / nonzero(kya) * kappa;
  const double at_eq = std::sqrt(at * at + kk * kk) * sgn(at);
  const double ar_eq = std::sqrt(ar * ar + kk * kk) * sgn(ar);
  const double t = dt * weight(bt, ct, et, at_eq) * cos_a;
  const double mzr = dr * std::cos(std::atan(br * ar_eq));
  const double s = r0 * (c(SSZ1) + c(SSZ2) * (fy / fz0) + (c(SSZ3) + c(SSZ4) * dfz) * gz) * c(LS);
  const double mz = -t * (fy - svyk) + mzr + s * fx;
  return {fx, fy, mz};
}

double MagicFormulaTyre::relaxation_length_x(double fz) const {
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double f = std::clamp(fz, 0.0, kMaxLoadFactor * fz0);
  const double dfz = (f - fz0) / fz0;
  double sigma = c(UNLOADED_RADIUS);
  if (carcass_relaxation_) {
    sigma = f * kx_per_fz(dfz, dpi_) / c(LONGITUDINAL_STIFFNESS);
  } else if (ptx_) {  // MF 5.2: sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0 / Fz0'
    sigma = f * (c(PTX1) + c(PTX2) * dfz) * std::exp(-c(PTX3) * dfz) * c(UNLOADED_RADIUS) / fz0 *
            c(LSGKP);
  }
  return std::max(kMinRelaxationLength, sigma);
}

double MagicFormulaTyre::relaxation_length_y(double fz) const {
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double f = std::clamp(fz, 0.0, kMaxLoadFactor * fz0);
  const double dfz = (f - fz0) / fz0;
  double sigma = c(UNLOADED_RADIUS);
  if (carcass_relaxation_) {
    sigma = std::abs(f * kya_per_fz(f, dfz, dpi_, 0.0)) / c(LATERAL_STIFFNESS);
  } else if (pty_ && c(PTY2) != 0.0) {  // sigma_alpha = PTY1 sin(2 atan(Fz/(PTY2 Fz0'))) R0
    sigma = c(PTY1) * std::sin(2.0 * std::atan(f / (c(PTY2) * fz0))) * c(UNLOADED_RADIUS) *
            c(LFZO) * c(LSGAL);
  }
  return std::max(kMinRelaxationLength, sigma);
}

double MagicFormulaTyre::longitudinal_slip_stiffness(double load) const {
  if (!(load > 0.0)) return 0.0;
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double fz = std::min(load, kMaxLoadFactor * fz0);
  return fz * kx_per_fz((fz - fz0) / fz0, dpi_);
}

double MagicFormulaTyre::cornering_stiffness(double load) const {
  if (!(load > 0.0)) return 0.0;
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double fz = std::min(load, kMaxLoadFactor * fz0);
  return fz * kya_per_fz(fz, (fz - fz0) / fz0, dpi_, 0.0);
}

std::unique_ptr<MagicFormulaTyre> load_tir_tyre(const std::string& path) {
  return std::make_unique<MagicFormulaTyre>(read_tir(path));
}

}  // namespace vsim::tyres
