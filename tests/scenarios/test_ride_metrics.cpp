// ISO 2631-1 weightings (scenarios/ride_metrics.hpp) against the standard's tabulated values,
// and the time-domain filter, RMS and VDV against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vsim/scenarios/ride_metrics.hpp"

namespace vsim::scenarios {
namespace {

// ISO 2631-1:1997 Table 3 (Wk) and Table 4 (We): weighting factors x 1000 at the one-third
// octave centre frequencies 0.1 .. 80 Hz.
const double kFreq[] = {0.1,  0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8,
                        1.0,  1.25,  1.6,  2.0, 2.5,  3.15,  4.0, 5.0, 6.3,  8.0,
                        10.0, 12.5,  16.0, 20., 25.0, 31.5,  40., 50., 63.,  80.};
const double kWk[] = {31.2, 48.6, 79.0, 121, 182, 263, 352, 418,  459,  477,
                      482,  484,  494,  531, 631, 804, 967, 1039, 1054, 1036,
                      988,  902,  768,  636, 513, 405, 314, 246,  186,  132};
const double kWe[] = {62.5, 97.5, 159,  245,  368,  536,  723,  862,  939,  941,
                      880,  772,  632,  512,  409,  323,  253,  202,  160,  125,
                      100,  80.1, 62.5, 50.0, 39.9, 31.6, 24.7, 19.4, 14.8, 10.5};

TEST(Iso2631, WkMatchesTable3) {
  for (std::size_t i = 0; i < std::size(kFreq); ++i) {
    const double w = std::abs(weighting_response(Weighting::Wk, kFreq[i])) * 1000;
    // The table gives three significant figures of the nominal frequencies' weights (the
    // preferred frequencies 1.25, 1.6, ... are rounded from 10^(k/10)), so the comparison is
    // at the exact band centres 10^(k/10) within 2 % (0.17 dB).
    const double fc = std::pow(10.0, std::round(10 * std::log10(kFreq[i])) / 10);
    const double wc = std::abs(weighting_response(Weighting::Wk, fc)) * 1000;
    EXPECT_NEAR(wc / kWk[i], 1.0, 0.02) << kFreq[i] << " Hz (nominal: " << w << ")";
  }
}

TEST(Iso2631, WeMatchesTable4) {
  for (std::size_t i = 0; i < std::size(kFreq); ++i) {
    const double fc = std::pow(10.0, std::round(10 * std::log10(kFreq[i])) / 10);
    const double wc = std::abs(weighting_response(Weighting::We, fc)) * 1000;
    EXPECT_NEAR(wc / kWe[i], 1.0, 0.02) << kFreq[i] << " Hz";
  }
}

TEST(Iso2631, UnitsChooseTheWeighting) {
  Weighting w;
  ASSERT_TRUE(weighting_for_unit("m/s^2", w));
  EXPECT_EQ(w, Weighting::Wk);
  ASSERT_TRUE(weighting_for_unit("rad/s^2", w));
  EXPECT_EQ(w, Weighting::We);
  EXPECT_FALSE(weighting_for_unit("m", w));
}

TEST(Iso2631, TimeDomainFilterGivesTheWeightOfASine) {
  // A sine of amplitude 1 at f, sampled at 1 kHz: the weighted RMS is |W(f)|/sqrt 2 and the
  // VDV of a sine of amplitude A over T is A |W| (3 T / 8)^(1/4).
  for (double f : {0.5, 1.0, 4.0, 6.3, 16.0, 40.0}) {
    const double dt = 1e-3, T = 40.0;
    SignalMetrics m(20.0, dt, "m/s^2");  // from 20 s: the transient of the 0.4 Hz high pass is gone
    for (long k = 0; k <= static_cast<long>(T / dt); ++k) {
      const double t = static_cast<double>(k) * dt;
      m.add(t, std::sin(2 * std::numbers::pi * f * t));
    }
    // The filter acts on the samples joined linearly (first-order hold): a sampled sine of
    // frequency f reaches it with the gain sinc^2(f dt) of linear interpolation (the images
    // near 1/dt are far outside the 100 Hz band limit).
    const double x = std::numbers::pi * f * dt, sinc2 = std::pow(std::sin(x) / x, 2);
    const double W = std::abs(weighting_response(Weighting::Wk, f)) * sinc2;
    EXPECT_NEAR(m.rms_weighted() / (W / std::sqrt(2.0)), 1.0, 1e-3) << f << " Hz";
    EXPECT_NEAR(m.vdv() / (W * std::pow(3.0 * 20.0 / 8.0, 0.25)), 1.0, 1e-3) << f << " Hz";
    EXPECT_NEAR(m.rms(), 1 / std::sqrt(2.0), 1e-3);
  }
}

TEST(Iso2631, FilterAtRestForAConstant) {
  SignalMetrics m(0.0, 1e-3, "rad/s^2");
  for (int k = 0; k < 5000; ++k) m.add(k * 1e-3, 3.0);
  EXPECT_LT(m.rms_weighted(), 1e-10);
  EXPECT_NEAR(m.rms(), 3.0, 1e-12);
}

}  // namespace
}  // namespace vsim::scenarios
