// A 10 s double-wishbone quarter-car run (one side of spec M8 on a vertical slide, a four-bar
// closed by two position constraints; 12 DAE states in GGL index-2 form): vsim's engine, loaded
// from bench/double_wishbone_quarter.urdf, against a hand-coded IDA implementation of the same
// mechanism (bench/handcoded_dw_quarter.cpp) with the same tolerances, inputs and output grid.
// Reports real-time factor, cost per step and the vsim/hand-coded time ratio (target <= 3).
#include <benchmark/benchmark.h>

#include "bench_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "handcoded_dw_quarter.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using vsim::core::PiecewiseLinear;

constexpr double kDuration = 10.0, kRtol = 1e-6, kAtol = 1e-9, kDt = 0.005;

// A 2 cm road step up at 0.5 s and down at 5 s, and a 150 N load pulse (ramped) pulling the body
// down: up to 0.6 rad of upright rotation (the short M8 coupler turns the upright a lot), and
// the mechanism returns to nominal. (A 3 cm step down already throws the upright over the
// four-bar's toggle onto the other assembly branch; both implementations agree on that too.)
const std::map<std::string, std::vector<std::pair<double, double>>>& input_tables() {
  static const std::map<std::string, std::vector<std::pair<double, double>>> t = {
      {"zr", {{0.5, 0}, {0.5, 0.02}, {5.0, 0.02}, {5.0, 0}}},
      {"Fs", {{6.5, 0}, {6.7, -150}, {7.5, -150}, {7.7, 0}}}};
  return t;
}

std::string model_file() {
  return std::string(VSIM_SOURCE_DIR) + "/bench/double_wishbone_quarter.urdf";
}

struct VsimRun {
  long steps = 0;
  std::vector<double> final_values;
  double max_g = 0.0;
};

// track_drift: the largest |g| over the output grid (only for the cross-check, outside timing).
VsimRun run_vsim(const vsim::core::Model& model, bool analytic_jacobian, bool track_drift = false) {
  vsim::core::InputSchedule schedule(model.inputs.size());
  for (const auto& [name, rows] : input_tables())
    schedule.set(static_cast<std::size_t>(model.find_input(name)), PiecewiseLinear(rows));
  vsim::core::SolverOptions opt;
  opt.rtol = kRtol;
  opt.atol = kAtol;
  opt.analytic_jacobian = analytic_jacobian;
  vsim::core::Simulator sim(model, schedule, opt);
  vsim::core::OutputEvaluator ev(
      model, {model.find_output("zs"), model.find_output("zu"), model.find_output("D")});
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));
  std::vector<double> out;
  double max_g = 0.0;
  const long n = static_cast<long>(std::lround(kDuration / kDt));
  for (long k = 0; k <= n; ++k) {
    sim.advance_to(static_cast<double>(k) * kDt);
    ev.evaluate(sim.dae(), sim.y(), sim.rates(), out);
    benchmark::DoNotOptimize(out.data());
    if (track_drift) max_g = std::max(max_g, sim.constraint_violation().first);
  }
  return {sim.stats().steps, out, max_g};
}

vsim::bench::DwQuarterResult run_handcoded(const std::map<std::string, double>& params) {
  vsim::bench::HandcodedInputs in;
  for (const auto& [name, rows] : input_tables()) in.tables[name].rows = rows;
  return vsim::bench::run_handcoded_dw_quarter(params, in, kDuration, kRtol, kAtol, kDt);
}

std::map<std::string, double> model_parameters(const vsim::vehicles::Vehicle& v) {
  std::map<std::string, double> p;
  for (const auto& par : v.parameters) p[par.name] = par.value;
  return p;
}

void BM_Handcoded(benchmark::State& state) {
  const auto vehicle = vsim::vehicles::load_vehicle(model_file());
  const auto params = model_parameters(vehicle);
  long steps = 0;
  for (auto _ : state) steps = run_handcoded(params).steps;
  vsim::bench::report_counters(state, steps, kDuration);
}

void BM_Vsim(benchmark::State& state) {
  const auto vehicle = vsim::vehicles::load_vehicle(model_file());
  long steps = 0;
  for (auto _ : state) steps = run_vsim(*vehicle.model, true).steps;
  vsim::bench::report_counters(state, steps, kDuration);
}

void BM_VsimFiniteDifferenceJacobian(benchmark::State& state) {
  const auto vehicle = vsim::vehicles::load_vehicle(model_file());
  long steps = 0;
  for (auto _ : state) steps = run_vsim(*vehicle.model, false).steps;
  vsim::bench::report_counters(state, steps, kDuration);
}

BENCHMARK(BM_Handcoded)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Vsim)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_VsimFiniteDifferenceJacobian)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // Both implementations must compute the same motion before their times mean anything.
  const auto vehicle = vsim::vehicles::load_vehicle(model_file());
  const auto h = run_handcoded(model_parameters(vehicle));
  const auto v = run_vsim(*vehicle.model, true, true);
  const auto& hf = h.final_values;
  std::printf(
      "final (zs, zu, D) at t = %g s: vsim (%.9g, %.9g, %.9g), hand-coded (%.9g, %.9g, %.9g)\n",
      kDuration, v.final_values[0], v.final_values[1], v.final_values[2], hf[0], hf[1], hf[2]);
  std::printf("difference vsim - hand-coded: (%.3g, %.3g, %.3g) m\n", v.final_values[0] - hf[0],
              v.final_values[1] - hf[1], v.final_values[2] - hf[2]);
  std::printf(
      "steps: vsim %ld, hand-coded %ld (residuals %ld, Jacobians %ld); largest |g| over "
      "the output grid: vsim %.3g m, hand-coded %.3g m\n",
      v.steps, h.steps, h.residual_evals, h.jac_evals, v.max_g, h.max_g);

  vsim::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& s = reporter.seconds;
  if (s.count("BM_Handcoded") && s.count("BM_Vsim")) {
    const double ratio = s.at("BM_Vsim") / s.at("BM_Handcoded");
    std::printf("\nvsim / hand-coded time ratio: %.2f (target <= 3.0)\n", ratio);
    if (s.count("BM_VsimFiniteDifferenceJacobian"))
      std::printf("finite-difference Jacobian / analytic Jacobian: %.2f\n",
                  s.at("BM_VsimFiniteDifferenceJacobian") / s.at("BM_Vsim"));
  }
  benchmark::Shutdown();
  return 0;
}
