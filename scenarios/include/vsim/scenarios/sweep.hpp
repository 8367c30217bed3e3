// Parameter studies (`vsim sweep SWEEP.yaml`): the sweep file, its expansion into cases, and
// running the cases on worker threads in one process. See docs/sweeps.md.
#pragma once

#include <array>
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

/// The ride: case, as `vsim ride` options (the linear model from the wheels' road inputs).
struct RideCase {
  std::string model;  ///< resolved
  std::string parameter_set;
  std::string at = "equilibrium";
  std::vector<std::string> operating_inputs;  ///< "name=value"
  std::vector<std::string> outputs;           ///< empty: every output
  std::string controller;                     ///< resolved; empty: open loop
  std::string road;                           ///< "iso8608:C"
  double speed = 0.0;                         ///< m/s
  double n_min = 0.011, n_max = 2.83;         ///< cycles/m
};

/// One figure of `plots:` (docs/sweeps.md).
struct SweepPlot {
  enum class Kind { Lines, Tradeoff, Carpet };
  Kind kind = Kind::Lines;
  std::string file;  ///< PNG, relative to the output directory
  std::string title;
  /// Lines: y against x, one line per value of `lines` (a parameter or "controller"; empty:
  /// one line). Tradeoff: x and y are metrics, both minimised unless `maximise` names them;
  /// the Pareto front is marked. Carpet: `y` against the parameters `x` and `lines`.
  std::string x, y, lines;
  std::vector<std::string> maximise;
  bool log_x = false, log_y = false;
  int line = 0;
};

struct Sweep {
  enum class CaseKind { Scenario, Linearise, Ride };
  enum class Combine { Grid, Zip, Random, LatinHypercube };
  std::filesystem::path file;
  std::string name, description;
  CaseKind kind = CaseKind::Scenario;
  std::filesystem::path scenario;  ///< scenario: FILE, resolved
  LineariseCase linearise;
  RideCase ride;
  std::vector<SweepParameter> parameters;
  Combine combine = Combine::Grid;
  long samples = 0;        ///< random, latin_hypercube
  std::uint64_t seed = 1;  ///< random, latin_hypercube
  /// `controllers:` as written ("none" or a file), one set of cases each; empty: the case's
  /// own controller. `controller_files` holds them resolved ("" for none).
  std::vector<std::string> controllers, controller_files;
  std::vector<std::string> metrics;  ///< empty: every summary figure
  bool keep_runs = false;
  std::vector<SweepPlot> plots;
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

/// The messages between the processes (ranks) of a distributed sweep: what MPI gives (vsim's
/// MPI module, docs/sweeps.md), or an in-process stand-in. Only the thread that calls
/// run_sweep uses it.
class SweepTransport {
 public:
  virtual ~SweepTransport() = default;
  virtual int rank() const = 0;  ///< 0: the rank that hands out the cases and writes the files
  virtual int size() const = 0;
  virtual void send(int to, int tag, const std::string& bytes) = 0;
  /// Waits for the next message from any rank; sets its sender and tag.
  virtual std::string receive(int& from, int& tag) = 0;
};

/// A case's result as one message (what a rank sends to rank 0), bit for bit: the doubles are
/// copied, not printed.
std::string encode_case_result(const CaseResult& r);
CaseResult decode_case_result(const std::string& bytes);

struct SweepRunOptions {
  std::filesystem::path out_dir;
  int threads = 0;  ///< 0: every core (std::thread::hardware_concurrency); per rank with MPI
  bool resume = false;
  /// With more than one rank: rank 0 hands out the cases one at a time as ranks ask for them
  /// (dynamic load balancing) and gathers the results; the other ranks only run cases. Rank 0
  /// runs cases too, on its own `threads` worker threads, while its calling thread serves.
  SweepTransport* transport = nullptr;
  /// Called (from one thread at a time) after each case: done, to do, failures so far.
  std::function<void(long done, long total, long failed)> progress;
};

struct SweepSummary {
  long cases = 0, run = 0, skipped = 0, failed = 0;
  int threads = 0;  ///< worker threads per rank
  int ranks = 1;    ///< processes (MPI ranks)
  double wall_time = 0.0;
  std::filesystem::path results, sweep_json;
  std::vector<std::filesystem::path> plots;  ///< the PNGs of plots:
};

/// Runs the cases on worker threads (dynamic: each takes the next case when it is free) and
/// writes OUT/results.csv (one row per case, appended as cases finish and rewritten in case
/// order at the end) and OUT/sweep.json. With resume, the cases already in results.csv are
/// kept and not run again. On a rank other than 0 of a distributed sweep, only runs the cases
/// rank 0 gives it (writing no files) and returns the count it ran.
SweepSummary run_sweep(const Sweep& sweep, const SweepRunOptions& options);

/// The points (x, y) not dominated by another: q dominates p when it is no worse in both and
/// better in one, each coordinate minimised (maximised where `maximise` says). Indices in
/// increasing x. O(n log n); points with a NaN are never on the front.
std::vector<std::size_t> pareto_front(const std::vector<std::array<double, 2>>& points,
                                      std::array<bool, 2> maximise = {false, false});

/// Draws the sweep's `plots:` from OUT/results.csv (the rows with status ok) through gnuplot;
/// returns the PNGs written (OUT/FILE). A metric the results do not have is a SweepError
/// naming the sweep file, the plot's line and the metrics there are.
std::vector<std::filesystem::path> write_sweep_plots(const Sweep& sweep,
                                                     const std::filesystem::path& out_dir);

/// The dry-run listing: a table of case id, controller and parameter values.
std::string describe_cases(const Sweep& sweep, const std::vector<SweepCase>& cases);

}  // namespace vsim::scenarios
