// Parameter studies (`vsim sweep SWEEP.yaml`): the sweep file, its expansion into cases, and
// running the cases on worker threads in one process. See docs/sweeps.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vsim/files/error.hpp"

namespace vsim::scenarios {

/// A user-facing sweep-file error: "FILE:LINE: key 'k': what was expected".
class SweepError : public files::FileError {
 public:
  using files::FileError::FileError;
};

/// One entry of `parameters:`.
struct SweepParameter {
  enum class Kind { Values, Range, LogRange, Random };
  enum class Distribution { Uniform, Normal, Lognormal };
  std::string name;  ///< a model parameter
  Kind kind = Kind::Values;
  std::vector<double> values;   ///< Values: as given; Range/LogRange: the `steps` points
  double from = 0.0, to = 0.0;  ///< Range/LogRange: the bounds; Random uniform: the bounds
  int steps = 0;                ///< Range/LogRange (0 when not given, random/LHS only)
  Distribution distribution = Distribution::Uniform;
  double mean = 0.0, std = 0.0;  ///< Random normal: of the value; lognormal: of its log
  int line = 0;

  /// The value at cumulative probability u in (0, 1): the inverse CDF of the parameter seen as
  /// a distribution (values: uniform over the list; range: uniform on [from, to]; log_range:
  /// log-uniform; random: its distribution). What random and Latin-hypercube sampling use.
  double quantile(double u) const;
};

/// The linearise: case, as `vsim linearise` options.
struct LineariseCase {
  std::string model;  ///< resolved against the sweep file's folder
  std::string parameter_set;
  std::string at = "equilibrium";
  std::vector<std::string> operating_inputs;  ///< "name=value"
  std::vector<std::string> inputs, outputs;   ///< empty: all the model declares
  std::string controller;                     ///< resolved; empty: open loop
};

struct Sweep {
  enum class CaseKind { Scenario, Linearise };
  enum class Combine { Grid, Zip, Random, LatinHypercube };
  std::filesystem::path file;
  std::string name, description;
  CaseKind kind = CaseKind::Scenario;
  std::filesystem::path scenario;  ///< scenario: FILE, resolved
  LineariseCase linearise;
  std::vector<SweepParameter> parameters;
  Combine combine = Combine::Grid;
  long samples = 0;        ///< random, latin_hypercube
  std::uint64_t seed = 1;  ///< random, latin_hypercube
  /// `controllers:` as written ("none" or a file), one set of cases each; empty: the case's
  /// own controller. `controller_files` holds them resolved ("" for none).
  std::vector<std::string> controllers, controller_files;
  std::vector<std::string> metrics;  ///< empty: every summary figure
  bool keep_runs = false;
};

Sweep load_sweep(const std::filesystem::path& file);
/// As load_sweep, from text; relative paths resolve against `base_dir`.
Sweep load_sweep_from_string(const std::string& yaml, const std::string& display_name,
                             const std::filesystem::path& base_dir);

/// One case: an id (1, 2, ...), the controller alternative (index into Sweep::controllers, or
/// -1 without `controllers:`) and one value per parameter.
struct SweepCase {
  int id = 0;
  int controller = -1;
  std::vector<double> values;
};

/// The cases in id order: controllers outermost, then grid (first parameter slowest), zip
/// (the i-th value of each), random or Latin-hypercube samples (SweepRng, seeded by `seed`).
std::vector<SweepCase> expand_cases(const Sweep& sweep);

/// A parameter value as written to results.csv and passed to the model: "%.17g", which reads
/// back to the same double.
std::string format_value(double v);

/// The portable random-number generator of the sampling: xoshiro256** (Blackman & Vigna
/// 2018) seeded through SplitMix64. Its integer stream is defined bit for bit, unlike the
/// std:: distributions; uniform() is (x >> 11) * 2^-53 + 2^-54, in (0, 1).
class SweepRng {
 public:
  explicit SweepRng(std::uint64_t seed);
  std::uint64_t next();
  double uniform();
  /// An integer in [0, n), unbiased (rejection of the top partial block).
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

/// The standard normal inverse CDF (Acklam's rational approximation refined by one Halley
/// step on erfc): relative error below 1e-15 on (0, 1).
double normal_quantile(double u);

/// The outcome of one case.
struct CaseResult {
  int id = 0;
  bool ok = false;
  std::string error;                                    ///< when !ok
  std::vector<std::pair<std::string, double>> metrics;  ///< every figure the case gives
  double wall_time = 0.0;
};

/// Runs one case (its run directory, for scenario cases, is `run_dir`; removed afterwards
/// unless keep_runs). Never throws for a failing case: the error is in the result.
CaseResult run_case(const Sweep& sweep, const SweepCase& c, const std::filesystem::path& run_dir);

struct SweepRunOptions {
  std::filesystem::path out_dir;
  int threads = 0;  ///< 0: every core (std::thread::hardware_concurrency)
  bool resume = false;
  /// Called (from one thread at a time) after each case: done, to do, failures so far.
  std::function<void(long done, long total, long failed)> progress;
};

struct SweepSummary {
  long cases = 0, run = 0, skipped = 0, failed = 0;
  int threads = 0;
  double wall_time = 0.0;
  std::filesystem::path results, sweep_json;
};

/// Runs the cases on worker threads (dynamic: each takes the next case when it is free) and
/// writes OUT/results.csv (one row per case, appended as cases finish and rewritten in case
/// order at the end) and OUT/sweep.json. With resume, the cases already in results.csv are
/// kept and not run again.
SweepSummary run_sweep(const Sweep& sweep, const SweepRunOptions& options);

/// The dry-run listing: a table of case id, controller and parameter values.
std::string describe_cases(const Sweep& sweep, const std::vector<SweepCase>& cases);

}  // namespace vsim::scenarios
