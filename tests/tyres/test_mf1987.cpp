// The thesis's 1987 Magic Formula (spec tyres.md §5.1) through the TyreModel interface (N, ratio).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "vsim/tyres/mf1987.hpp"
#include "vsim/tyres/tyre.hpp"

namespace {

using vsim::tyres::make_tyre;
using vsim::tyres::SlipInput;

// An independent evaluation, written in the thesis's units straight from the formula as
// printed: F in kN, slip in percent, B from BCD/(C D) without any cancellation.
double fx_by_hand(double fz_newton, double kappa_ratio) {
  const double F = fz_newton / 1000.0;
  const double D = -21.3 * F * F + 1144.0 * F;
  const double BCD = (49.6 * F * F + 226.0 * F) / std::exp(0.069 * F);
  const double B = BCD / (1.65 * D);
  const double E = -0.006 * F * F + 0.056 * F + 0.486;
  const double k = kappa_ratio * 100.0;
  const double phi = (1.0 - E) * k + (E / B) * std::atan(B * k);
  return D * std::sin(1.65 * std::atan(B * phi));
}

double fx(const vsim::tyres::TyreModel& t, double fz, double kappa) {
  SlipInput in;
  in.fz = fz;
  in.kappa = kappa;
  in.vx = 10.0;
  return t.forces(in).fx;
}

TEST(Mf1987, MatchesAHandEvaluationInKilonewtonsAndPercent) {
  const auto t = make_tyre("mf1987");
  EXPECT_EQ(t->type(), "mf1987");
  for (double fz : {500.0, 2000.0, 4100.0, 4730.0, 8000.0})
    for (double kappa : {-1.0, -0.3, -0.1, -0.02, 0.003, 0.05, 0.15, 0.6, 2.0})
      EXPECT_NEAR(fx(*t, fz, kappa), fx_by_hand(fz, kappa), 1e-9 * 8000.0)
          << "fz " << fz << " kappa " << kappa;
}

TEST(Mf1987, MatchesValuesComputedOutsideTheProgram) {
  // Evaluated with a separate Python script of the printed formula (10 significant digits).
  const auto t = make_tyre("mf1987");
  EXPECT_NEAR(fx(*t, 4730.0, 0.05), 4516.488381, 1e-5);
  EXPECT_NEAR(fx(*t, 4100.0, -0.1), -4331.827753, 1e-5);
  EXPECT_NEAR(fx(*t, 2000.0, 0.01), 553.5079053, 1e-5);
  EXPECT_NEAR(fx(*t, 4730.0, 0.3), 4321.967114, 1e-5);
  EXPECT_NEAR(fx(*t, 8000.0, -1.0), -5023.300796, 1e-5);
}

TEST(Mf1987, NoLateralForceNoAligningMoment) {
  const auto t = make_tyre("mf1987");
  SlipInput in{4000.0, 0.1, 0.1, 0.05, 20.0};
  EXPECT_EQ(t->forces(in).fy, 0.0);
  EXPECT_EQ(t->forces(in).mz, 0.0);
  EXPECT_EQ(t->cornering_stiffness(4000.0), 0.0);
}

TEST(Mf1987, PeakValueIsD) {
  const auto t = make_tyre("mf1987");
  for (double fz : {1000.0, 4730.0, 9000.0}) {
    const double F = fz / 1000.0;
    const double D = -21.3 * F * F + 1144.0 * F;
    // Golden-section search for the maximum over kappa in (0, 1].
    double lo = 0.0, hi = 1.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 200; ++i) {
      const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      if (fx(*t, fz, m1) < fx(*t, fz, m2))
        lo = m1;
      else
        hi = m2;
    }
    const double peak = fx(*t, fz, 0.5 * (lo + hi));
    EXPECT_NEAR(peak, D, 1e-9 * D) << "fz " << fz;
    EXPECT_NEAR(fx(*t, fz, -0.5 * (lo + hi)), -D, 1e-9 * D) << "fz " << fz;
  }
}

TEST(Mf1987, SlopeAtZeroSlipIsBCD) {
  const auto t = make_tyre("mf1987");
  for (double fz : {300.0, 2000.0, 4730.0, 8000.0}) {
    const double F = fz / 1000.0;
    // (a3 F^2 + a4 F) e^(-a5 F) is N per percent; one unit of slip ratio is 100 percent.
    const double bcd = (49.6 * F * F + 226.0 * F) * std::exp(-0.069 * F) * 100.0;
    const double h = 1e-7;
    const double slope = (fx(*t, fz, h) - fx(*t, fz, -h)) / (2.0 * h);
    EXPECT_NEAR(slope, bcd, 1e-6 * bcd) << "fz " << fz;
    EXPECT_NEAR(t->longitudinal_slip_stiffness(fz), bcd, 1e-9 * bcd) << "fz " << fz;
  }
}

