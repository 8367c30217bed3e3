// Checks of the hand-coded IDA double-wishbone quarter-car baseline: its trajectory against
// vsim's run of bench/double_wishbone_quarter.urdf (same equations, two implementations), its
// constraint drift, and its argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "handcoded_dw_quarter.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::bench {
namespace {

using Rows = std::vector<std::pair<double, double>>;

const vehicles::Vehicle& vehicle() {
  static const vehicles::Vehicle v =
      vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/bench/double_wishbone_quarter.urdf");
  return v;
}

std::map<std::string, double> params() {
  std::map<std::string, double> p;
  for (const auto& par : vehicle().parameters) p[par.name] = par.value;
  return p;
}

// vsim's (zs, zu, D) on the grid k dt, k = 0..t_end/dt.
std::vector<std::array<double, 3>> run_vsim(const std::map<std::string, Rows>& tables, double t_end,
                                            double rtol, double atol, double dt) {
  const core::Model& m = *vehicle().model;
  core::InputSchedule schedule(m.inputs.size());
  for (const auto& [name, rows] : tables)
    schedule.set(static_cast<std::size_t>(m.find_input(name)), core::PiecewiseLinear(rows));
  core::SolverOptions opt;
  opt.rtol = rtol;
  opt.atol = atol;
  core::Simulator sim(m, schedule, opt);
  core::OutputEvaluator ev(m, {m.find_output("zs"), m.find_output("zu"), m.find_output("D")});
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  std::vector<std::array<double, 3>> out;
  std::vector<double> o;
  const long n = std::lround(t_end / dt);
  for (long k = 0; k <= n; ++k) {
    sim.advance_to(static_cast<double>(k) * dt);
    ev.evaluate(sim.dae(), sim.y(), sim.rates(), o);
    out.push_back({o[0], o[1], o[2]});
  }
  return out;
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

HandcodedInputs inputs(const std::map<std::string, Rows>& tables) {
  HandcodedInputs in;
  for (const auto& [name, rows] : tables) in.tables[name].rows = rows;
  return in;
}

// A road step, a ramped load and its release: several cm of wheel travel.
const std::map<std::string, Rows> kScenario = {
    {"zr", {{0.1, 0.0}, {0.1, 0.02}}},
    {"Fs", {{0.4, 0.0}, {0.6, -300.0}, {1.0, -300.0}, {1.0, 0.0}}}};

// Both integrate the same DAE to the same local tolerance, so their difference is the sum of two
// global errors. The error test bounds each step's local error by rtol |y| + atol; over the few
// hundred steps of this stable, damped run each global error stays within some tens of local
// bounds: |diff| <= 2 * 50 (rtol scale + atol) for a signal of size `scale` (observed: about 5
// local bounds). Returns, per signal (zs, zu, D), worst |diff| / that bound.
constexpr double kRtol = 1e-8, kAtol = 1e-10;

std::array<double, 3> worst_over_bound(const std::map<std::string, double>& handcoded_params,
                                       bool record) {
  const double t_end = 1.5, dt = 0.01;
  const DwQuarterResult h =
      run_handcoded_dw_quarter(handcoded_params, inputs(kScenario), t_end, kRtol, kAtol, dt);
  const auto v = run_vsim(kScenario, t_end, kRtol, kAtol, dt);
  EXPECT_EQ(h.zs_zu_D.size(), v.size());
  EXPECT_LT(h.max_g, 1e-8);
  std::array<double, 3> ratio{};
  for (std::size_t c = 0; c < 3; ++c) {
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < std::min(v.size(), h.zs_zu_D.size()); ++k) {
      worst = std::max(worst, std::abs(h.zs_zu_D[k][c] - v[k][c]));
      scale = std::max(scale, std::abs(v[k][c]));
    }
    EXPECT_GT(scale, 1e-3) << "signal " << c << " did not move";
    const double bound = 2 * 50 * (kRtol * scale + kAtol);
    ratio[c] = worst / bound;
    if (record)
      ::testing::Test::RecordProperty("worst_diff_" + std::to_string(c),
                                      fmt(worst) + " (bound " + fmt(bound) + ")");
  }
  return ratio;
}

TEST(HandcodedDwQuarter, TrajectoryMatchesVsim) {
  const auto r = worst_over_bound(params(), true);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_LT(r[c], 1.0) << "signal " << c;
}

TEST(HandcodedDwQuarter, TrajectoryCheckDetectsAOnePercentInertiaChange) {
  // The comparison has the power to see a small modelling difference: the upright inertia
  // 1 % off in the hand-coded model only.
  auto p = params();
  p["Iu"] *= 1.01;
  const auto r = worst_over_bound(p, false);
  const double most = *std::max_element(r.begin(), r.end());
  RecordProperty("worst_over_bound", fmt(most));
  EXPECT_GT(most, 1.0);
}

TEST(HandcodedDwQuarter, ConstraintDriftAtBenchmarkTolerances) {
  // The benchmark's 10 s run (rtol 1e-6, atol 1e-9): |g| <= 1e-8 m at every output time. The
  // outputs are IDA's interpolants between steps, so G v = 0 holds there only to the local
  // error of v, rtol |v| + atol with pin rates |v| up to a few rad/s: |G v| <= 1e-5 m/s.
  const std::map<std::string, Rows> bench = {
      {"zr", {{0.5, 0}, {0.5, 0.02}, {5.0, 0.02}, {5.0, 0}}},
      {"Fs", {{6.5, 0}, {6.7, -150}, {7.5, -150}, {7.7, 0}}}};
  const DwQuarterResult h =
      run_handcoded_dw_quarter(params(), inputs(bench), 10.0, 1e-6, 1e-9, 0.005);
  EXPECT_EQ(h.times.size(), 2001u);
  EXPECT_DOUBLE_EQ(h.times.back(), 10.0);
  EXPECT_LT(h.max_g, 1e-8);
  EXPECT_LT(h.max_Gv, 1e-5);
  EXPECT_GT(h.steps, 0);
  EXPECT_GT(h.jac_evals, 0);
  RecordProperty("max_g_m", fmt(h.max_g));
  RecordProperty("max_Gv_m_per_s", fmt(h.max_Gv));
}

TEST(HandcodedDwQuarter, ZeroInputStaysAtRest) {
  const DwQuarterResult r = run_handcoded_dw_quarter(params(), {}, 1.0, 1e-6, 1e-9, 0.1);
  EXPECT_EQ(r.times.size(), 11u);
  for (double x : r.final_values) EXPECT_EQ(x, 0.0);
}

TEST(HandcodedDwQuarter, Errors) {
  HandcodedInputs bad;
  bad.tables["zr2"] = Table{{{0.0, 1.0}}};
  EXPECT_THROW(run_handcoded_dw_quarter(params(), bad, 1.0, 1e-6, 1e-8, 0.1),
               std::invalid_argument);
  auto p = params();
  p.erase("kt");
  EXPECT_THROW(run_handcoded_dw_quarter(p, {}, 1.0, 1e-6, 1e-8, 0.1), std::invalid_argument);
  EXPECT_THROW(run_handcoded_dw_quarter(params(), {}, 0.0, 1e-6, 1e-8, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace vsim::bench
