// The plots: of a sweep: the Pareto front against brute force and against a closed-form front,
// and the three kinds of plot drawn from a small sweep (PNG files), with file:line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "vsim/scenarios/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vsim::scenarios;
using ::testing::HasSubstr;

// O(n^2): every point against every other.
std::vector<std::size_t> brute_force_front(const std::vector<std::array<double, 2>>& p,
                                           std::array<bool, 2> max) {
  const auto better_eq = [&](std::size_t a, std::size_t b, int k) {
    const auto kk = static_cast<std::size_t>(k);
    return max[kk] ? p[a][kk] >= p[b][kk] : p[a][kk] <= p[b][kk];
  };
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < p.size() && !dominated; ++j) {
      if (j == i) continue;
      const bool no_worse = better_eq(j, i, 0) && better_eq(j, i, 1);
      const bool same = p[j][0] == p[i][0] && p[j][1] == p[i][1];
      // A duplicate of an earlier point counts as dominated (the front lists it once).
      dominated = no_worse && (!same || j < i);
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(),
            [&](std::size_t a, std::size_t b) { return p[a][0] < p[b][0]; });
  return front;
}

TEST(ParetoFront, EqualsBruteForceOnRandomAndTiedPoints) {
  SweepRng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<std::array<double, 2>> p;
    const int n = 1 + static_cast<int>(rng.below(60));
    for (int k = 0; k < n; ++k)  // on a coarse lattice, so that ties in x, y and both happen
      p.push_back({static_cast<double>(rng.below(12)), static_cast<double>(rng.below(12))});
    for (const std::array<bool, 2> max :
         {std::array<bool, 2>{false, false}, {true, false}, {false, true}, {true, true}}) {
      EXPECT_EQ(pareto_front(p, max), brute_force_front(p, max))
          << "trial " << trial << " max " << max[0] << max[1];
    }
  }
}

TEST(ParetoFront, IsTheQuarterCircleAmongPointsInsideTheSquare) {
  // Points on x^2 + y^2 = 1 (x, y >= 0) are not dominated by one another; every point strictly
  // above the arc (x^2 + y^2 > 1 within the unit square) is dominated by an arc point.
  std::vector<std::array<double, 2>> p;
  std::vector<std::size_t> arc;
  for (int k = 0; k <= 20; ++k) {
    const double t = std::numbers::pi / 2 * k / 20;
    arc.push_back(p.size());
    p.push_back({std::cos(t), std::sin(t)});
    p.push_back({0.3 + 0.7 * std::cos(t) + 0.05, 0.3 + 0.7 * std::sin(t) + 0.05});
  }
  p.push_back({std::nan(""), 0.0});  // a failed metric is never on the front
  auto front = pareto_front(p);
  std::sort(arc.begin(), arc.end(),
            [&](std::size_t a, std::size_t b) { return p[a][0] < p[b][0]; });
  EXPECT_EQ(front, arc);
}

struct SweepPlots : ::testing::Test {
  // One directory per test: ctest runs the tests of this fixture in parallel processes.
  fs::path dir = fs::temp_directory_path() /
                 ("vsim_sweep_plots_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  Sweep sweep(const std::string& plots, bool with_metrics = true) const {
    return load_sweep_from_string(
        "linearise: {model: " + std::string(VSIM_SOURCE_DIR) +
            "/vehicles/models/quarter_car.urdf, inputs: [Fs], outputs: [zs, zu]}\n"
            "parameters:\n  ks: {values: [1.0e4, 2.0e4, 4.0e4]}\n  kt: {values: [1.0e5, 2.0e5]}\n" +
            std::string(with_metrics ? "metrics: [dc_gain.zs.Fs, dc_gain.zu.Fs, mode1.wn]\n"
                                     : "description: every metric\n") +
            plots,
        (dir / "p.yaml").string(), dir);
  }
};

bool is_png(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig + 1, 3) == "PNG" && fs::file_size(f) > 2000;
}

TEST_F(SweepPlots, TheThreeKindsAreDrawn) {
  const Sweep s = sweep(
      "plots:\n"
      "  - {file: gain.png, x: ks, y: dc_gain.zs.Fs, lines: kt, log_y: true}\n"
      "  - {kind: tradeoff, file: trade.png, x: dc_gain.zs.Fs, y: mode1.wn, lines: kt}\n"
      "  - {kind: carpet, file: plots/carpet.png, x: ks, lines: kt, y: dc_gain.zs.Fs}\n");
  SweepRunOptions o;
  o.out_dir = dir / "out";
  o.threads = 1;
  const auto r = run_sweep(s, o);
  ASSERT_EQ(r.plots.size(), 3u);
  for (const auto& f : r.plots) EXPECT_TRUE(is_png(f)) << f;
  EXPECT_EQ(r.plots[2], dir / "out" / "plots" / "carpet.png");
}

TEST_F(SweepPlots, AnUnknownMetricOrParameterIsAnErrorWithTheLine) {
  try {
    (void)sweep("plots:\n  - {file: a.png, x: cs, y: dc_gain.zs.Fs}\n");
    ADD_FAILURE();
  } catch (const SweepError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.yaml:7: key 'plots[0].x': expected a parameter of this "
                                    "sweep (ks, kt), found \"cs\""));
  }
  try {
    (void)sweep("plots:\n  - {kind: pie, file: a.png, x: ks, y: q}\n");
    ADD_FAILURE();
  } catch (const SweepError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.yaml:7: key 'plots[0].kind': expected lines, tradeoff or "
                                    "carpet, found \"pie\""));
  }
  // metrics: listed: the plot's metric is checked when the file is read.
  try {
    (void)sweep("plots:\n  - {file: a.png, x: ks, y: dc_gain.zs.Fr}\n");
    ADD_FAILURE();
  } catch (const SweepError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.yaml:7: key 'plots[0].y': expected a metric of this "
                                    "sweep's metrics: (dc_gain.zs.Fs, dc_gain.zu.Fs, mode1.wn), "
                                    "found \"dc_gain.zs.Fr\""));
  }
  // Every metric (no metrics:): they are known once a case has run, so when the plot is drawn.
  const Sweep s = sweep("plots:\n  - {file: a.png, x: ks, y: dc_gain.zs.Fr}\n", false);
  SweepRunOptions o;
  o.out_dir = dir / "out";
  o.threads = 1;
  try {
    run_sweep(s, o);
    ADD_FAILURE();
  } catch (const SweepError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.yaml:7: key 'plots[0].y': expected a metric of "
                                    "results.csv ("));
    EXPECT_THAT(e.what(), HasSubstr("dc_gain.zs.Fs, "));
    EXPECT_THAT(e.what(), HasSubstr("), found \"dc_gain.zs.Fr\""));
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "results.csv"));  // the results are kept
}

}  // namespace
