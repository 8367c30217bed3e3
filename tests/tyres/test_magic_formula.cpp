// Magic Formula 6.1 / 5.2 from .tir files against hand evaluations of the equations with the
// shipped file's coefficients: MF-Tyre's (the default; alpha used as given) and the book's
// (Pacejka, Tyre and Vehicle Dynamics, 3rd ed., 4.E1-4.E78; equations = "book"). The literal
// expected values are MFeval 4.0's (useMode 111; 121 for the book's alpha* = tan alpha) for the
// default and the earlier independent Python evaluation of the book's equations for "book".
// tests/tyres/test_mfeval_reference.cpp checks many more points against MFeval.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "vsim/tyres/magic_formula.hpp"
#include "vsim/tyres/tir.hpp"
#include "vsim/tyres/tyre.hpp"

namespace {

using vsim::tyres::MagicFormulaTyre;
using vsim::tyres::make_tyre;
using vsim::tyres::parse_tir;
using vsim::tyres::SlipInput;
using vsim::tyres::TyreForces;

const std::string kExample = std::string(VSIM_SOURCE_DIR) + "/tyres/data/example_205_60R15.tir";

TyreForces eval(const vsim::tyres::TyreModel& t, double fz, double kappa, double alpha,
                double gamma = 0.0) {
  SlipInput in;
  in.fz = fz;
  in.kappa = kappa;
  in.alpha = alpha;
  in.gamma = gamma;
  in.vx = 15.0;
  return t.forces(in);
}

// The weighting function cos(C atan(B x - E (B x - atan(B x)))), here with E = 0 (the example
// file has no REX/REY): cos(C atan(B x)).
double w0(double b, double c, double x) {
  return std::cos(c * std::atan(b * x));
}

TEST(MagicFormulaTir, ExampleFileLoads) {
  const auto t = make_tyre(kExample);
  EXPECT_EQ(t->type(), "mf61");
  EXPECT_EQ(t->source(), kExample);
  EXPECT_EQ(t->unloaded_radius(), 0.313);
}

// Point 1: Fz = Fz0 = 4000 N (dfz = 0), kappa = 0.05, alpha = 0, gamma = 0.
TEST(MagicFormulaTir, LongitudinalForceByHand) {
  const auto t = make_tyre(kExample);
  // SHx = PHX1 + PHX2 dfz = -0.002; kappa_x = 0.05 - 0.002 = 0.048.
  const double kx = 0.048;
  // Dx = PDX1 Fz = 1.210 * 4000; Cx = PCX1 = 1.685; Ex = PEX1 = 0.344 (PEX4 = 0).
  const double Dx = 1.210 * 4000.0, Cx = 1.685, Ex = 0.344;
  // Kx = Fz PKX1 exp(0) = 4000 * 21.51; Bx = Kx / (Cx Dx).
  const double Bx = 4000.0 * 21.51 / (Cx * Dx);
  const double Fx0 = Dx * std::sin(Cx * std::atan(Bx * kx - Ex * (Bx * kx - std::atan(Bx * kx))));
  // alpha = 0: G_x alpha = cos(..(0 + RHX1))/cos(..(RHX1)) = 1.
  const TyreForces f = eval(*t, 4000.0, 0.05, 0.0);
  EXPECT_NEAR(f.fx, Fx0, 1e-9 * Dx);
  EXPECT_NEAR(f.fx, 3377.61565, 1e-4);  // the same point, by a separate Python script
}

// Point 2: Fz = 3000 N (dfz = -0.25), kappa = 0, alpha = 0.05 rad, gamma = 0.
TEST(MagicFormulaTir, LateralForceAndAligningMomentByHand) {
  const auto t = make_tyre(kExample);
  const double dfz = -0.25, a = 0.05;  // MF-Tyre: alpha as given (no alpha* = tan alpha)
  // SHy = PHY1 + PHY2 dfz = 0.003 + 0.00025; SVy = Fz (PVY1 + PVY2 dfz) = 3000 * 0.051.
  const double shy = 0.003 + (-0.001) * dfz, svy = 3000.0 * (0.045 + (-0.024) * dfz);
  const double ay = a + shy;
  // Kya = PKY1 Fz0 sin(PKY4 atan(Fz / (PKY2 Fz0))).
  const double Kya = -14.95 * 4000.0 * std::sin(2.0 * std::atan(3000.0 / (2.130 * 4000.0)));
  const double muy = -0.990 + 0.145 * dfz, Dy = muy * 3000.0, Cy = 1.193;
  // Ey = (PEY1 + PEY2 dfz)(1 - PEY3 sgn(alpha_y)), alpha_y > 0.
  const double Ey = (-1.003 + (-0.537) * dfz) * (1.0 - (-0.083));
  const double By = Kya / (Cy * Dy);
  const double Fy0 =
      Dy * std::sin(Cy * std::atan(By * ay - Ey * (By * ay - std::atan(By * ay)))) + svy;
  // kappa = 0: G_y kappa = 1 and SVy kappa = DVy kappa sin(RVY5 atan(0)) = 0.
  const TyreForces f = eval(*t, 3000.0, 0.0, 0.05);
  EXPECT_NEAR(f.fy, Fy0, 1e-9 * 4000.0);
  EXPECT_LT(f.fy, 0.0);  // ISO: a positive slip angle pushes the tyre to the right
  EXPECT_NEAR(f.fy, -1666.909378672201, 1e-4);  // MFeval; -1668.048343 with alpha* = tan

  // Fx at kappa = 0 is the shift's: kappa_x = SHx = -0.002 + 0.002 dfz, reduced by G_x alpha.
  const double kx = -0.002 + 0.002 * dfz;
  const double Dx = (1.210 - 0.037 * dfz) * 3000.0, Cx = 1.685;
  const double Ex = 0.344 + 0.095 * dfz - 0.020 * dfz * dfz;
  const double Bx = 3000.0 * (21.51 - 0.163 * dfz) * std::exp(0.245 * dfz) / (Cx * Dx);
  const double Fx0 = Dx * std::sin(Cx * std::atan(Bx * kx - Ex * (Bx * kx - std::atan(Bx * kx))));
  // G_x alpha with B = RBX1 cos(atan(RBX2 * 0)) = 12.35, C = RCX1, shift RHX1 = 0.007.
  const double Fx = Fx0 * w0(12.35, 1.092, a + 0.007) / w0(12.35, 1.092, 0.007);
  EXPECT_NEAR(f.fx, Fx, 1e-9 * 4000.0);

  // Mz = -t Fy + Mzr + s Fx (kappa = 0, so the equivalent slip angles are the plain ones).
  const double at = a + 0.007 + (-0.002) * dfz;  // SHt = QHZ1 + QHZ2 dfz
  const double Bt = 8.964 + (-1.106) * dfz + (-0.842) * dfz * dfz, Ct = 1.180;
  const double Dt = 3000.0 * (0.313 / 4000.0) * (0.100 + (-0.001) * dfz);
  const double Et = (-1.609 + (-0.359) * dfz) *
                    (1.0 + 0.174 * (2.0 / std::numbers::pi) * std::atan(Bt * Ct * at));
  const double trail =
      Dt * std::cos(Ct * std::atan(Bt * at - Et * (Bt * at - std::atan(Bt * at)))) * std::cos(0.05);
  const double ar = a + shy + svy / Kya;  // SHf = SHy + SVy / Kya
  const double Mzr = 3000.0 * 0.313 * (-0.008) * std::cos(0.05) * std::cos(std::atan(18.47 * ar));
  const double s = 0.313 * (0.043 + 0.001 * Fy0 / 4000.0);
  EXPECT_NEAR(f.mz, -trail * Fy0 + Mzr + s * Fx, 1e-9 * 1000.0);
  EXPECT_NEAR(f.mz, 24.40170076321863, 1e-5);  // MFeval; 24.4153447 with alpha* = tan
  EXPECT_GT(f.mz, 0.0);                        // aligning: turns the wheel towards its velocity
}

// Point 3: combined slip, Fz = 5000 N, kappa = -0.1, alpha = -0.03, and Fz = 4000 N,
// kappa = 0.2, alpha = 0.1. MF-Tyre (default): MFeval 4.0's values (useMode 111). The book's
// equations: the Python script that evaluates 4.E1-4.E78 independently of the C++ code (its Fx
// and Fy are MFeval's with alpha* = tan alpha, useMode 121, to 1e-9; its Mz is the book's,
// which MF-Tyre's differs from by the equivalent slip angle and the trail terms).
TEST(MagicFormulaTir, CombinedSlipMatchesIndependentEvaluation) {
  const auto t = make_tyre(kExample);
  TyreForces f = eval(*t, 5000.0, -0.1, -0.03);
  EXPECT_NEAR(f.fx, -5749.094553492693, 1e-4);
  EXPECT_NEAR(f.fy, 1229.739968159379, 1e-4);
  EXPECT_NEAR(f.mz, -85.00443901123577, 1e-5);
  f = eval(*t, 4000.0, 0.2, 0.1);
  EXPECT_NEAR(f.fx, 4032.528898729442, 1e-4);
  EXPECT_NEAR(f.fy, -1852.939626039011, 1e-4);
  EXPECT_NEAR(f.mz, 45.53096738388134, 1e-5);

  vsim::tyres::TyreOptions book;
  book.equations = "book";
  const auto b = make_tyre(kExample, book);
  f = eval(*b, 5000.0, -0.1, -0.03);
  EXPECT_NEAR(f.fx, -5748.99767, 1e-4);
  EXPECT_NEAR(f.fy, 1230.135762, 1e-4);
  EXPECT_NEAR(f.mz, -84.58747385, 1e-5);
  f = eval(*b, 4000.0, 0.2, 0.1);
  EXPECT_NEAR(f.fx, 4028.903129, 1e-4);
  EXPECT_NEAR(f.fy, -1856.499928, 1e-4);
  EXPECT_NEAR(f.mz, 44.96823574, 1e-5);
  // Combined slip reduces each force below its pure-slip value.
  EXPECT_LT(std::abs(eval(*t, 4000.0, 0.2, 0.1).fx), std::abs(eval(*t, 4000.0, 0.2, 0.0).fx));
  EXPECT_LT(std::abs(eval(*t, 4000.0, 0.2, 0.1).fy), std::abs(eval(*t, 4000.0, 0.0, 0.1).fy));
}

TEST(MagicFormulaTir, SlopesAtZeroSlipAreTheStiffnesses) {
  const auto t = make_tyre(kExample);
  for (double fz : {1000.0, 4000.0, 7000.0}) {
    const double dfz = (fz - 4000.0) / 4000.0;
    const double kx = fz * (21.51 - 0.163 * dfz) * std::exp(0.245 * dfz);
    const double kya = -14.95 * 4000.0 * std::sin(2.0 * std::atan(fz / (2.130 * 4000.0)));
    EXPECT_NEAR(t->longitudinal_slip_stiffness(fz), kx, 1e-9 * kx);
    EXPECT_NEAR(t->cornering_stiffness(fz), kya, 1e-9 * std::abs(kya));
  }
}

// A file with no shifts: zero force at zero slip, odd in slip, continuous through zero.
const char* kNoShifts = R"($ shifts all zero
[MDI_HEADER]
FILE_TYPE = 'tir'
FILE_VERSION = 3.0
[UNITS]
LENGTH = 'meter'
FORCE = 'newton'
ANGLE = 'radians'
[MODEL]
FITTYP = 61
[DIMENSION]
UNLOADED_RADIUS = 0.3
[VERTICAL]
FNOMIN = 4000
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.1
PDX2 = -0.05
PEX1 = 0.3
PKX1 = 20
PKX3 = 0.2
RBX1 = 12
RBX2 = -10
RCX1 = 1.1
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 0.95
PEY1 = -0.8
PKY1 = -15
PKY2 = 2
PKY4 = 2
RBY1 = 7
RBY2 = 4
RCY1 = 1.05
[ALIGNING_COEFFICIENTS]
QBZ1 = 9
QCZ1 = 1.2
QDZ1 = 0.1
QEZ1 = -1.5
QBZ9 = 15
)";

