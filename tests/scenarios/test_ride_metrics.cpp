// ISO 2631-1 weightings (scenarios/ride_metrics.hpp) against the standard's tabulated values,
// and the time-domain filter, RMS and VDV against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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

// Welch's PSD (welch_psd, the `kind: psd` plots) against closed forms.

double integral(const Spectrum& s, double dt) {
  double sum = 0;
  for (double p : s.psd) sum += p;
  return sum / (s.segment_samples * dt);  // df = 1 / (N dt)
}

TEST(WelchPsd, SineOnABinCarriesItsPowerAtItsFrequency) {
  // A = 3 at f0 = 25 bins of a 4 s segment (6.25 Hz), on an offset the segments' means remove.
  // The periodic Hann window spreads a bin-centred sine over bins k0 - 1, k0, k0 + 1 with
  // |X|^2 = (A N / 4)^2, 2 (A N / 8)^2, so their PSD sums to A^2 / 2 exactly.
  const double dt = 0.01, A = 3.0, f0 = 25 / (400 * dt);
  std::vector<double> x(4000);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = 0.7 + A * std::sin(2 * std::numbers::pi * f0 * static_cast<double>(i) * dt + 0.4);
  const Spectrum s = welch_psd(x, dt, 400);
  EXPECT_EQ(s.segments, 19);  // (4000 - 400) / 200 + 1
  ASSERT_EQ(s.frequency.size(), 201u);
  EXPECT_DOUBLE_EQ(s.frequency[25], f0);
  const double df = 1 / (400 * dt);
  EXPECT_NEAR((s.psd[24] + s.psd[25] + s.psd[26]) * df, A * A / 2, 1e-10);
  EXPECT_NEAR(s.psd[25] * df, A * A / 2 * (2.0 / 3.0), 1e-10);  // the centre bin: 2/3 of it
  for (std::size_t k = 0; k < s.psd.size(); ++k)
    if (k < 24 || k > 26) {
      EXPECT_LT(s.psd[k] * df, 1e-20) << k;
    }
}

TEST(WelchPsd, WhiteNoiseHasItsLevelAndItsVarianceAndTheChiSquareSpread) {
  // Gaussian white noise of variance s^2 sampled dt apart: one-sided PSD 2 s^2 dt, flat.
  const double sigma = 0.5, dt = 0.004;
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(1 << 17);
  for (double& v : x) v = normal(gen);
  const Spectrum s = welch_psd(x, dt, 512);
  ASSERT_EQ(s.segments, 511);
  const double level = 2 * sigma * sigma * dt;
  double mean = 0, sq = 0;
  const int bins = 255;  // 1 .. N/2 - 1
  for (int k = 1; k <= bins; ++k) {
    const double r = s.psd[static_cast<std::size_t>(k)] / level;
    mean += r / bins;
    sq += r * r / bins;
  }
  EXPECT_NEAR(mean, 1.0, 0.02);
  // Each bin is chi-square with nu = 2 K / (1 + 2 rho^2) degrees of freedom over nu, rho = 0.167
  // the correlation of half-overlapping Hann windows (Welch 1967): relative spread sqrt(2 / nu).
  const double nu = 2.0 * s.segments / (1 + 2 * 0.167 * 0.167);
  EXPECT_NEAR(std::sqrt(sq - mean * mean) / std::sqrt(2 / nu), 1.0, 0.15);
  // Parseval: the PSD integrates to the variance.
  EXPECT_NEAR(integral(s, dt) / (sigma * sigma), 1.0, 0.01);
}

TEST(WelchPsd, IntegratesToTheWindowWeightedVarianceOfItsSegments) {
  // Parseval, exactly, for any signal: sum P_k df is the mean over segments of
  // sum (w_i (x_i - mean))^2 / sum w_i^2, computed here in the time domain; even and odd
  // segment lengths (with and without a Nyquist bin).
  std::mt19937_64 gen(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double dt = 0.002;
  std::vector<double> x(3001);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    x[i] = normal(gen) + 0.3 * t + 2 * std::sin(2 * std::numbers::pi * 3.3 * t);
  }
  for (int n : {300, 301}) {
    const Spectrum s = welch_psd(x, dt, n);
    double expected = 0, wss = 0;
    std::vector<double> w(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      w[static_cast<std::size_t>(i)] = 0.5 * (1 - std::cos(2 * std::numbers::pi * i / n));
      wss += w[static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(i)];
    }
    int segments = 0;
    for (int start = 0; start + n <= static_cast<int>(x.size()); start += n / 2, ++segments) {
      double mean = 0, sum = 0;
      for (int i = 0; i < n; ++i) mean += x[static_cast<std::size_t>(start + i)] / n;
      for (int i = 0; i < n; ++i)
        sum += std::pow(
            w[static_cast<std::size_t>(i)] * (x[static_cast<std::size_t>(start + i)] - mean), 2);
      expected += sum / wss;
    }
    expected /= segments;
    EXPECT_EQ(s.segments, segments);
    EXPECT_NEAR(integral(s, dt) / expected, 1.0, 1e-12) << n;
  }
}

TEST(WelchPsd, ASegmentLongerThanTheSignalIsCutToIt) {
  std::vector<double> x(100, 0.0);
  x[50] = 1.0;
  const Spectrum s = welch_psd(x, 0.01, 1000);
  EXPECT_EQ(s.segments, 1);
  EXPECT_EQ(s.segment_samples, 100);
  EXPECT_THROW(welch_psd(std::vector<double>(5, 1.0), 0.01, 100), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.0, 50), std::invalid_argument);
}

TEST(WelchPsd, UnitsArePerHertzWithTheFactorsSquared) {
  EXPECT_EQ(psd_unit("m/s^2"), "m^2/s^4/Hz");
  EXPECT_EQ(psd_unit("rad/s^2"), "rad^2/s^4/Hz");
  EXPECT_EQ(psd_unit("m"), "m^2/Hz");
  EXPECT_EQ(psd_unit("N"), "N^2/Hz");
  EXPECT_EQ(psd_unit(""), "1/Hz");
  EXPECT_EQ(psd_unit("N*m"), "(N*m)^2/Hz");
}

}  // namespace
}  // namespace vsim::scenarios
