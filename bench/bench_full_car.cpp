// A 15 s full-car run (thesis Ch. 7 model, Sharp actuators, 22 DAE states): vsim's engine,
// loaded from vehicles/models/full_car.urdf, against a hand-coded IDA implementation of the same
// linear equations (bench/handcoded_full_car.cpp) with the same tolerances, inputs and output
// grid. Reports real-time factor, cost per step and the vsim/hand-coded time ratio
// (target <= 3 now, 1.5 long-term).
#include <benchmark/benchmark.h>

#include "bench_common.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "handcoded_full_car.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using vsim::core::PiecewiseLinear;

constexpr double kDuration = 15.0, kRtol = 1e-6, kAtol = 1e-9, kDt = 0.005;

// Braking pitch moment, a right-side road step, a roll moment (cornering) and an actuator pulse.
const std::map<std::string, std::vector<std::pair<double, double>>>& input_tables() {
  static const std::map<std::string, std::vector<std::pair<double, double>>> t = {
      {"Ttheta", {{0.5, 0}, {0.8, 3924}, {3.3, 3924}, {3.6, 0}}},
      {"zr1", {{5.0, 0}, {5.0, 0.02}}},
      {"zr3", {{5.16667, 0}, {5.16667, 0.02}}},
      {"Tphi", {{8.0, 0}, {9.0, 2000}, {11.0, 2000}, {12.0, 0}}},
      {"u2", {{13.0, 0}, {13.0, 0.01}, {13.5, 0.01}, {13.5, 0}}}};
  return t;
}

std::string model_file() { return std::string(VSIM_SOURCE_DIR) + "/vehicles/models/full_car.urdf"; }

struct VsimRun {
  long steps = 0;
  std::vector<double> final_values;
};

VsimRun run_vsim(const vsim::core::Model& model, bool analytic_jacobian) {
  vsim::core::InputSchedule schedule(model.inputs.size());
  for (const auto& [name, rows] : input_tables())
    schedule.set(static_cast<std::size_t>(model.find_input(name)), PiecewiseLinear(rows));
  vsim::core::SolverOptions opt;
  opt.rtol = kRtol;
  opt.atol = kAtol;
  opt.analytic_jacobian = analytic_jacobian;
  vsim::core::Simulator sim(model, schedule, opt);
  vsim::core::OutputEvaluator ev(model, {model.find_output("zs"), model.find_output("ztheta"),
                                         model.find_output("zphi")});
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));
  std::vector<double> out;
  const long n = static_cast<long>(std::lround(kDuration / kDt));
  for (long k = 0; k <= n; ++k) {
    sim.advance_to(static_cast<double>(k) * kDt);
    ev.evaluate(sim.dae(), sim.y(), sim.rates(), out);
    benchmark::DoNotOptimize(out.data());
  }
  return {sim.stats().steps, out};
}

vsim::bench::HandcodedResult run_handcoded(const std::map<std::string, double>& params) {
  vsim::bench::HandcodedInputs in;
  for (const auto& [name, rows] : input_tables()) in.tables[name].rows = rows;
  return vsim::bench::run_handcoded_full_car(params, in, kDuration, kRtol, kAtol, kDt);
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
  const auto v = run_vsim(*vehicle.model, true);
  std::printf("final (zs, ztheta, zphi): vsim (%.9g, %.9g, %.9g), hand-coded (%.9g, %.9g, %.9g)\n",
              v.final_values[0], v.final_values[1], v.final_values[2], h.final_zs, h.final_ztheta,
              h.final_zphi);

  vsim::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& s = reporter.seconds;
  if (s.count("BM_Handcoded") && s.count("BM_Vsim")) {
    const double ratio = s.at("BM_Vsim") / s.at("BM_Handcoded");
    std::printf("\nvsim / hand-coded time ratio: %.2f (target <= 3.0; long-term 1.5)\n", ratio);
    if (s.count("BM_VsimFiniteDifferenceJacobian"))
      std::printf("finite-difference Jacobian / analytic Jacobian: %.2f\n",
                  s.at("BM_VsimFiniteDifferenceJacobian") / s.at("BM_Vsim"));
  }
  benchmark::Shutdown();
  return 0;
}