TEST(MagicFormulaTir, ZeroAtZeroSlipAndOddWithoutShifts) {
  const MagicFormulaTyre t(parse_tir(kNoShifts, "noshift.tir"));
  const TyreForces zero = eval(t, 4000.0, 0.0, 0.0);
  EXPECT_EQ(zero.fx, 0.0);
  EXPECT_EQ(zero.fy, 0.0);
  EXPECT_EQ(zero.mz, 0.0);
  for (double s : {1e-9, 0.01, 0.1, 0.5, 2.0}) {
    EXPECT_NEAR(eval(t, 3000.0, -s, 0.0).fx, -eval(t, 3000.0, s, 0.0).fx, 1e-9);
    EXPECT_NEAR(eval(t, 3000.0, 0.0, -s / 4).fy, -eval(t, 3000.0, 0.0, s / 4).fy, 1e-9);
    EXPECT_NEAR(eval(t, 3000.0, 0.0, -s / 4).mz, -eval(t, 3000.0, 0.0, s / 4).mz, 1e-9);
    EXPECT_GT(eval(t, 3000.0, s, 0.0).fx, 0.0);
    EXPECT_LT(eval(t, 3000.0, 0.0, s / 4).fy, 0.0);
  }
  // Linear through zero: the force at a tiny slip is the stiffness times the slip.
  const double h = 1e-9;
  EXPECT_NEAR(eval(t, 3000.0, h, 0.0).fx, t.longitudinal_slip_stiffness(3000.0) * h, 1e-12);
  EXPECT_NEAR(eval(t, 3000.0, 0.0, h).fy, t.cornering_stiffness(3000.0) * h, 1e-12);
}