TEST(Mf1987, OddInSlip) {
  const auto t = make_tyre("mf1987");
  for (double fz : {10.0, 4000.0, 7000.0})
    for (double kappa : {1e-6, 0.01, 0.1, 0.5, 3.0, 1e6}) {
      EXPECT_EQ(fx(*t, fz, -kappa), -fx(*t, fz, kappa));
      EXPECT_GT(fx(*t, fz, kappa), 0.0);  // driving slip pushes forward
    }
  EXPECT_EQ(fx(*t, 4000.0, 0.0), 0.0);
}

TEST(Mf1987, ContinuousThroughZeroSlip) {
  const auto t = make_tyre("mf1987");
  const double k0 = t->longitudinal_slip_stiffness(4000.0);
  for (double kappa : {1e-12, 1e-10, 1e-8}) {
    EXPECT_NEAR(fx(*t, 4000.0, kappa), k0 * kappa, 1e-6 * k0 * kappa);
    EXPECT_NEAR(fx(*t, 4000.0, -kappa), -k0 * kappa, 1e-6 * k0 * kappa);
  }
}

TEST(Mf1987, ZeroAndContinuousAtVanishingLoad) {
  const auto t = make_tyre("mf1987");
  for (double fz : {0.0, -1.0, -1e5, -std::numeric_limits<double>::infinity()})
    EXPECT_EQ(fx(*t, fz, 0.1), 0.0) << fz;
  // Near F = 0: D ~ a2 F, B -> a4 / (C a2), E -> a8, so Fx / Fz tends to a finite limit.
  const double b0 = 226.0 / (1.65 * 1144.0), e0 = 0.486, k = 10.0;  // 10 % slip
  const double phi0 = (1.0 - e0) * k + (e0 / b0) * std::atan(b0 * k);
  const double limit = 1144.0 / 1000.0 * std::sin(1.65 * std::atan(b0 * phi0));  // per newton
  for (double fz : {1e-3, 1e-6, 1e-9}) {
    EXPECT_NEAR(fx(*t, fz, 0.1) / fz, limit, 1e-3 * limit + 1e-2 * fz) << fz;
    EXPECT_TRUE(std::isfinite(fx(*t, fz, 0.1)));
  }
  EXPECT_LT(std::abs(fx(*t, 1e-9, 0.1)), 1e-8);
}

TEST(Mf1987, FiniteForExtremeSlipAndLoad) {
  const auto t = make_tyre("mf1987");
  const double inf = std::numeric_limits<double>::infinity();
  for (double fz : {1e-12, 4000.0, 26850.0, 60000.0, 1e9})
    for (double kappa : {-inf, -1e300, -1e6, -50.0, 50.0, 1e6, 1e300, inf}) {
      const double f = fx(*t, fz, kappa);
      EXPECT_TRUE(std::isfinite(f)) << fz << " " << kappa;
      EXPECT_EQ(std::signbit(f), kappa < 0.0) << fz << " " << kappa;
    }
  // Loads beyond the one of the largest D (F* = 1144 / 42.6 kN) are held at F*: continuous.
  const double fstar = 1144.0 / (2.0 * 21.3) * 1000.0;
  EXPECT_NEAR(fx(*t, fstar * (1.0 - 1e-12), 0.1), fx(*t, fstar, 0.1), 1e-6);
  EXPECT_EQ(fx(*t, 2.0 * fstar, 0.1), fx(*t, fstar, 0.1));
  EXPECT_NEAR(fx(*t, fstar, 0.1), fx_by_hand(fstar, 0.1), 1e-8);
}

TEST(Mf1987, RelaxationLengthsAndSource) {
  const auto t = make_tyre("mf1987");
  EXPECT_EQ(t->source(), "built-in mf1987");
  EXPECT_EQ(t->unloaded_radius(), 0.0);
  for (double fz : {0.0, 100.0, 4000.0}) {
    EXPECT_EQ(t->relaxation_length_x(fz), 0.3);
    EXPECT_EQ(t->relaxation_length_y(fz), 0.3);
  }
  EXPECT_THROW(vsim::tyres::MagicFormula1987({}, 0.0), std::invalid_argument);
}

TEST(Mf1987, UnknownNameIsAnError) {
  try {
    make_tyre("mf1988");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mf1988"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mf1987"), std::string::npos) << e.what();
  }
}

}  // namespace
