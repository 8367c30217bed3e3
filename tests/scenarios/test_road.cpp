// Road profiles (scenarios/road.hpp): the ISO 8608 generator against the class's PSD (Welch
// estimate inside its chi-square confidence band) and its closed-form RMS, reproducibility,
// events and the CSV reader.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "vsim/scenarios/road.hpp"
#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {
namespace {

TEST(Iso8608, ClassRoughnessIsTheGeometricMeanOfTheStandard) {
  // ISO 8608 Table: Gd(n0) geometric means, 1e-6 m^3: A 16, B 64, C 256, D 1024, E 4096,
  // F 16384, G 65536, H 262144.
  const double expected[] = {16, 64, 256, 1024, 4096, 16384, 65536, 262144};
  for (int k = 0; k < 8; ++k)
    EXPECT_DOUBLE_EQ(iso8608_gd0(static_cast<char>('A' + k)), expected[k] * 1e-6);
  EXPECT_THROW(iso8608_gd0('I'), std::invalid_argument);
}

TEST(Iso8608, TheStandardGeneratorIsTheOneTheCxxStandardFixes) {
  // [rand.predef]: the 10000th value of a default-constructed mt19937_64; the road phases come
  // from this engine, so the same seed gives the same road everywhere.
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ull);
}

TEST(Iso8608, SameSeedSameRoadOtherSeedOtherRoad) {
  Iso8608 r;
  r.length = 200;
  r.seed = 7;
  const auto a = generate_iso8608(r), b = generate_iso8608(r);
  EXPECT_EQ(a.first.values(), b.first.values());
  EXPECT_EQ(a.second.values(), b.second.values());
  EXPECT_NE(a.first.values(), a.second.values());
  r.seed = 8;
  EXPECT_NE(generate_iso8608(r).first.values(), a.first.values());
}

TEST(Iso8608, RmsMatchesTheIntegralOfTheClassPsd) {
  Iso8608 r;  // class C, band 0.011 .. 2.83
  r.length = 2000;
  const auto t = generate_iso8608(r);
  // Closed form: Gd0 n0^2 (1/n_min - 1/n_max).
  const double expected = std::sqrt(256e-6 * 0.01 * (1 / 0.011 - 1 / 2.83));
  EXPECT_NEAR(iso8608_rms(r), expected, 1e-15);
  for (const auto* g : {&t.first, &t.second}) {
    double sum = 0;
    for (double z : g->values()) sum += z * z;
    const double rms = std::sqrt(sum / static_cast<double>(g->values().size()));
    // Each sinusoid carries the variance of its 1/L wide bin of the band, so the grid's RMS
    // (Parseval) is the band's exactly, to rounding.
    EXPECT_NEAR(rms / expected, 1.0, 1e-9);
  }
}

// Wilson-Hilferty approximation of the chi-square quantile with nu degrees of freedom.
double chi2_quantile(double nu, double z) {
  const double a = 2.0 / (9.0 * nu);
  return nu * std::pow(1 - a + z * std::sqrt(a), 3);
}

TEST(Iso8608, WelchPsdLiesInItsConfidenceBand) {
  Iso8608 r;
  r.road_class = 'B';
  r.gd0 = iso8608_gd0('B');
  r.length = 4096;
  r.seed = 3;
  const auto tracks = generate_iso8608(r);
  for (const auto* g : {&tracks.first, &tracks.second}) {
    // Resample at ds = 0.125 m (Nyquist 4 cycles/m) from the interpolated profile, as a wheel
    // sees it.
    const double ds = 0.125;
    const int seg = 1024;  // 128 m segments: resolution 1/128 cycles/m
    const int n = static_cast<int>(r.length / ds);
    std::vector<double> z(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) z[static_cast<std::size_t>(i)] = g->height(i * ds);
    // Welch: Hann windows, 50 % overlap, one-sided PSD in m^3.
    std::vector<double> w(seg), psd(seg / 2 + 1, 0.0);
    double wss = 0;
    for (int i = 0; i < seg; ++i) {
      w[static_cast<std::size_t>(i)] = 0.5 * (1 - std::cos(2 * std::numbers::pi * i / seg));
      wss += w[static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(i)];
    }
    Eigen::FFT<double> fft;
    int k_seg = 0;
    for (int start = 0; start + seg <= n; start += seg / 2, ++k_seg) {
      std::vector<double> x(seg);
      for (int i = 0; i < seg; ++i)
        x[static_cast<std::size_t>(i)] =
            z[static_cast<std::size_t>(start + i)] * w[static_cast<std::size_t>(i)];
      std::vector<std::complex<double>> X;
      fft.fwd(X, x);
      for (int k = 0; k <= seg / 2; ++k)
        psd[static_cast<std::size_t>(k)] += (k == 0 || k == seg / 2 ? 1.0 : 2.0) *
                                            std::norm(X[static_cast<std::size_t>(k)]) * ds / wss;
    }
    for (double& p : psd) p /= k_seg;
    // Equivalent degrees of freedom of Welch with Hann windows and 50 % overlap (Welch 1967):
    // nu = 2 K / (1 + 2 rho^2), rho = 0.167 the correlation of overlapping windows.
    const double nu = 2.0 * k_seg / (1 + 2 * 0.167 * 0.167);
    const double lo = chi2_quantile(nu, -3.29) / nu, hi = chi2_quantile(nu, 3.29) / nu;  // 99.9 %
    int checked = 0, outside = 0;
    double log_ratio_sum = 0;
    for (int k = 1; k < seg / 2; ++k) {
      const double nk = k / (seg * ds);
      // Away from the band edges by 3 bins (the Hann window's leakage).
      if (nk < r.n_min + 3 / (seg * ds) || nk > r.n_max - 3 / (seg * ds)) continue;
      const double ratio = psd[static_cast<std::size_t>(k)] / iso8608_psd(r, nk);
      ++checked;
      if (ratio < lo || ratio > hi) ++outside;
      log_ratio_sum += std::log(ratio);
    }
    ASSERT_GT(checked, 300);
    // At 99.9 % per bin, a handful of the ~360 bins may fall outside by chance.
    EXPECT_LE(outside, 3) << "of " << checked << " bins, band [" << lo << ", " << hi << "]";
    // The mean log ratio: the estimator is unbiased to within the interpolation's loss at the
    // band's high end (cubic Hermite at 10 points per shortest wavelength).
    EXPECT_NEAR(log_ratio_sum / checked, 0.0, 0.03);
  }
}