TEST(MagicFormulaTir, FiniteAndContinuousEverywhere) {
  const auto t = make_tyre(kExample);
  const double inf = std::numeric_limits<double>::infinity();
  const double half_pi = std::numbers::pi / 2.0;
  for (double fz : {1e-12, 1e-3, 100.0, 4000.0, 12000.0, 1e7, 1e300})
    for (double k : {-inf, -1e6, -1.0, -0.1, 0.0, 0.1, 1.0, 1e6, inf})
      for (double a : {-half_pi, -half_pi + 1e-9, -0.3, 0.0, 0.3, half_pi - 1e-9, half_pi, 2.0})
        for (double g : {-0.1, 0.0, 0.1}) {
          const TyreForces f = eval(*t, fz, k, a, g);
          ASSERT_TRUE(std::isfinite(f.fx) && std::isfinite(f.fy) && std::isfinite(f.mz))
              << fz << " " << k << " " << a << " " << g;
        }
  // Zero without load, and continuous into fz -> 0+.
  for (double fz : {0.0, -10.0, -inf}) {
    const TyreForces f = eval(*t, fz, 0.1, 0.1, 0.05);
    EXPECT_EQ(f.fx, 0.0);
    EXPECT_EQ(f.fy, 0.0);
    EXPECT_EQ(f.mz, 0.0);
  }
  for (double fz : {1e-3, 1e-6, 1e-9}) {
    const TyreForces f = eval(*t, fz, 0.1, 0.1, 0.05);
    EXPECT_LT(std::abs(f.fx), 2.0 * fz);
    EXPECT_LT(std::abs(f.fy), 2.0 * fz);
    EXPECT_LT(std::abs(f.mz), 2.0 * fz);
  }
  // Continuous in the slip angle up to +-pi/2 and in the load past the 10 Fz0 cap.
  EXPECT_NEAR(eval(*t, 4000.0, 0.0, half_pi - 1e-9).fy, eval(*t, 4000.0, 0.0, half_pi).fy, 1e-3);
  EXPECT_NEAR(eval(*t, 40000.0 * (1 - 1e-12), 0.1, 0.1).fx, eval(*t, 40000.0, 0.1, 0.1).fx, 1e-3);
  EXPECT_EQ(eval(*t, 80000.0, 0.1, 0.1).fx, eval(*t, 40000.0, 0.1, 0.1).fx);
}

