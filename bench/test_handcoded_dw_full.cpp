// Checks of the hand-coded IDA double-wishbone full car (bench/handcoded_dw_full.cpp): its
// trajectory against vsim's run of vehicles/models/double_wishbone_full.urdf (same equations,
// two implementations) at the run's tolerance, that the comparison can see a 1 % mass change,
// its constraint drift, and its argument checks. As test_handcoded_dw_quarter.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "handcoded_dw_full.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::bench {
namespace {

using Rows = std::vector<std::pair<double, double>>;

const vehicles::Vehicle& vehicle() {
  static const vehicles::Vehicle v = vehicles::load_vehicle(
      std::string(VSIM_SOURCE_DIR) + "/vehicles/models/double_wishbone_full.urdf");
  return v;
}

std::map<std::string, double> params() {
  std::map<std::string, double> p;
  for (const auto& par : vehicle().parameters) p[par.name] = par.value;
  return p;
}

// vsim's signals (DwFullResult::names()) on the grid k dt; columns[signal][k].
std::vector<std::vector<double>> run_vsim(const std::map<std::string, Rows>& tables, double t_end,
                                          double rtol, double atol, double dt) {
  const core::Model& m = *vehicle().model;
  core::InputSchedule schedule(m.inputs.size());
  for (const auto& [name, rows] : tables)
    schedule.set(static_cast<std::size_t>(m.find_input(name)), core::PiecewiseLinear(rows));
  core::SolverOptions opt;
  opt.rtol = rtol;
  opt.atol = atol;
  core::Simulator sim(m, schedule, opt);
  std::vector<int> sel;
  for (const auto& n : DwFullResult::names()) sel.push_back(m.find_output(n));
  core::OutputEvaluator ev(m, sel);
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  std::vector<std::vector<double>> out(sel.size());
  std::vector<double> o;
  const long n = std::lround(t_end / dt);
  for (long k = 0; k <= n; ++k) {
    sim.advance_to(static_cast<double>(k) * dt);
    ev.evaluate(sim.dae(), sim.y(), sim.rates(), o);
    for (std::size_t c = 0; c < sel.size(); ++c) out[c].push_back(o[c]);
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

// A road bump under one front tyre, a step under one rear tyre, ramped pitch and roll moments
// and an actuator pulse: heave, pitch, roll and warp all move, every corner's linkage swings.
const std::map<std::string, Rows> kScenario = {
    {"zr1", {{0.1, 0.0}, {0.15, 0.01}, {0.25, 0.01}, {0.3, 0.0}}},
    {"zr4", {{0.2, 0.0}, {0.2, 0.01}}},
    {"Ttheta", {{0.3, 0.0}, {0.4, 500.0}}},
    {"Tphi", {{0.5, 0.0}, {0.6, 300.0}}},
    {"u3", {{0.7, 0.0}, {0.7, 0.01}, {0.9, 0.01}, {0.9, 0.0}}}};

// The bound of test_handcoded_dw_quarter.cpp: two global errors, each within some tens of
// local error bounds: |diff| <= 2 * 50 (rtol scale + atol). Returns worst |diff| / bound.
constexpr double kRtol = 1e-8, kAtol = 1e-10;

std::vector<double> worst_over_bound(const std::map<std::string, double>& handcoded_params,
                                     bool record) {
  const double t_end = 1.5, dt = 0.01;
  const DwFullResult h =
      run_handcoded_dw_full(handcoded_params, inputs(kScenario), t_end, kRtol, kAtol, dt);
  const auto v = run_vsim(kScenario, t_end, kRtol, kAtol, dt);
  const auto names = DwFullResult::names();
  EXPECT_EQ(h.columns.size(), names.size());
  EXPECT_LT(h.max_g, 1e-8);
  std::vector<double> ratio(names.size());
  for (std::size_t c = 0; c < names.size(); ++c) {
    EXPECT_EQ(h.columns[c].size(), v[c].size());
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < std::min(v[c].size(), h.columns[c].size()); ++k) {
      worst = std::max(worst, std::abs(h.columns[c][k] - v[c][k]));
      scale = std::max(scale, std::abs(v[c][k]));
    }
    EXPECT_GT(scale, 1e-4) << names[c] << " did not move";
    const double bound = 2 * 50 * (kRtol * scale + kAtol);
    ratio[c] = worst / bound;
    if (record)
      ::testing::Test::RecordProperty("worst_diff_" + names[c],
                                      fmt(worst) + " (bound " + fmt(bound) + ")");
  }
  return ratio;
}

TEST(HandcodedDwFull, TrajectoryMatchesVsim) {
  const auto r = worst_over_bound(params(), true);
  const auto names = DwFullResult::names();
  for (std::size_t c = 0; c < r.size(); ++c) EXPECT_LT(r[c], 1.0) << names[c];
}

TEST(HandcodedDwFull, TrajectoryCheckDetectsAOnePercentMassChange) {
  auto p = params();
  p["m1"] *= 1.01;
  const auto r = worst_over_bound(p, false);
  const double most = *std::max_element(r.begin(), r.end());
  RecordProperty("worst_over_bound", fmt(most));
  EXPECT_GT(most, 1.0);
}

TEST(HandcodedDwFull, ZeroInputStaysAtRest) {
  const DwFullResult r = run_handcoded_dw_full(params(), {}, 1.0, 1e-6, 1e-9, 0.1);
  EXPECT_EQ(r.times.size(), 11u);
  for (const auto& col : r.columns) EXPECT_EQ(col.back(), 0.0);
}

TEST(HandcodedDwFull, Errors) {
  HandcodedInputs bad;
  bad.tables["zr5"] = Table{{{0.0, 1.0}}};
  EXPECT_THROW(run_handcoded_dw_full(params(), bad, 1.0, 1e-6, 1e-8, 0.1), std::invalid_argument);
  auto p = params();
  p.erase("kt3");
  EXPECT_THROW(run_handcoded_dw_full(p, {}, 1.0, 1e-6, 1e-8, 0.1), std::invalid_argument);
  EXPECT_THROW(run_handcoded_dw_full(params(), {}, 0.0, 1e-6, 1e-8, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace vsim::bench