TEST(RoadEvents, ShapesHaveTheirHeightsAndLengths) {
  RoadEvent bump{RoadEvent::Kind::Bump, 10.0, 0.08, 0.5};
  EXPECT_DOUBLE_EQ(bump.height_at(10.25), 0.08);  // half-sine peak at the middle
  EXPECT_EQ(bump.height_at(9.99), 0.0);
  EXPECT_EQ(bump.height_at(10.51), 0.0);
  RoadEvent cb = bump;
  cb.cosine = true;
  EXPECT_DOUBLE_EQ(cb.height_at(10.25), 0.08);
  EXPECT_NEAR(cb.height_at(10.125), 0.04, 1e-15);
  RoadEvent hole{RoadEvent::Kind::Pothole, 5.0, 0.05, 0.4};
  EXPECT_DOUBLE_EQ(hole.height_at(5.2), -0.05);
  RoadEvent step{RoadEvent::Kind::Step, 2.0, 0.03, 0.1};
  EXPECT_NEAR(step.height_at(2.05), 0.015, 1e-15);
  EXPECT_DOUBLE_EQ(step.height_at(50), 0.03);
  RoadEvent ramp{RoadEvent::Kind::Ramp, 0.0, 0.2, 4.0};
  EXPECT_DOUBLE_EQ(ramp.height_at(1.0), 0.05);
  EXPECT_DOUBLE_EQ(ramp.height_at(9.0), 0.2);
  RoadEvent sine{RoadEvent::Kind::Sine, 1.0, 0.01, 0.0, 2.0};
  EXPECT_NEAR(sine.height_at(1.5), 0.01, 1e-15);
  // Slopes are the derivatives of the heights (central difference).
  for (const RoadEvent& e : {bump, cb, hole, step, ramp, sine})
    for (double s : {0.3, 1.7, 2.04, 5.1, 10.1, 10.4}) {
      const double h = 1e-6;
      EXPECT_NEAR(e.slope_at(s), (e.height_at(s + h) - e.height_at(s - h)) / (2 * h), 1e-6);
    }
}

TEST(RoadTable, ReadsAndInterpolatesLinearly) {
  const auto dir = std::filesystem::temp_directory_path() / "vsim_test_road";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "road.csv");
    f << "distance,left,right\n0,0,0\n10,0.1,-0.1\n20,0.1,0\n";
  }
  const RoadTable t = read_road_csv(dir / "road.csv");
  EXPECT_DOUBLE_EQ(t.height(5, false), 0.05);
  EXPECT_DOUBLE_EQ(t.height(5, true), -0.05);
  EXPECT_DOUBLE_EQ(t.height(15, true), -0.05);
  EXPECT_DOUBLE_EQ(t.height(99, false), 0.1);
  {
    std::ofstream f(dir / "bad.csv");
    f << "distance,height\n0,0\n10,0.1\n5,0\n";
  }
  try {
    read_road_csv(dir / "bad.csv");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("bad.csv:4"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("must increase"));
  }
  std::filesystem::remove_all(dir);
}

TEST(PeriodicGrid, InterpolationIsC1AndExactAtNodes) {
  std::vector<double> z = {0, 1, 0, -1, 0, 2, 1, 0};
  PeriodicGrid g(0.5, z);
  for (std::size_t i = 0; i < z.size(); ++i)
    EXPECT_DOUBLE_EQ(g.height(0.5 * static_cast<double>(i)), z[i]);
  EXPECT_DOUBLE_EQ(g.height(4.0), z[0]);  // periodic
  for (double s : {0.5, 1.0, 2.5}) {      // the slope is continuous across nodes
    EXPECT_NEAR(g.slope(s - 1e-9), g.slope(s + 1e-9), 1e-6);
    EXPECT_NEAR(g.slope(s + 0.1), (g.height(s + 0.1 + 1e-7) - g.height(s + 0.1 - 1e-7)) / 2e-7,
                1e-6);
  }
}

}  // namespace
}  // namespace vsim::scenarios
