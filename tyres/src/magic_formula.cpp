// Magic Formula 5.2 (PAC2002) / 6.1 / 6.2 steady-state characteristic. Two sets of equations:
//  - "mf-tyre" (default): TNO MF-Tyre as published by Besselink, Schmeitz and Pacejka (Vehicle
//    System Dynamics 48 S1, 2010, eqs. A1-A60) where it differs from the book, with the
//    corrections MFeval (M. Furlan, validated against TNO's solver) documents: no alpha* /
//    gamma* substitution, QBZ4 (not QBZ6), QDZ3 times gamma, the trail term with the
//    zero-camber lateral force in 6.x, the atan-sqrt-tan equivalent slip angles, A_mu = 1,
//    the trail scaled by LFZO, the Fx lever arm with FNOMIN, Mx and My of the paper;
//  - "book": Pacejka, Tyre and Vehicle Dynamics, 3rd ed. 2012, §4.3.2 and App. 3 (4.E1-4.E78),
//    MF 5.2 as in the 2nd ed. 2006 §4.3.
// docs/tyres.md tables the differences. Turn slip (zeta factors) is not modelled: every zeta
// is 1.
#include "vsim/tyres/magic_formula.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vsim::tyres {
namespace {

enum Versions { kBoth, k52, k61 };  // k61: MF 6.1 and 6.2
enum Need { kOptional, kRequired, kRequired6 };

// name, section, default, versions that read it, required. Scaling factors default to 1,
// LONGVL to 16.7 m/s and VXLOW to 1 m/s (MF-Tyre's defaults), PKY4 in MF 5.2 to 2 (its fixed
// value there), everything else to 0 (a missing shift or variation is no shift or variation).
#define VSIM_MF_KEYS(X)                                       \
  X(FNOMIN, "VERTICAL", 0, kBoth, kRequired)                  \
  X(UNLOADED_RADIUS, "DIMENSION", 0, kBoth, kRequired)        \
  X(INFLPRES, "OPERATING_CONDITIONS", 0, kBoth, kOptional)    \
  X(NOMPRES, "OPERATING_CONDITIONS", 0, kBoth, kOptional)     \
  X(LONGITUDINAL_STIFFNESS, "STRUCTURAL", 0, k61, kOptional)  \
  X(LATERAL_STIFFNESS, "STRUCTURAL", 0, k61, kOptional)       \
  X(LFZO, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LCX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LMUX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LEX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LKX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LHX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LVX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LGAX, "SCALING_COEFFICIENTS", 1, k52, kOptional)          \
  X(LCY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LMUY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LEY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LKY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LKYC, "SCALING_COEFFICIENTS", 1, k61, kOptional)          \
  X(LKZC, "SCALING_COEFFICIENTS", 1, k61, kOptional)          \
  X(LHY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LVY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LGAY, "SCALING_COEFFICIENTS", 1, k52, kOptional)          \
  X(LTR, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LRES, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LGAZ, "SCALING_COEFFICIENTS", 1, k52, kOptional)          \
  X(LXAL, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LYKA, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LVYKA, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LS, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)          \
  X(LSGKP, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(LSGAL, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)       \
  X(PCX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kRequired)   \
  X(PDX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kRequired)   \
  X(PDX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PDX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PEX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PEX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PEX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PEX4, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PKX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kRequired)   \
  X(PKX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PKX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PHX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PHX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PVX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PVX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PPX1, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)     \
  X(PPX2, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)     \
  X(PPX3, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)     \
  X(PPX4, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)     \
  X(RBX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(RBX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(RBX3, "LONGITUDINAL_COEFFICIENTS", 0, k61, kOptional)     \
  X(RCX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(REX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(REX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(RHX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PTX1, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PTX2, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PTX3, "LONGITUDINAL_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PCY1, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)        \
  X(PDY1, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)        \
  X(PDY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PDY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PEY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PEY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PEY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PEY4, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PEY5, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PKY1, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)        \
  X(PKY2, "LATERAL_COEFFICIENTS", 0, kBoth, kRequired)        \
  X(PKY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PKY4, "LATERAL_COEFFICIENTS", 2, kBoth, kRequired6)       \
  X(PKY5, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PKY6, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PKY7, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PHY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PHY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PHY3, "LATERAL_COEFFICIENTS", 0, k52, kOptional)          \
  X(PVY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PVY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PVY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PVY4, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PPY1, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PPY2, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PPY3, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PPY4, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(PPY5, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(RBY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RBY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RBY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RBY4, "LATERAL_COEFFICIENTS", 0, k61, kOptional)          \
  X(RCY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(REY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(REY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RHY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RHY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RVY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RVY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RVY3, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RVY4, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RVY5, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(RVY6, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PTY1, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(PTY2, "LATERAL_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(QBZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ5, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ6, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)         \
  X(QBZ9, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QBZ10, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)      \
  X(QCZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ6, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ7, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ8, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ9, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QDZ10, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)        \
  X(QDZ11, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)        \
  X(QEZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QEZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QEZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QEZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QEZ5, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QHZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QHZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QHZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(QHZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(PPZ1, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)         \
  X(PPZ2, "ALIGNING_COEFFICIENTS", 0, k61, kOptional)         \
  X(SSZ1, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(SSZ2, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(SSZ3, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(SSZ4, "ALIGNING_COEFFICIENTS", 0, kBoth, kOptional)       \
  X(LONGVL, "MODEL", 16.7, kBoth, kOptional)                  \
  X(VXLOW, "MODEL", 1, kBoth, kOptional)                      \
  X(PRESMIN, "INFLATION_PRESSURE_RANGE", 0, kBoth, kOptional) \
  X(PRESMAX, "INFLATION_PRESSURE_RANGE", 0, kBoth, kOptional) \
  X(FZMIN, "VERTICAL_FORCE_RANGE", 0, kBoth, kOptional)       \
  X(FZMAX, "VERTICAL_FORCE_RANGE", 0, kBoth, kOptional)       \
  X(KPUMIN, "LONG_SLIP_RANGE", 0, kBoth, kOptional)           \
  X(KPUMAX, "LONG_SLIP_RANGE", 0, kBoth, kOptional)           \
  X(ALPMIN, "SLIP_ANGLE_RANGE", 0, kBoth, kOptional)          \
  X(ALPMAX, "SLIP_ANGLE_RANGE", 0, kBoth, kOptional)          \
  X(CAMMIN, "INCLINATION_ANGLE_RANGE", 0, kBoth, kOptional)   \
  X(CAMMAX, "INCLINATION_ANGLE_RANGE", 0, kBoth, kOptional)   \
  X(LMX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(LVMX, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)        \
  X(LMY, "SCALING_COEFFICIENTS", 1, kBoth, kOptional)         \
  X(QSX1, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX2, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX3, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX4, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX5, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX6, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX7, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX8, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX9, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)    \
  X(QSX10, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(QSX11, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(QSX12, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(QSX13, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(QSX14, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(PPMX1, "OVERTURNING_COEFFICIENTS", 0, kBoth, kOptional)   \
  X(QSY1, "ROLLING_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(QSY2, "ROLLING_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(QSY3, "ROLLING_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(QSY4, "ROLLING_COEFFICIENTS", 0, kBoth, kOptional)        \
  X(QSY5, "ROLLING_COEFFICIENTS", 0, k61, kOptional)          \
  X(QSY6, "ROLLING_COEFFICIENTS", 0, k61, kOptional)          \
  X(QSY7, "ROLLING_COEFFICIENTS", 0, k61, kOptional)          \
  X(QSY8, "ROLLING_COEFFICIENTS", 0, k61, kOptional)          \
  X(VERTICAL_STIFFNESS, "VERTICAL", 0, kBoth, kOptional)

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

// Standard MF-Tyre / MF-Swift / Adams / PAC2002 keys that vsim accepts without using them.
// `info`: identification and geometry that no force depends on (accepted silently); the rest
// belong to models vsim does not have (vertical curves, effective rolling radius, belt
// dynamics, contact model, turn slip, ...) and are listed in the load warning.
struct SectionKeys {
  const char* section;
  std::vector<std::string_view> info;
  std::vector<std::string_view> unmodelled;
};

const std::vector<SectionKeys>& known_keys() {
  static const std::vector<SectionKeys> k = {
      {"MDI_HEADER", {"FILE_TYPE", "FILE_VERSION", "FILE_FORMAT"}, {}},
      {"UNITS", {"LENGTH", "FORCE", "ANGLE", "MASS", "TIME", "PRESSURE"}, {}},
      {"MODEL",
       {"FITTYP", "PROPERTY_FILE_FORMAT", "TYPE", "TYRESIDE", "FUNCTION_NAME", "USER_SUB_ID",
        "N_TIRE_STATES", "MF_VERSION", "USE_MODE_DESC", "TYRE_MODEL", "METHOD", "TIRE_TYPE"},
       {"ROAD_INCREMENT", "ROAD_DIRECTION", "USE_MODE", "HMAX_LOCAL", "TIME_SWITCH_INTEG",
        "SWITCH_INTEG", "CONTACT_MODEL", "MFSAFE1", "MFSAFE2", "MFSAFE3", "INTEGRATION",
        "FE_METHOD", "BELT_DYNAMICS", "ROAD_DISCRETISATION"}},
      {"DIMENSION",
       {"WIDTH", "ASPECT_RATIO", "RIM_RADIUS", "RIM_WIDTH"},
       {"BOTTOMING_RADIUS", "TREAD_WIDTH"}},
      {"OPERATING_CONDITIONS", {}, {}},
      {"INERTIA", {}, {"MASS", "IXX", "IYY", "BELT_MASS", "BELT_IXX", "BELT_IYY", "GRAVITY"}},
      {"VERTICAL",
       {},
       {"VERTICAL_DAMPING",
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
        "Q_FZ3",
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
        "BOTTOM_TRNSF",
        "DYNAMIC_STIFFNESS",
        "DYNAMIC_DAMPING",
        "QV1",
        "QV2",
        "QFZ1",
        "QFZ2",
        "QFZ3",
        "QPFZ1",
        "TIRE_MASS"}},
      {"STRUCTURAL", {}, {"YAW_STIFFNESS", "FREQ_LONG", "FREQ_LAT", "FREQ_YAW",    "FREQ_WINDUP",
                          "DAMP_LONG",     "DAMP_LAT",  "DAMP_YAW", "DAMP_WINDUP", "DAMP_RESIDUAL",
                          "DAMP_VLOW",     "Q_BVX",     "Q_BVT",    "PCFX1",       "PCFX2",
                          "PCFX3",         "PCFY1",     "PCFY2",    "PCFY3",       "PCMZ1"}},
      {"CONTACT_PATCH",
       {},
       {"Q_RA1", "Q_RA2", "Q_RB1", "Q_RB2", "Q_A1", "Q_A2", "ELLIPS_SHIFT", "ELLIPS_LENGTH",
        "ELLIPS_HEIGHT", "ELLIPS_ORDER", "ELLIPS_MAX_STEP", "ELLIPS_NWIDTH", "ELLIPS_NLENGTH",
        "ENV_C1", "ENV_C2"}},
      {"INFLATION_PRESSURE_RANGE", {}, {}},
      {"VERTICAL_FORCE_RANGE", {}, {}},
      {"LONG_SLIP_RANGE", {}, {}},
      {"SLIP_ANGLE_RANGE", {}, {}},
      {"INCLINATION_ANGLE_RANGE", {}, {}},
      {"SCALING_COEFFICIENTS",
       {},
       {"LMUV", "LMP", "LGYR", "LMPHI", "LCZ", "LKYG", "LKZG", "LSGKP", "LSGAL", "LKG", "LIP"}},
      {"LONGITUDINAL_COEFFICIENTS", {}, {"PTX4"}},
      {"OVERTURNING_COEFFICIENTS", {}, {"QPX1"}},
      {"LATERAL_COEFFICIENTS", {}, {"PTY3"}},
      {"ROLLING_COEFFICIENTS", {}, {}},
      {"ALIGNING_COEFFICIENTS", {}, {"QBZ8", "QDZ5", "QTZ1", "MBELT", "QPZ1", "QPZ2"}},
      {"TURNSLIP_COEFFICIENTS", {}, {"PDXP1", "PDXP2", "PDXP3", "PKYP1", "PDYP1", "PDYP2", "PDYP3",
                                     "PDYP4", "PHYP1", "PHYP2", "PHYP3", "PHYP4", "PECP1", "PECP2",
                                     "QDTP1", "QCRP1", "QCRP2", "QBRP1", "QDRP1", "QDRP2"}},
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

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

const char* version_name(MfVersion v) {
  return v == MfVersion::mf52 ? "5.2" : v == MfVersion::mf61 ? "6.1" : "6.2";
}

}  // namespace

// The inputs after the validity ranges (MF-Tyre's limits: [VERTICAL_FORCE_RANGE] ...).
struct MagicFormulaTyre::Limited {
  double fz = 0.0;        // load for the forces: at most FZMAX (and 10 Fz0')
  double fz_low = 0.0;    // load for the trail and residual moment: at least FZMIN too
  double fz_free = 0.0;   // load as given (rolling resistance), at most 10 Fz0'
  double kappa = 0.0;     // within KPUMIN..KPUMAX
  double kappa_free = 0;  // as given (rolling resistance)
  double alpha = 0.0;     // within ALPMIN..ALPMAX
  double gamma = 0.0;     // within CAMMIN..CAMMAX
  double vx = 0.0;
  double dpi = 0.0;      // pressure within PRESMIN..PRESMAX
  double p_ratio = 1.0;  // pressure / NOMPRES
};

MagicFormulaTyre::MagicFormulaTyre(const TirFile& file, const TyreOptions& options)
    : source_(file.path), c_(kKeyCount, 0.0), given_(kKeyCount, false) {
  std::vector<std::string> errors = file.errors;
  const auto at = [&](int line) { return file.where(line); };
  // A key missing with its whole section is reported at the file's last line with content
  // (where the section would be added).
  int last_line = 1;
  for (const TirSection& sec : file.sections) {
    last_line = std::max(last_line, sec.line);
    for (const TirEntry& e : sec.entries) last_line = std::max(last_line, e.line);
    for (const TirRow& row : sec.rows) last_line = std::max(last_line, row.line);
  }
  const auto error = [&](const std::string& e) { errors.push_back(e); };

  // Options.
  if (options.equations == "book")
    book_ = true;
  else if (options.equations != "mf-tyre")
    error(file.path + ": option equations: expected 'mf-tyre' or 'book', found '" +
          options.equations + "'");
  if (options.limits == "clip")
    limits_ = Limits::clip;
  else if (options.limits == "warn")
    limits_ = Limits::warn;
  else if (options.limits == "off")
    limits_ = Limits::off;
  else
    error(file.path + ": option limits: expected 'clip', 'warn' or 'off', found '" +
          options.limits + "'");
  if (!options.alpha_star.empty() && options.alpha_star != "tan" && options.alpha_star != "plain")
    error(file.path + ": option alpha_star: expected 'tan' or 'plain', found '" +
          options.alpha_star + "'");
  if (options.turn_slip)
    error(file.path +
          ": turn slip is not modelled by vsim (the [TURNSLIP_COEFFICIENTS] are accepted but "
          "not used): evaluate without turn slip");
  if (!(options.pressure >= 0.0) || !std::isfinite(options.pressure))
    error(file.path + ": option pressure: expected a positive pressure in Pa, found " +
          number_text(options.pressure));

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
                                  {"TIME", "second", {"SECOND", "S", "SEC"}},
                                  {"PRESSURE", "pascal", {"PASCAL", "PA"}}};
    for (const auto& u : si)
      if (const TirEntry* e = units->find(u.key))
        if (std::find(u.accepted.begin(), u.accepted.end(), upper(e->text)) == u.accepted.end())
          error(at(e->line) + "key '" + e->key + "' in [UNITS]: unit '" + e->text +
                "' is not supported; vsim reads SI .tir files only (expected '" + u.si + "')");
  }

  // Version: [MODEL] FITTYP. 5, 6, 21 and 52 are MF 5.x / PAC2002 (read as MF 5.2), 61 and 62
  // MF 6.1 and 6.2 (6.2 has the force and moment equations of 6.1). No FITTYP: a file with the
  // MF 5.2 / PAC2002 coefficient sections is read as MF 5.2.
  const TirSection* model = file.section("MODEL");
  const TirEntry* fittyp = model ? model->find("FITTYP") : nullptr;
  if (!fittyp && !file.section("LONGITUDINAL_COEFFICIENTS") &&
      !file.section("LATERAL_COEFFICIENTS")) {
    // Not a Magic Formula file at all (another tyre model's property file): one message.
    std::string what;
    for (const char* k : {"PROPERTY_FILE_FORMAT", "FUNCTION_NAME"})
      if (const TirEntry* e = model ? model->find(k) : nullptr)
        what += std::string(what.empty() ? " (" : ", ") + k + " '" + e->text + "'";
    throw std::runtime_error(file.path +
                             ": not a Magic Formula property file: it has no [MODEL] FITTYP and no "
                             "[LONGITUDINAL_COEFFICIENTS] or [LATERAL_COEFFICIENTS]" +
                             (what.empty() ? "" : what + ")") +
                             "; vsim reads MF 5.2 / PAC2002, 6.1 and 6.2 files");
  }
  if (!fittyp) {
    // PAC2002 / MF 5.2 keys: PROPERTY_FILE_FORMAT = 'PAC2002', PHY3, LGAX, LGAY, LGAZ.
    const TirSection* lat = file.section("LATERAL_COEFFICIENTS");
    const TirSection* sc = file.section("SCALING_COEFFICIENTS");
    const TirEntry* format = model ? model->find("PROPERTY_FILE_FORMAT") : nullptr;
    const bool pac2002 = (format && upper(format->text).find("PAC2002") != std::string::npos) ||
                         (lat && lat->find("PHY3")) ||
                         (sc && (sc->find("LGAX") || sc->find("LGAY") || sc->find("LGAZ")));
    if (pac2002) {
      version_ = MfVersion::mf52;
      version_note_ = "no FITTYP; the file has PAC2002 / MF 5.2 coefficients and is read as MF 5.2";
      warnings_.push_back(file.path + ": warning: " + version_note_);
    } else {
      error(at(model ? model->line : last_line) +
            "missing key 'FITTYP' in [MODEL]: expected 5, 6, 21 or 52 (MF 5.2 / PAC2002), 61 "
            "(MF 6.1) or 62 (MF 6.2)");
    }
  } else {
    double fit = -1.0;
    try {
      fit = file.number(*model, *fittyp);
    } catch (const std::exception& e) {
      error(e.what());
    }
    if (fit == 5.0 || fit == 6.0 || fit == 21.0 || fit == 52.0) {
      version_ = MfVersion::mf52;
      version_note_ = "FITTYP " + fittyp->text + ": MF 5.2 / PAC2002";
    } else if (fit == 61.0) {
      version_ = MfVersion::mf61;
      version_note_ = "FITTYP 61: MF 6.1";
    } else if (fit == 62.0) {
      version_ = MfVersion::mf62;
      version_note_ = "FITTYP 62: MF 6.2 (forces and moments of MF 6.1)";
    } else if (fit != -1.0) {
      error(at(fittyp->line) + "key 'FITTYP' in [MODEL]: Magic Formula version " + fittyp->text +
            " is not supported; expected 5, 6, 21 or 52 (MF 5.2 / PAC2002), 61 (MF 6.1) or 62 "
            "(MF 6.2)");
    }
  }
  const bool v6 = version_ != MfVersion::mf52;
  tan_alpha_ = options.alpha_star == "tan" || (options.alpha_star.empty() && book_ && v6);
  if (const TirSection* h = file.section("MDI_HEADER"))
    if (const TirEntry* v = h->find("FILE_VERSION")) {
      try {
        const double fv = file.number(*h, *v);
        if (fv < 2.0 || fv >= 4.0)
          error(at(v->line) + "key 'FILE_VERSION' in [MDI_HEADER]: version " + v->text +
                " is not supported; expected 2.x or 3.x");
      } catch (const std::exception& e) {
        error(e.what());
      }
    }

  // Every key of a known section must be a standard one; read the ones used.
  std::vector<bool> bad(kKeyCount, false);                     // given, but not a number
  std::map<std::string, std::vector<std::string>> unmodelled;  // section -> keys
  std::vector<std::string> section_order;
  const auto note_unmodelled = [&](const std::string& section, const std::string& what) {
    if (!unmodelled.count(section)) section_order.push_back(section);
    unmodelled[section].push_back(what);
  };
  for (const TirSection& s : file.sections) {
    if (s.table) {
      if (s.name == "DEFLECTION_LOAD_CURVE") continue;  // used below
      note_unmodelled(s.name, "(table)");
      continue;
    }
    const auto sec = std::find_if(known_keys().begin(), known_keys().end(),
                                  [&](const SectionKeys& k) { return s.name == k.section; });
    if (sec == known_keys().end()) continue;  // vendor sections ([GOODYEAR] ...)
    for (const TirEntry& e : s.entries) {
      const std::string key = upper(e.key);
      bool used = false, other_version = false;
      for (int i = 0; i < kKeyCount; ++i) {
        if (s.name != kKeys[i].section || key != kKeys[i].name) continue;
        if (!applies(kKeys[i].versions, version_)) {
          other_version = true;
          continue;
        }
        given_[static_cast<std::size_t>(i)] = true;  // also when not a number: one message
        try {
          c_[static_cast<std::size_t>(i)] = file.number(s, e);
        } catch (const std::exception& err) {
          error(err.what());
          bad[static_cast<std::size_t>(i)] = true;
        }
        used = true;
      }
      if (used || std::find(sec->info.begin(), sec->info.end(), key) != sec->info.end()) continue;
      if (other_version) {
        note_unmodelled(s.name, key + " (not an MF " + version_name(version_) + " key)");
        continue;
      }
      if (std::find(sec->unmodelled.begin(), sec->unmodelled.end(), key) != sec->unmodelled.end()) {
        note_unmodelled(s.name, key);
        continue;
      }
      bool elsewhere = false;
      for (const auto& k : kKeys) elsewhere = elsewhere || (key == k.name && s.name != k.section);
      error(at(e.line) + "unknown key '" + e.key + "' in [" + s.name + "]" +
            (elsewhere ? ": this key belongs in another section"
                       : ": not a Magic Formula 5.2/6.1/6.2 key"));
    }
  }
  for (int i = 0; i < kKeyCount; ++i) {
    const auto& k = kKeys[static_cast<std::size_t>(i)];
    if (given_[static_cast<std::size_t>(i)]) continue;
    c_[static_cast<std::size_t>(i)] = k.def;  // also the other version's keys: their defaults
    if (!applies(k.versions, version_)) continue;
    if (k.need == kRequired || (k.need == kRequired6 && v6)) {
      const TirSection* s = file.section(k.section);
      error(at(s ? s->line : last_line) + "missing key '" + k.name + "' in [" + k.section +
            "] (required by MF " + version_name(version_) + ")" +
            (s ? "" : "; the file has no such section"));
    }
  }
  // Combined slip: all of a group or none (none means no combined-slip reduction).
  const auto all_or_none = [&](std::initializer_list<Key> group) {
    const bool any = std::any_of(group.begin(), group.end(), [&](Key k) { return given_[k]; });
    for (Key k : group)
      if (any && !given_[k]) {
        const TirSection* s = file.section(kKeys[k].section);
        error(at(s ? s->line : last_line) + "missing key '" + kKeys[k].name + "' in [" +
              kKeys[k].section + "] (combined-slip coefficients are given)");
      }
  };
  all_or_none({RBX1, RBX2, RCX1});
  all_or_none({RBY1, RBY2, RCY1});

  // Physical checks, at the line of the offending value.
  const auto check = [&](Key k, bool ok, const char* expected) {
    if (ok || !given_[k] || bad[k]) return;
    const TirSection* s = file.section(kKeys[k].section);
    const TirEntry* e = s ? s->find(kKeys[k].name) : nullptr;
    error((e ? at(e->line) : file.path + ": ") + "key '" + kKeys[k].name + "' in [" +
          kKeys[k].section + "]: expected " + expected + ", found " + number_text(c(k)));
  };
  for (Key k : {FNOMIN, UNLOADED_RADIUS, PCX1, PCY1, LFZO})
    check(k, c(k) > 0.0, "a positive value");
  check(PKY2, c(PKY2) != 0.0, "a non-zero value");
  check(PKY4, c(PKY4) != 0.0, "a non-zero value");
  check(NOMPRES, c(NOMPRES) > 0.0, "a positive pressure (Pa)");
  check(LONGVL, c(LONGVL) > 0.0, "a positive speed (m/s)");
  for (auto [lo, hi] :
       {std::pair{PRESMIN, PRESMAX}, std::pair{FZMIN, FZMAX}, std::pair{KPUMIN, KPUMAX},
        std::pair{ALPMIN, ALPMAX}, std::pair{CAMMIN, CAMMAX}})
    if (given_[lo] && given_[hi]) check(hi, c(hi) >= c(lo), "at least the minimum of the range");

  // Inflation pressure: the option, else INFLPRES, else none (dpi = 0).
  pressure_ = options.pressure > 0.0 ? options.pressure : given_[INFLPRES] ? c(INFLPRES) : 0.0;
  if (options.pressure > 0.0 && !given_[NOMPRES])
    error(file.path +
          ": option pressure: the file has no NOMPRES in [OPERATING_CONDITIONS], so its "
          "coefficients have no pressure dependence to evaluate");
  if (given_[NOMPRES] && pressure_ > 0.0) dpi_ = (pressure_ - c(NOMPRES)) / c(NOMPRES);

  // Vertical stiffness: the deflection-load curve's slope at FNOMIN, else VERTICAL_STIFFNESS.
  if (const TirSection* curve = file.section("DEFLECTION_LOAD_CURVE"); curve && curve->table) {
    std::vector<std::pair<double, double>> pts;  // (deflection, load)
    for (const TirRow& r : curve->rows) {
      if (r.values.empty()) continue;
      if (r.values.size() != 2)
        error(at(r.line) +
              "row of [DEFLECTION_LOAD_CURVE]: expected 2 numbers (deflection, "
              "load), found " +
              std::to_string(r.values.size()));
      else
        pts.emplace_back(r.values[0], r.values[1]);
    }
    bool increasing = pts.size() >= 2;
    for (std::size_t i = 1; i < pts.size(); ++i)
      increasing =
          increasing && pts[i].first > pts[i - 1].first && pts[i].second > pts[i - 1].second;
    if (!increasing) {
      error(at(curve->line) +
            "[DEFLECTION_LOAD_CURVE]: expected at least two rows with the deflection and the "
            "load both increasing");
    } else {
      std::size_t i = 1;
      while (i + 1 < pts.size() && pts[i].second < c(FNOMIN)) ++i;
      vertical_stiffness_ = (pts[i].second - pts[i - 1].second) / (pts[i].first - pts[i - 1].first);
      stiffness_source_ = "[DEFLECTION_LOAD_CURVE] slope at FNOMIN";
    }
  } else if (c(VERTICAL_STIFFNESS) > 0.0) {
    vertical_stiffness_ = c(VERTICAL_STIFFNESS);
    stiffness_source_ = "VERTICAL_STIFFNESS";
  }

  if (!errors.empty()) {
    // In the order of the file: by line number ("path:LINE: "), the file-wide ones last.
    const auto line_of = [&](const std::string& e) {
      const std::size_t p = file.path.size();
      if (e.compare(0, p, file.path) != 0 || e.size() <= p + 1 || e[p] != ':' ||
          !std::isdigit(static_cast<unsigned char>(e[p + 1])))
        return 1 << 30;
      return std::atoi(e.c_str() + p + 1);
    };
    std::stable_sort(errors.begin(), errors.end(), [&](const std::string& a, const std::string& b) {
      return line_of(a) < line_of(b);
    });
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "\n") + e;
    throw std::runtime_error(all);
  }

  // The one warning: what is accepted but not modelled.
  if (!section_order.empty()) {
    std::string w = file.path + ": warning: accepted, not modelled by vsim:";
    for (const auto& s : section_order) {
      std::string keys;
      for (const auto& k : unmodelled[s]) keys += " " + k;
      w += " [" + s + "]" + keys + ";";
      accepted_.push_back("[" + s + "]" + keys);
    }
    w.back() = ' ';
    while (!w.empty() && w.back() == ' ') w.pop_back();
    warnings_.push_back(w);
  }

  ptx_ = given_[PTX1] && c(PTX1) > 0.0;  // a file's PTX1 = 0 means "not fitted"
  pty_ = given_[PTY1] && c(PTY1) > 0.0;
  if (ptx_ && !v6) {
    relaxation_source_ = "PTX/PTY";
  } else if (v6 && c(LONGITUDINAL_STIFFNESS) > 0.0 && c(LATERAL_STIFFNESS) > 0.0) {
    carcass_relaxation_ = true;
    relaxation_source_ = "carcass stiffness";
  } else if (ptx_ || pty_) {
    relaxation_source_ = "PTX/PTY";
  } else {
    relaxation_source_ = "default";
  }
}

std::string_view MagicFormulaTyre::type() const {
  return version_ == MfVersion::mf52 ? "mf52" : version_ == MfVersion::mf61 ? "mf61" : "mf62";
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

// K_y alpha / Fz, written so that it is finite as Fz -> 0 (4.E25; the book's MF 5.2: PKY4 = 2,
// no PKY5).
double MagicFormulaTyre::kya_per_fz(double fz, double dfz, double dpi, double g) const {
  (void)dfz;
  const double fz0 = c(FNOMIN) * c(LFZO);
  if (version_ == MfVersion::mf52 && book_) {
    const double x = fz / (c(PKY2) * fz0);
    return 2.0 * c(PKY1) / (c(PKY2) * (1.0 + x * x)) * (1.0 - c(PKY3) * std::abs(g)) * c(LKY);
  }
  const double den = nonzero((c(PKY2) + c(PKY5) * g * g) * (1.0 + c(PPY2) * dpi));
  const double x = fz / (den * fz0);
  return c(PKY1) * (1.0 + c(PPY1) * dpi) * (1.0 - c(PKY3) * std::abs(g)) *
         sin_n_atan_over_x(c(PKY4), x) / den * c(LKY);
}

MagicFormulaTyre::Limited MagicFormulaTyre::limit(const SlipInput& in) const {
  const double fz0 = c(FNOMIN) * c(LFZO);
  Limited l;
  const double fz = std::min(in.fz, kMaxLoadFactor * fz0);
  l.fz = l.fz_low = l.fz_free = fz;
  l.kappa = l.kappa_free = std::clamp(in.kappa, -1e6, 1e6);
  // tan(alpha) turns at +-pi/2: the book's and the alpha* = tan forms stop there.
  l.alpha = book_ || tan_alpha_
                ? std::clamp(in.alpha, -std::numbers::pi / 2.0, std::numbers::pi / 2.0)
                : in.alpha;
  l.gamma = in.gamma;
  l.vx = in.vx;
  double p = in.pressure > 0.0 && given_[NOMPRES] ? in.pressure : pressure_;
  if (limits_ != Limits::off) {
    const auto range = [&](Key lo, Key hi, double& v) {
      if (given_[lo]) v = std::max(v, c(lo));
      if (given_[hi]) v = std::min(v, c(hi));
    };
    if (given_[FZMAX]) l.fz = l.fz_low = std::min(l.fz, c(FZMAX));
    if (given_[FZMIN]) l.fz_low = std::max(l.fz_low, c(FZMIN));
    range(KPUMIN, KPUMAX, l.kappa);
    range(ALPMIN, ALPMAX, l.alpha);
    range(CAMMIN, CAMMAX, l.gamma);
    if (p > 0.0) range(PRESMIN, PRESMAX, p);
    if (limits_ == Limits::warn) {
      static std::atomic<int> reported{0};  // a few warnings per run, not one per evaluation
      if (reported.load(std::memory_order_relaxed) < 5) {
        const auto what = clipped(in);
        if (!what.empty() && reported.fetch_add(1, std::memory_order_relaxed) < 5) {
          std::string s;
          for (const auto& w : what) s += (s.empty() ? "" : ", ") + w;
          std::cerr << source_
                    << ": warning: outside the validity range, evaluated at the limit: " << s
                    << "\n";
        }
      }
    }
  }
  if (given_[NOMPRES] && p > 0.0) {
    l.dpi = (p - c(NOMPRES)) / c(NOMPRES);
    l.p_ratio = p / c(NOMPRES);
  }
  return l;
}

std::vector<std::string> MagicFormulaTyre::clipped(const SlipInput& in) const {
  std::vector<std::string> r;
  if (limits_ == Limits::off) return r;
  const auto out = [&](const char* name, double v, Key lo, Key hi) {
    if (given_[lo] && v < c(lo))
      r.push_back(std::string(name) + " " + number_text(v) + " < " + kKeys[lo].name + " " +
                  number_text(c(lo)));
    if (given_[hi] && v > c(hi))
      r.push_back(std::string(name) + " " + number_text(v) + " > " + kKeys[hi].name + " " +
                  number_text(c(hi)));
  };
  if (in.fz > 0.0) out("fz", in.fz, FZMIN, FZMAX);
  out("slip", in.kappa, KPUMIN, KPUMAX);
  out("slip_angle", in.alpha, ALPMIN, ALPMAX);
  out("camber", in.gamma, CAMMIN, CAMMAX);
  const double p = in.pressure > 0.0 && given_[NOMPRES] ? in.pressure : pressure_;
  if (p > 0.0) out("pressure", p, PRESMIN, PRESMAX);
  return r;
}

double MagicFormulaTyre::inflation_pressure() const {
  if (!given_[NOMPRES]) return 0.0;
  return pressure_ > 0.0 ? pressure_ : c(NOMPRES);
}

double MagicFormulaTyre::pressure_used(double pressure) const {
  if (!(pressure > 0.0) || !given_[NOMPRES]) return pressure_;
  double p = pressure;
  if (limits_ != Limits::off) {
    if (given_[PRESMIN]) p = std::max(p, c(PRESMIN));
    if (given_[PRESMAX]) p = std::min(p, c(PRESMAX));
  }
  return p;
}

double MagicFormulaTyre::dpi_at(double pressure) const {
  if (!(pressure > 0.0) || !given_[NOMPRES]) return dpi_;  // the characteristic's own
  const double p = pressure_used(pressure);
  return (p - c(NOMPRES)) / c(NOMPRES);
}

TyreForces MagicFormulaTyre::forces(const SlipInput& in) const {
  if (!(in.fz > 0.0)) return {};  // lift-off (or NaN): no contact forces
  const Limited l = limit(in);
  TyreForces f = book_ ? forces_book(l) : forces_mftyre(l);
  moments_x_y(l, f);
  return f;
}

// The book's forms (Pacejka 2012, 4.E1-4.E78; MF 5.2 as in the 2nd ed.), equations = "book".
TyreForces MagicFormulaTyre::forces_book(const Limited& in) const {
  const double fz = in.fz;
  const bool v61 = version_ != MfVersion::mf52;
  const double pi = std::numbers::pi;
  const double fz0 = c(FNOMIN) * c(LFZO);  // 4.E1
  const double dfz = (fz - fz0) / fz0;     // 4.E2a
  const double dpi = in.dpi;               // 4.E2b
  const double kappa = in.kappa;
  const double alpha = in.alpha;
  const double a = tan_alpha_ ? std::tan(alpha) : alpha;  // 4.E3: alpha* = tan(alpha)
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
    const double kyg0 = (c(PKY6) + c(PKY7) * dfz) * (1.0 + c(PPY5) * dpi) * c(LKYC);     // 4.E30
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
  return {fx, fy, mz, 0.0, 0.0};
}

// TNO MF-Tyre (equations = "mf-tyre"): Besselink, Schmeitz and Pacejka 2010 (A-numbers) where
// it departs from the book (4.E-numbers), as MFeval reproduces TNO's solver.
TyreForces MagicFormulaTyre::forces_mftyre(const Limited& in) const {
  const double fz = in.fz;
  const bool v6 = version_ != MfVersion::mf52;
  const double pi = std::numbers::pi;
  const double fz0 = c(FNOMIN) * c(LFZO);  // 4.E1
  const double dfz = (fz - fz0) / fz0;     // 4.E2a
  const double dpi = in.dpi;               // 4.E2b
  const double kappa = in.kappa;
  const double alpha = in.alpha;
  // No alpha* / gamma* substitution unless alpha_star = tan (then 4.E3, 4.E4).
  const double a = tan_alpha_ ? std::tan(alpha) * sgn(in.vx) : alpha;
  const double g = tan_alpha_ ? std::sin(in.gamma) : in.gamma;  // gamma*
  // MF 5.2 scales the camber per direction (LGAX/LGAY/LGAZ, 1 when absent).
  const double gx = v6 ? g : g * c(LGAX);
  const double gy = v6 ? g : g * c(LGAY);
  const double gz = v6 ? g : g * c(LGAZ);
  const double gzp = v6 ? in.gamma : in.gamma * c(LGAZ);  // plain gamma of A56, A58, A60
  // 4.E8 with A_mu = 1: lambda'_mu = lambda_mu.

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
  const double svx = fz * (c(PVX1) + c(PVX2) * dfz) * c(LVX) * c(LMUX);
  const double bxk = bx * kx;
  const double fx0 = fz * mux * std::sin(cx * std::atan(bxk - ex * (bxk - std::atan(bxk)))) + svx;

  // Lateral force, pure slip (4.E19-4.E30), at camber gy; also at zero camber for the trail.
  struct Lateral {
    double kya, shy, svy, muy, by, cy, fy0;
  };
  const auto lateral = [&](double gam) {
    Lateral r{};
    r.kya = kya_per_fz(fz, dfz, dpi, gam);                                    // Kya / Fz, 4.E25
    const double svyg = (c(PVY3) + c(PVY4) * dfz) * gam * c(LKYC) * c(LMUY);  // / Fz, 4.E28
    if (v6) {
      const double kyg0 = (c(PKY6) + c(PKY7) * dfz) * (1.0 + c(PPY5) * dpi) * c(LKYC);  // 4.E30
      r.shy = (c(PHY1) + c(PHY2) * dfz) * c(LHY) + (kyg0 * gam - svyg) / nonzero(r.kya);
    } else {
      r.shy = (c(PHY1) + c(PHY2) * dfz) * c(LHY) + c(PHY3) * gam * c(LKYC);
    }
    r.svy = (c(PVY1) + c(PVY2) * dfz) * c(LVY) * c(LMUY) + svyg;  // / Fz, 4.E29
    const double ay = a + r.shy;
    r.cy = c(PCY1) * c(LCY);
    r.muy = (c(PDY1) + c(PDY2) * dfz) * (1.0 + c(PPY3) * dpi + c(PPY4) * dpi * dpi) *
            (1.0 - c(PDY3) * gam * gam) * c(LMUY);
    const double ey = std::min(
        1.0, (c(PEY1) + c(PEY2) * dfz) *
                 (1.0 + c(PEY5) * gam * gam - (c(PEY3) + c(PEY4) * gam) * sgn(ay)) * c(LEY));
    r.by = r.kya / nonzero(r.cy * r.muy);
    const double bya = r.by * ay;
    r.fy0 = fz * r.muy * std::sin(r.cy * std::atan(bya - ey * (bya - std::atan(bya)))) + fz * r.svy;
    if (tan_alpha_ && in.vx < 0.0) r.fy0 = -r.fy0;
    return r;
  };
  const Lateral lat = lateral(gy);
  const Lateral lat0 = lateral(0.0);

  // Combined slip (4.E50-4.E67).
  const double shxa = c(RHX1);
  const double bxa = (c(RBX1) + c(RBX3) * gx * gx) * std::cos(std::atan(c(RBX2) * kappa)) * c(LXAL);
  const double exa = std::min(1.0, c(REX1) + c(REX2) * dfz);
  const double gxa =
      weight(bxa, c(RCX1), exa, a + shxa) / std::max(1e-9, weight(bxa, c(RCX1), exa, shxa));
  const double fx = gxa * fx0;

  const double shyk = c(RHY1) + c(RHY2) * dfz;
  const double byk =
      (c(RBY1) + c(RBY4) * gy * gy) * std::cos(std::atan(c(RBY2) * (a - c(RBY3)))) * c(LYKA);
  const double eyk = std::min(1.0, c(REY1) + c(REY2) * dfz);
  const double gyk =
      weight(byk, c(RCY1), eyk, kappa + shyk) / std::max(1e-9, weight(byk, c(RCY1), eyk, shyk));
  const auto svyk_of = [&](double muy) {  // 4.E66, 4.E67
    return muy * fz * (c(RVY1) + c(RVY2) * dfz + c(RVY3) * gy) * std::cos(std::atan(c(RVY4) * a)) *
           std::sin(c(RVY5) * std::atan(c(RVY6) * kappa)) * c(LVYKA);
  };
  const double fy = gyk * lat.fy0 + svyk_of(lat.muy);

  // Aligning moment: -t Fy' + Mzr + s Fx (4.E71). The trail's and the residual moment's load
  // is at least FZMIN (fz_low).
  const double r0 = c(UNLOADED_RADIUS);
  const double sgn_vx = sgn(in.vx);
  const double cos_a = std::cos(alpha);  // cos'(alpha) = Vcx / Vc
  const double sht = c(QHZ1) + c(QHZ2) * dfz + (c(QHZ3) + c(QHZ4) * dfz) * gz;  // 4.E35
  const double at = a + sht;
  const double bt = (c(QBZ1) + c(QBZ2) * dfz + c(QBZ3) * dfz * dfz) *
                    (1.0 + c(QBZ4) * gzp + c(QBZ5) * std::abs(gzp)) * c(LKY) / c(LMUY);  // A58
  const double ct = c(QCZ1);
  const double dt = (c(QDZ1) + c(QDZ2) * dfz) * (1.0 - c(PPZ1) * dpi) *
                    (1.0 + c(QDZ3) * gzp + c(QDZ4) * gzp * gzp) * in.fz_low * (r0 / fz0) * c(LTR) *
                    sgn_vx;  // A60
  const double et =
      std::min(1.0, (c(QEZ1) + c(QEZ2) * dfz + c(QEZ3) * dfz * dfz) *
                        (1.0 + (c(QEZ4) + c(QEZ5) * gz) * (2.0 / pi) * std::atan(bt * ct * at)));
  const double kya_fz = lat.kya * fz;
  const double kya_p = kya_fz + 1e-6 * sgn(kya_fz);   // 4.E39
  const double shf = lat.shy + lat.svy * fz / kya_p;  // 4.E38
  const double ar = a + shf;
  const double br = c(QBZ9) * c(LKY) / c(LMUY) + c(QBZ10) * lat.by * lat.cy;
  const double dr =
      in.fz_low * r0 *
      ((c(QDZ6) + c(QDZ7) * dfz) * c(LRES) + ((c(QDZ8) + c(QDZ9) * dfz) * (1.0 + c(PPZ2) * dpi) +
                                              (c(QDZ10) + c(QDZ11) * dfz) * std::abs(gz)) *
                                                 gz * c(LKZC)) *
      c(LMUY) * sgn_vx * std::cos(a);  // 4.E47
  // Equivalent slip angles (A54, A55): atan(sqrt(tan^2 alpha + (Kx/Kya)^2 kappa^2)).
  const double kk = kxk * fz / kya_p * kappa;
  const double at_eq = std::atan(std::sqrt(std::tan(at) * std::tan(at) + kk * kk)) * sgn(at);
  const double ar_eq = std::atan(std::sqrt(std::tan(ar) * std::tan(ar) + kk * kk)) * sgn(ar);
  const double t = dt * weight(bt, ct, et, at_eq) * cos_a * c(LFZO);  // 4.E73, times LFZO
  const double mzr = dr * std::cos(std::atan(br * ar_eq));            // 4.E75
  const double s =
      r0 * (c(SSZ1) + c(SSZ2) * (fy / c(FNOMIN)) + (c(SSZ3) + c(SSZ4) * dfz) * gzp) * c(LS);  // A56
  // The trail acts on the lateral force without camber (6.x, 4.E74) or without the
  // kappa-induced shift (5.2, whose shift uses the zero-camber friction).
  const double fy_trail = v6 ? gyk * lat0.fy0 : fy - svyk_of(lat0.muy);
  const double mz = -t * fy_trail + mzr + s * fx;
  return {fx, fy, mz, 0.0, 0.0};
}

// Overturning moment (Besselink et al.'s draft eq. 49, which matches TNO) and rolling
// resistance moment (A48; MF 5.2: the MF-Tyre 5.2 form), both as MFeval evaluates them.
void MagicFormulaTyre::moments_x_y(const Limited& in, TyreForces& f) const {
  const double r0 = c(UNLOADED_RADIUS), fz0 = c(FNOMIN);
  const double g = in.gamma;
  // Below FZMIN the moments fade with the load (MF-Tyre's low-load behaviour).
  double fz = in.fz;
  if (given_[FZMIN] && fz < c(FZMIN)) fz = fz * (fz / c(FZMIN)) * (fz / c(FZMIN));
  f.mx = r0 * fz * c(LMX) *
             (c(QSX1) * c(LVMX) - c(QSX2) * g * (1.0 + c(PPMX1) * in.dpi) -
              c(QSX12) * g * std::abs(g) + c(QSX3) * f.fy / fz0 +
              c(QSX4) * std::cos(c(QSX5) * std::atan(std::pow(c(QSX6) * fz / fz0, 2))) *
                  std::sin(c(QSX7) * g + c(QSX8) * std::atan(c(QSX9) * f.fy / fz0)) +
              c(QSX10) * std::atan(c(QSX11) * fz / fz0) * g) +
         r0 * f.fy * c(LMX) * (c(QSX13) + c(QSX14) * std::abs(g));

  double fzr = in.fz_free;
  if (given_[FZMIN] && fzr < c(FZMIN)) fzr = fzr * fzr / c(FZMIN);
  const double v = in.vx / c(LONGVL);
  double my = 0.0;
  if (version_ == MfVersion::mf52) {
    my = -r0 * fzr * c(LMY) *
         (c(QSY1) + c(QSY2) * f.fx / fz0 + c(QSY3) * std::abs(v) + c(QSY4) * std::pow(v, 4));
  } else {
    my = -r0 * fz0 * c(LMY) *
         (c(QSY1) + c(QSY2) * f.fx / fz0 + c(QSY3) * std::abs(v) + c(QSY4) * std::pow(v, 4) +
          (c(QSY5) + c(QSY6) * fzr / fz0) * g * g) *
         std::pow(fzr / fz0, c(QSY7)) * std::pow(in.p_ratio, c(QSY8));
  }
  if (in.vx < 0.0) my = -my;
  // Towards a locked wheel (kappa -> -1) the moment fades and turns (MF-Tyre's low-speed
  // form), and it is zero at standstill.
  const double k = in.kappa_free;
  const double high = c(VXLOW) / std::max(std::abs(in.vx), 1e-300) - 1.0;
  const double low = -1.0 - c(VXLOW) - high;
  if (k >= low && k <= high) my *= std::sin(std::numbers::pi / 2.0 * (k + 1.0) / (high + 1.0));
  if (k < low) my = -my;
  if (in.vx == 0.0) my = 0.0;
  f.my = my;
}

double MagicFormulaTyre::relaxation_length_x(double fz, double pressure) const {
  const double dpi = dpi_at(pressure);
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double f = std::clamp(fz, 0.0, kMaxLoadFactor * fz0);
  const double dfz = (f - fz0) / fz0;
  double sigma = c(UNLOADED_RADIUS);
  if (carcass_relaxation_) {
    sigma = f * kx_per_fz(dfz, dpi) / c(LONGITUDINAL_STIFFNESS);
  } else if (ptx_) {  // MF 5.2: sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0 / Fz0'
    sigma = f * (c(PTX1) + c(PTX2) * dfz) * std::exp(-c(PTX3) * dfz) * c(UNLOADED_RADIUS) / fz0 *
            c(LSGKP);
  }
  return std::max(kMinRelaxationLength, sigma);
}

double MagicFormulaTyre::relaxation_length_y(double fz, double pressure) const {
  const double dpi = dpi_at(pressure);
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double f = std::clamp(fz, 0.0, kMaxLoadFactor * fz0);
  const double dfz = (f - fz0) / fz0;
  double sigma = c(UNLOADED_RADIUS);
  if (carcass_relaxation_) {
    sigma = std::abs(f * kya_per_fz(f, dfz, dpi, 0.0)) / c(LATERAL_STIFFNESS);
  } else if (pty_ && c(PTY2) != 0.0) {  // sigma_alpha = PTY1 sin(2 atan(Fz/(PTY2 Fz0'))) R0
    sigma = c(PTY1) * std::sin(2.0 * std::atan(f / (c(PTY2) * fz0))) * c(UNLOADED_RADIUS) *
            c(LFZO) * c(LSGAL);
  }
  return std::max(kMinRelaxationLength, sigma);
}

double MagicFormulaTyre::longitudinal_slip_stiffness(double load, double pressure) const {
  if (!(load > 0.0)) return 0.0;
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double fz = std::min(load, kMaxLoadFactor * fz0);
  return fz * kx_per_fz((fz - fz0) / fz0, dpi_at(pressure));
}

double MagicFormulaTyre::cornering_stiffness(double load, double pressure) const {
  if (!(load > 0.0)) return 0.0;
  const double fz0 = c(FNOMIN) * c(LFZO);
  const double fz = std::min(load, kMaxLoadFactor * fz0);
  return fz * kya_per_fz(fz, (fz - fz0) / fz0, dpi_at(pressure), 0.0);
}

std::string MagicFormulaTyre::check_report() const {
  std::ostringstream o;
  o << source_ << ": Magic Formula " << version_name(version_) << " (" << version_note_ << ")\n";
  o << "  equations: " << (book_ ? "book" : "mf-tyre")
    << ", alpha_star: " << (tan_alpha_ ? "tan" : "plain") << ", limits: "
    << (limits_ == Limits::clip   ? "clip"
        : limits_ == Limits::warn ? "warn"
                                  : "off")
    << "\n";
  if (pressure_ > 0.0)
    o << "  pressure: " << number_text(pressure_) << " Pa"
      << (given_[NOMPRES] ? " (NOMPRES " + number_text(c(NOMPRES)) + " Pa)" : "") << "\n";
  std::string used, defaulted;
  for (int i = 0; i < kKeyCount; ++i) {
    if (!applies(kKeys[i].versions, version_)) continue;
    if (book_ ? kKeys[i].name == std::string_view("QBZ4") && version_ != MfVersion::mf52
              : kKeys[i].name == std::string_view("QBZ6"))
      continue;
    (given_[i] ? used : defaulted) += std::string(" ") + kKeys[i].name;
  }
  o << "  used:" << used << "\n";
  o << "  not in the file (defaults: 1 for scaling factors, 0 otherwise):" << defaulted << "\n";
  if (book_ && version_ != MfVersion::mf52 && given_[QBZ4])
    o << "  accepted, not used by the book's equations: [ALIGNING_COEFFICIENTS] QBZ4\n";
  if (!book_ && given_[QBZ6])
    o << "  accepted, not used by MF-Tyre's equations: [ALIGNING_COEFFICIENTS] QBZ6\n";
  for (const auto& a : accepted_) o << "  accepted, not modelled: " << a << "\n";
  if (!stiffness_source_.empty())
    o << "  vertical stiffness: " << number_text(vertical_stiffness_) << " N/m ("
      << stiffness_source_ << ")\n";
  o << "  relaxation lengths: " << relaxation_source_ << "\n";
  std::string ranges;
  for (auto [lo, hi] :
       {std::pair{FZMIN, FZMAX}, std::pair{KPUMIN, KPUMAX}, std::pair{ALPMIN, ALPMAX},
        std::pair{CAMMIN, CAMMAX}, std::pair{PRESMIN, PRESMAX}}) {
    if (given_[lo]) ranges += std::string(" ") + kKeys[lo].name + " " + number_text(c(lo));
    if (given_[hi]) ranges += std::string(" ") + kKeys[hi].name + " " + number_text(c(hi));
  }
  o << "  validity ranges" << (limits_ == Limits::off ? " (not applied)" : "") << ":"
    << (ranges.empty() ? " none in the file" : ranges) << "\n";
  return o.str();
}

std::unique_ptr<MagicFormulaTyre> load_tir_tyre(const std::string& path,
                                                const TyreOptions& options) {
  return std::make_unique<MagicFormulaTyre>(read_tir(path), options);
}

}  // namespace vsim::tyres
