// Shared by the vsim-vs-hand-coded benchmarks: counters and the ratio reporter.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace vsim::bench {

/// Steps per run, real-time factor (simulated seconds per wall second) and seconds per step.
inline void report_counters(benchmark::State& state, long steps, double duration) {
  const double runs = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["real_time_factor"] =
      benchmark::Counter(duration * runs, benchmark::Counter::kIsRate);
  state.counters["s_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * runs, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// The console table, plus the mean real time per benchmark function for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs)
      if (!r.error_occurred && r.iterations > 0)
        seconds[r.run_name.function_name] = r.GetAdjustedRealTime() * 1e-3;  // reported in ms
  }
  std::map<std::string, double> seconds;
};

}  // namespace vsim::bench