TEST(MagicFormulaTir, RelaxationLengths) {
  const auto t = make_tyre(kExample);  // no PTX/PTY/carcass data: the unloaded radius
  EXPECT_EQ(t->relaxation_length_x(4000.0), 0.313);
  EXPECT_EQ(t->relaxation_length_y(4000.0), 0.313);
  std::string text = kNoShifts;
  text += "PTY1 = 2.1\nPTY2 = 1.9\n";  // lands in [ALIGNING_COEFFICIENTS]: wrong section
  EXPECT_THROW(MagicFormulaTyre(parse_tir(text, "x.tir")), std::runtime_error);
}

// MF 5.2: alpha used as is, Kya = PKY1 Fz0 sin(2 atan(Fz/(PKY2 Fz0))), PHY3 camber shift,
// PTX/PTY relaxation lengths.
TEST(MagicFormulaTir, Mf52ByHand) {
  std::string text = kNoShifts;
  text.replace(text.find("FITTYP = 61"), 11, "FITTYP = 52");
  text.replace(text.find("PKY4 = 2\n"), 9, "PHY3 = 0.02\nPTY1 = 2.1\nPTY2 = 1.9\n");
  text.replace(text.find("RBX1 = 12"), 9, "RBX1 = 12\nPTX1 = 2.3\nPTX2 = 1.4\nPTX3 = 0.5");
  const MagicFormulaTyre t(parse_tir(text, "mf52.tir"));
  EXPECT_EQ(t.type(), "mf52");
  // Fz = 5000 (dfz = 0.25), alpha = 0.04, gamma = 0.02, kappa = 0.
  const double dfz = 0.25, g = 0.02;
  const double ay = 0.04 + 0.02 * g;  // SHy = PHY3 gamma
  const double Kya = -15.0 * 4000.0 * std::sin(2.0 * std::atan(5000.0 / (2.0 * 4000.0)));
  const double Dy = 0.95 * 5000.0, Cy = 1.3, Ey = -0.8, By = Kya / (Cy * Dy);
  const double Fy = Dy * std::sin(Cy * std::atan(By * ay - Ey * (By * ay - std::atan(By * ay))));
  EXPECT_NEAR(eval(t, 5000.0, 0.0, 0.04, g).fy, Fy, 1e-9 * 5000.0);
  // sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0 / Fz0.
  EXPECT_NEAR(t.relaxation_length_x(5000.0),
              5000.0 * (2.3 + 1.4 * dfz) * std::exp(-0.5 * dfz) * 0.3 / 4000.0, 1e-12);
  // sigma_alpha = PTY1 sin(2 atan(Fz / (PTY2 Fz0))) R0.
  EXPECT_NEAR(t.relaxation_length_y(5000.0),
              2.1 * std::sin(2.0 * std::atan(5000.0 / (1.9 * 4000.0))) * 0.3, 1e-12);
  // Both floored as the load vanishes, continuously.
  EXPECT_EQ(t.relaxation_length_x(0.0), MagicFormulaTyre::kMinRelaxationLength);
  EXPECT_EQ(t.relaxation_length_y(-5.0), MagicFormulaTyre::kMinRelaxationLength);
}

TEST(MagicFormulaTir, Mf61CarcassRelaxation) {
  std::string text = kNoShifts;
  text += "[STRUCTURAL]\nLONGITUDINAL_STIFFNESS = 400000\nLATERAL_STIFFNESS = 200000\n";
  const MagicFormulaTyre t(parse_tir(text, "carcass.tir"));
  EXPECT_EQ(t.relaxation_source(), "carcass stiffness");
  // sigma = slip stiffness / carcass stiffness.
  EXPECT_NEAR(t.relaxation_length_x(4000.0), 4000.0 * 20.0 / 400000.0, 1e-12);
  EXPECT_NEAR(t.relaxation_length_y(4000.0),
              15.0 * 4000.0 * std::sin(2.0 * std::atan(0.5)) / 200000.0, 1e-12);
}

}  // namespace
