// bench_vsim: the benchmark table of issue 12 (speed), item 7. One program, one table; every
// ratio is measured in this run against baselines timed in this run, and every row checks its
// trajectory against a reference so that a speed-up which changes the answers shows. See
// bench/README.md for how to read the table.
//
//   bench_vsim [--repeats N] [--quick] [--only SUBSTRING] [--out DIR] [--wall]
//              [--write-references]
//
// --repeats N   timed repetitions per case (median; default 7; cheap cases repeat more)
// --quick       one repetition, chain 5 and 10 only (a smoke run, seconds)
// --only S      only the cases whose id contains S (the baselines always run)
// --out DIR     scratch directory for run outputs and the chain plot (default build/bench_out)
// --wall        time by the wall clock; the default is CPU time (of this process for the
//               in-process cases, user + system of the child for the whole-process ones), which
//               other programs on the machine do not inflate, so the ratios hold under load
// --write-references  re-create bench/reference/*.csv from tighter-tolerance runs (rtol and
//               atol / 100) of the current code; done once when the references are created,
//               never by `make bench`
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "compiled_parts.hpp"  // the [HFC+], [HDWF+] rows
#include "handcoded_dw_full.hpp"
#include "handcoded_dw_quarter.hpp"
#include "handcoded_full_car.hpp"
#include "mujoco_full_car.hpp"
#include "vsim/core/equilibrium.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Rows = std::vector<std::pair<double, double>>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const fs::path kSource = VSIM_SOURCE_DIR;
const fs::path kReferenceDir = kSource / "bench" / "reference";

struct Options {
  int repeats = 7;
  bool quick = false, write_references = false, wall = false;
  std::string only;
  fs::path out = fs::path(VSIM_BINARY_DIR) / "bench_out";
};
Options opt;

bool selected(const std::string& id) {
  return opt.only.empty() || id.find(opt.only) != std::string::npos;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The clock of the timings: this process's CPU time, or (--wall) the wall clock.
double timer_now() {
  if (opt.wall) return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? kNaN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median time of f() by timer_now(); at least opt.repeats runs, and cheap functions repeat
// until about `budget` seconds of wall time are spent (at most max_runs).
double median_time(const std::function<void()>& f, double budget = 1.0, int max_runs = 51) {
  std::vector<double> t;
  const auto start = Clock::now();
  do {
    const double t0 = timer_now();
    f();
    t.push_back(timer_now() - t0);
  } while (static_cast<int>(t.size()) < opt.repeats ||
           (!opt.quick && seconds_since(start) < budget && static_cast<int>(t.size()) < max_runs));
  return median(t);
}

// ----------------------------------------------------------------------------------------------
// The table.

struct Row {
  std::string id, name;
  double rtf = kNaN;  // simulated seconds per wall second
  long steps = -1, res = -1, jac = -1, nlf = -1, etf = -1;
  std::string cost;         // wall time per simulated second, per step, or per call
  double value = kNaN;      // the compared quantity (a ratio, or a time in seconds)
  std::string value_text;   // e.g. "3.1x HFC"
  double target = kNaN;     // upper bound for value
  std::string target_text;  // e.g. "<= 1.5x"
  std::string check = "-";  // PASS / FAIL and the worst error over its bound
};
std::vector<Row> table;

Row make_row(std::string id, std::string name) {
  Row r;
  r.id = std::move(id);
  r.name = std::move(name);
  return r;
}
std::vector<std::string> notes;

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

std::string time_text(double s) {
  if (!(s == s)) return "-";
  if (s < 1e-3) return fmt("%.1f us", s * 1e6);
  if (s < 1.0) return fmt("%.2f ms", s * 1e3);
  return fmt("%.3f s", s);
}

std::string count(long n) {
  return n < 0 ? "-" : std::to_string(n);
}

std::string verdict(const Row& r) {
  if (!(r.value == r.value) || !(r.target == r.target)) return "";
  if (r.value <= r.target) return "met";
  return "missed by " + fmt("%.2fx", r.value / r.target);
}

void print_table() {
  std::printf("\n%-46s %8s %7s %7s %6s %9s %13s %16s %-8s %-16s %s\n", "case", "RTF", "steps",
              "res", "jac", "fail nl+et", "cost", "ratio", "target", "", "check");
  std::printf("%s\n", std::string(160, '-').c_str());
  for (const auto& r : table) {
    const std::string fails = r.nlf < 0 ? "-" : std::to_string(r.nlf) + "+" + std::to_string(r.etf);
    std::printf("%-46s %8s %7s %7s %6s %9s %13s %16s %-8s %-16s %s\n", r.name.c_str(),
                r.rtf == r.rtf ? fmt("%.1f", r.rtf).c_str() : "-", count(r.steps).c_str(),
                count(r.res).c_str(), count(r.jac).c_str(), fails.c_str(), r.cost.c_str(),
                r.value_text.c_str(), r.target_text.c_str(), verdict(r).c_str(), r.check.c_str());
  }
  for (const auto& n : notes) std::printf("%s\n", n.c_str());
}

// ----------------------------------------------------------------------------------------------
// Trajectories: columns by name on a time grid, CSV in and out, and the check.

struct Traj {
  std::vector<std::string> names;  // without "time"
  std::vector<double> t;
  std::vector<std::vector<double>> c;  // c[column][row]
};

Traj read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  Traj tr;
  std::string line;
  std::getline(in, line);
  {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    while (std::getline(ss, cell, ',')) tr.names.push_back(cell);
  }
  tr.c.resize(tr.names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    char* end = nullptr;
    tr.t.push_back(std::strtod(p, &end));
    for (auto& col : tr.c) {
      p = end + 1;
      col.push_back(std::strtod(p, &end));
    }
  }
  return tr;
}

// Every row at a multiple of `every` seconds.
void write_csv_subsampled(const Traj& tr, const fs::path& file, double every) {
  std::ofstream out(file);
  out << "time";
  for (const auto& n : tr.names) out << "," << n;
  out << "\n";
  char b[32];
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const double q = tr.t[k] / every;
    if (std::abs(q - std::round(q)) > 1e-6) continue;
    std::snprintf(b, sizeof b, "%.12g", tr.t[k]);
    out << b;
    for (const auto& col : tr.c) {
      std::snprintf(b, sizeof b, ",%.15g", col[k]);
      out << b;
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

// Worst |run - ref| per shared column over the reference's rows (matched by time).
using Errors = std::map<std::string, double>;
Errors worst_errors(const Traj& run, const Traj& ref) {
  std::map<long long, std::size_t> row_of;  // time in ns -> run row
  for (std::size_t k = 0; k < run.t.size(); ++k) row_of[std::llround(run.t[k] * 1e9)] = k;
  Errors e;
  for (std::size_t rc = 0; rc < ref.names.size(); ++rc) {
    const auto it = std::find(run.names.begin(), run.names.end(), ref.names[rc]);
    if (it == run.names.end()) continue;
    const auto& a = run.c[static_cast<std::size_t>(it - run.names.begin())];
    double err = 0.0;
    bool any = false;
    for (std::size_t k = 0; k < ref.t.size(); ++k) {
      const auto r = row_of.find(std::llround(ref.t[k] * 1e9));
      if (r == row_of.end()) continue;
      err = std::max(err, std::abs(a[r->second] - ref.c[rc][k]));
      any = true;
    }
    if (any) e[ref.names[rc]] = err;
  }
  return e;
}

// The check of a run against a reference: per signal, the worst error must stay within
//   allowed = max(K (rtol scale + atol), 3 * baseline error),
// scale = the signal's largest |reference value|, K = 100 (the bound of the hand-coded tests:
// two global errors, each within some tens of local error bounds), and `baseline` the worst
// error of the same signal in the run the reference was made against (the code at the commit
// that stored the references, or the hand-coded program at the same tolerance): a run may not
// become less accurate than that by more than 3x. Reported: worst error / allowed.
struct Check {
  bool ok = false;
  double worst = kNaN;  // worst error / allowed
  std::string column;
};

Check compare(const Traj& run, const Traj& ref, double rtol, double atol, double K = 100.0,
              const Errors& baseline = {}) {
  Check ch;
  const Errors e = worst_errors(run, ref);
  double worst = 0.0;
  for (const auto& [name, err] : e) {
    const auto& col = ref.c[static_cast<std::size_t>(
        std::find(ref.names.begin(), ref.names.end(), name) - ref.names.begin())];
    double scale = 0.0;
    for (double x : col) scale = std::max(scale, std::abs(x));
    double allowed = K * (rtol * scale + atol);
    if (const auto b = baseline.find(name); b != baseline.end())
      allowed = std::max(allowed, 3 * b->second);
    const double w = err / allowed;
    if (w >= worst || ch.column.empty()) worst = std::max(worst, w), ch.column = name;
  }
  ch.worst = worst;
  ch.ok = !e.empty() && worst <= 1.0;
  if (e.empty()) ch.column = "no common rows";
  return ch;
}

void write_errors(const Errors& e, const fs::path& f) {
  std::ofstream out(f);
  out << "signal,worst_abs_error\n";
  char b[64];
  for (const auto& [n, x] : e) {
    std::snprintf(b, sizeof b, "%.6g", x);
    out << n << "," << b << "\n";
  }
}

Errors read_errors(const fs::path& f) {
  Errors e;
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma != std::string::npos)
      e[line.substr(0, comma)] = std::strtod(line.c_str() + comma + 1, nullptr);
  }
  return e;
}

std::string check_text(const Check& c, const std::string& against) {
  if (!(c.worst == c.worst)) return "FAIL (" + c.column + ")";
  return std::string(c.ok ? "PASS " : "FAIL ") + fmt("%.2g", c.worst) + " of bound (" + c.column +
         ") vs " + against;
}

// A baseline's own accuracy, shown but not judged (the baselines are not under test).
std::string info_text(const Check& c, const std::string& against) {
  return "info " + fmt("%.2g", c.worst) + " of bound (" + c.column + ") vs " + against;
}

Traj traj3(const std::vector<double>& t, const std::vector<std::array<double, 3>>& v,
           std::array<const char*, 3> names) {
  Traj tr;
  tr.names = {names[0], names[1], names[2]};
  tr.t = t;
  tr.c.assign(3, {});
  for (const auto& r : v)
    for (int j = 0; j < 3; ++j)
      tr.c[static_cast<std::size_t>(j)].push_back(r[static_cast<std::size_t>(j)]);
  return tr;
}

// ----------------------------------------------------------------------------------------------
// Models and inputs.

std::map<std::string, double> parameters(const vsim::vehicles::Vehicle& v) {
  std::map<std::string, double> p;
  for (const auto& par : v.parameters) p[par.name] = par.value;
  return p;
}

// The 15 s full-car inputs of bench_full_car.cpp = bench/scenarios/full_car_15s.yaml.
const std::map<std::string, Rows> kFullCarInputs = {
    {"Ttheta", {{0.5, 0}, {0.8, 3924}, {3.3, 3924}, {3.6, 0}}},
    {"zr1", {{5.0, 0}, {5.0, 0.02}}},
    {"zr3", {{5.16667, 0}, {5.16667, 0.02}}},
    {"Tphi", {{8.0, 0}, {9.0, 2000}, {11.0, 2000}, {12.0, 0}}},
    {"u2", {{13.0, 0}, {13.0, 0.01}, {13.5, 0.01}, {13.5, 0}}}};
constexpr double kFcDuration = 15.0, kFcRtol = 1e-6, kFcAtol = 1e-9, kFcDt = 0.005;

// The 10 s double-wishbone quarter-car inputs of bench_double_wishbone.cpp.
const std::map<std::string, Rows> kDwqInputs = {
    {"zr", {{0.5, 0}, {0.5, 0.02}, {5.0, 0.02}, {5.0, 0}}},
    {"Fs", {{6.5, 0}, {6.7, -150}, {7.5, -150}, {7.7, 0}}}};
constexpr double kDwqDuration = 10.0;

vsim::bench::HandcodedInputs handcoded_inputs(const std::map<std::string, Rows>& tables) {
  vsim::bench::HandcodedInputs in;
  for (const auto& [name, rows] : tables) in.tables[name].rows = rows;
  return in;
}

struct InProcess {
  vsim::core::SolverStats stats;
  Traj traj;
};

// vsim in-process on the output grid k dt (the loop of bench_full_car.cpp).
InProcess run_vsim(const vsim::core::Model& model, const std::map<std::string, Rows>& tables,
                   std::array<const char*, 3> outputs, double duration, double rtol, double atol,
                   double dt) {
  vsim::core::InputSchedule schedule(model.inputs.size());
  for (const auto& [name, rows] : tables)
    schedule.set(static_cast<std::size_t>(model.find_input(name)),
                 vsim::core::PiecewiseLinear(rows));
  vsim::core::SolverOptions so;
  so.rtol = rtol;
  so.atol = atol;
  vsim::core::Simulator sim(model, schedule, so);
  vsim::core::OutputEvaluator ev(model,
                                 {model.find_output(outputs[0]), model.find_output(outputs[1]),
                                  model.find_output(outputs[2])});
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));
  std::vector<double> out, times;
  std::vector<std::array<double, 3>> vals;
  const long n = std::lround(duration / dt);
  for (long k = 0; k <= n; ++k) {
    sim.advance_to(static_cast<double>(k) * dt);
    ev.evaluate(sim.dae(), sim.y(), sim.rates(), out);
    times.push_back(sim.time());
    vals.push_back({out[0], out[1], out[2]});
  }
  return {sim.stats(), traj3(times, vals, outputs)};
}

// ----------------------------------------------------------------------------------------------
// Processes.

struct ProcessTime {
  double wall = 0.0, cpu = 0.0;
};

ProcessTime run_process(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ) != 0)
    throw std::runtime_error("cannot start " + argv[0]);
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  ProcessTime pt;
  pt.wall = seconds_since(t0);
  posix_spawn_file_actions_destroy(&fa);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(argv[0] + " failed (status " + std::to_string(status) + ")");
  pt.cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return pt;
}

ProcessTime median_process(const std::vector<std::string>& argv, int runs) {
  std::vector<double> w, c;
  for (int i = 0; i < runs; ++i) {
    const auto p = run_process(argv);
    w.push_back(p.wall);
    c.push_back(p.cpu);
  }
  return {median(w), median(c)};
}

// A process's time by the bench's clock: its user + system CPU time, or (--wall) its wall time.
double timed(const ProcessTime& p) {
  return opt.wall ? p.wall : p.cpu;
}

// ----------------------------------------------------------------------------------------------
// Scenario runs (in-process, through scenarios::run_scenario: model load, controller, output
// sampling and CSV writing included, as `vsim run` does them).

struct ScenarioRun {
  double wall = 0.0, duration = 0.0;
  vsim::core::SolverStats stats;
  Traj traj;
  double rtol = 0.0, atol = 0.0;
};

// The scenario at rtol and atol / 100, every 0.1 s, as bench/reference/<id>.csv.
void write_reference(vsim::scenarios::Scenario sc, const std::string& id, const Traj& current) {
  vsim::scenarios::RunOptions ro;
  ro.out_dir = opt.out / (id + "_reference");
  ro.quiet = true;
  sc.solver.rtol /= 100;
  sc.solver.atol /= 100;
  const auto ref = vsim::scenarios::run_scenario(sc, ro);
  const fs::path f = kReferenceDir / (id + ".csv");
  write_csv_subsampled(read_csv(ref.timeseries), f, 0.1);
  write_errors(worst_errors(current, read_csv(f)), kReferenceDir / (id + ".baseline_error.csv"));
  std::printf("  wrote %s and %s.baseline_error.csv\n", f.c_str(), id.c_str());
}

ScenarioRun run_scenario_timed(vsim::scenarios::Scenario sc, const std::string& id) {
  vsim::scenarios::RunOptions ro;
  ro.out_dir = opt.out / id;
  ro.quiet = true;
  ScenarioRun r;
  r.duration = sc.duration;
  r.rtol = sc.solver.rtol;
  r.atol = sc.solver.atol;
  vsim::scenarios::RunResult last;
  r.wall = median_time([&] { last = vsim::scenarios::run_scenario(sc, ro); }, 0.0);
  r.stats = last.stats;
  r.traj = read_csv(last.timeseries);
  if (opt.write_references) write_reference(sc, id, r.traj);
  return r;
}

std::string reference_check(const ScenarioRun& r, const std::string& id) {
  const fs::path f = kReferenceDir / (id + ".csv");
  if (!fs::exists(f)) return "no reference (" + f.filename().string() + ")";
  return check_text(compare(r.traj, read_csv(f), r.rtol, r.atol, 100.0,
                            read_errors(kReferenceDir / (id + ".baseline_error.csv"))),
                    "stored ref");
}

void fill_run(Row& row, const vsim::core::SolverStats& s, double wall, double duration) {
  row.rtf = duration / wall;
  row.steps = s.steps;
  row.res = s.residual_evals;
  row.jac = s.jacobian_evals;
  row.nlf = s.nonlinear_failures;
  row.etf = s.error_test_failures;
  row.cost = time_text(wall / duration) + "/s";
}

// fill_run for a hand-coded baseline's result (HandcodedResult, DwFullResult: the same counts).
template <class Result>
void fill_handcoded(Row& row, const Result& h, double wall, double duration) {
  row.rtf = duration / wall;
  row.steps = h.steps;
  row.res = h.residual_evals;
  row.jac = h.jac_evals;
  row.nlf = h.nonlinear_failures;
  row.etf = h.error_test_failures;
  row.cost = time_text(wall / duration) + "/s";
}

// ----------------------------------------------------------------------------------------------
// The synthetic chain: n links on pins about +Y, each a 0.4 m bar (2 kg), a strut (spring and
// damper) across every pin, a pitch moment on the last link (ramped pulses); no gravity, so
// the motion is smooth and damped and tolerance-controlled runs agree.

std::string chain_urdf(int n) {
  const double L = 0.4, m = 2.0, I = m * L * L / 12;
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<robot name=\"chain" << n
    << "\" xmlns:vsim=\"https://github.com/vsim/vsim\">\n<link name=\"world\"/>\n";
  for (int i = 1; i <= n; ++i)
    s << "<link name=\"l" << i << "\"><inertial><origin xyz=\"" << L / 2 << " 0 0\"/><mass value=\""
      << m << "\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"" << I << "\" iyz=\"0\" izz=\""
      << I << "\"/></inertial></link>\n";
  for (int i = 1; i <= n; ++i) {
    s << "<joint name=\"j" << i << "\" type=\"continuous\"><parent link=\""
      << (i == 1 ? std::string("world") : "l" + std::to_string(i - 1)) << "\"/><child link=\"l" << i
      << "\"/><origin xyz=\"" << (i == 1 ? 0.0 : L) << " 0 " << (i == 1 ? 1.0 : 0.0)
      << "\"/><axis xyz=\"0 1 0\"/></joint>\n";
    if (i == 1)
      s << "<vsim:point name=\"a1\" link=\"world\" xyz=\"" << -0.25 * L << " 0 1.1\"/>\n";
    else
      s << "<vsim:point name=\"a" << i << "\" link=\"l" << i - 1 << "\" xyz=\"" << 0.75 * L
        << " 0 0.1\"/>\n";
    s << "<vsim:point name=\"b" << i << "\" link=\"l" << i << "\" xyz=\"" << 0.25 * L
      << " 0 0.1\"/>\n";
    s << "<vsim:strut name=\"s" << i << "\" point1=\"a" << i << "\" point2=\"b" << i
      << "\" stiffness=\"2e4\" damping=\"100\"/>\n";
  }
  s << "<vsim:input name=\"T\" unit=\"N*m\"/>\n<vsim:moment name=\"load\" link=\"l" << n
    << "\" axis=\"0 1 0\" input=\"T\"/>\n";
  s << "<vsim:output name=\"q1\" type=\"joint_position\" joint=\"j1\" unit=\"rad\"/>\n";
  s << "<vsim:output name=\"qmid\" type=\"joint_position\" joint=\"j" << (n + 1) / 2
    << "\" unit=\"rad\"/>\n";
  s << "<vsim:output name=\"qn\" type=\"joint_position\" joint=\"j" << n << "\" unit=\"rad\"/>\n";
  s << "</robot>\n";
  return s.str();
}

// 5 s: a moment pulse on the last link every second, alternating in sign, so the chain keeps
// moving and the step count stays comparable between sizes.
std::string chain_scenario(const fs::path& model) {
  std::string rows;
  for (int k = 0; k < 5; ++k) {
    const double t = 0.1 + k, a = k % 2 ? -20.0 : 20.0;
    char b[160];
    std::snprintf(b, sizeof b, "%s[%g, 0], [%g, %g], [%g, %g], [%g, 0]", k ? ", " : "", t, t + 0.1,
                  a, t + 0.5, a, t + 0.6);
    rows += b;
  }
  return "name: chain\nmodel: " + model.string() + "\nduration: 5\ninputs:\n  T: {table: [" + rows +
         "]}\noutput:\n  dt: 0.01\n  signals: [q1, qmid, qn]\n";
}

// ----------------------------------------------------------------------------------------------
// Linearisation: eigenvalues, sorted, to compare against a stored reference.

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(),
                                       es.eigenvalues().data() + es.eigenvalues().size());
  return ev;
}

// Worst over the reference eigenvalues of |nearest computed - ref| / (1e-6 |ref| + 1e-6).
Check compare_eigenvalues(const std::vector<std::complex<double>>& ev,
                          const std::vector<std::complex<double>>& ref) {
  Check c;
  c.column = "eigenvalues";
  if (ev.size() != ref.size()) {
    c.worst = kNaN;
    c.column =
        "eigenvalue count " + std::to_string(ev.size()) + " vs " + std::to_string(ref.size());
    return c;
  }
  double worst = 0.0;
  for (const auto& r : ref) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : ev) best = std::min(best, std::abs(e - r));
    worst = std::max(worst, best / (1e-6 * std::abs(r) + 1e-6));
  }
  c.worst = worst;
  c.ok = worst <= 1.0;
  return c;
}

void write_eigenvalues(const std::vector<std::complex<double>>& ev, const fs::path& f) {
  std::ofstream out(f);
  out << "re,im\n";
  char b[64];
  for (const auto& e : ev) {
    std::snprintf(b, sizeof b, "%.15g,%.15g\n", e.real(), e.imag());
    out << b;
  }
}

std::vector<std::complex<double>> read_eigenvalues(const fs::path& f) {
  const Traj t = read_csv(f);  // first column parsed as "time"
  std::vector<std::complex<double>> ev;
  for (std::size_t k = 0; k < t.t.size(); ++k) ev.emplace_back(t.t[k], t.c[0][k]);
  return ev;
}

// ----------------------------------------------------------------------------------------------

int usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--repeats N] [--quick] [--only SUBSTRING] [--out DIR] [--wall] "
               "[--write-references]\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc)
      opt.repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--quick")
      opt.quick = true, opt.repeats = 1;
    else if (a == "--only" && i + 1 < argc)
      opt.only = argv[++i];
    else if (a == "--out" && i + 1 < argc)
      opt.out = argv[++i];
    else if (a == "--write-references")
      opt.write_references = true;
    else if (a == "--wall")
      opt.wall = true;
    else
      return usage(argv[0]);
  }
  fs::create_directories(opt.out);
  if (opt.write_references) fs::create_directories(kReferenceDir);
  const auto bench_start = Clock::now();
  std::printf("bench_vsim: %d repeat(s) per case (median), timed by %s, scratch %s, %s\n",
              opt.repeats, opt.wall ? "the wall clock" : "CPU time", opt.out.c_str(),
              vsim::bench::mujoco_version().c_str());
  std::fflush(stdout);

  // ---- Baseline: the hand-coded 7-DOF full car, 15 s (the unit of the "per simulated second"
  // measures).
  const auto fc = vsim::vehicles::load_vehicle(kSource / "vehicles/models/full_car.urdf");
  const auto fc_params = parameters(fc);
  const auto fc_in = handcoded_inputs(kFullCarInputs);
  vsim::bench::HandcodedResult hfc;
  const double t_hfc = median_time([&] {
    hfc =
        vsim::bench::run_handcoded_full_car(fc_params, fc_in, kFcDuration, kFcRtol, kFcAtol, kFcDt);
  });
  const double hfc_per_s = t_hfc / kFcDuration;
  const Traj hfc_traj = traj3(hfc.times, hfc.zs_ztheta_zphi, {"zs", "ztheta", "zphi"});
  {
    Row r = make_row("baseline_full_car", "[HFC] hand-coded full car (IDA) 15 s");
    fill_handcoded(r, hfc, t_hfc, kFcDuration);
    r.value_text = "1 (unit)";
    const auto tight = vsim::bench::run_handcoded_full_car(fc_params, fc_in, kFcDuration,
                                                           kFcRtol / 100, kFcAtol / 100, kFcDt);
    r.check = info_text(
        compare(hfc_traj, traj3(tight.times, tight.zs_ztheta_zphi, {"zs", "ztheta", "zphi"}),
                kFcRtol, kFcAtol),
        "HFC tol/100");
    table.push_back(r);
  }
  // Debian's SUNDIALS is compiled without optimisation (docs/performance.md, "The baselines"):
  // the same program with the N_Vector operations, the matrix zeroing and the dense LU that
  // vsim compiles itself says how much of HFC's time that is.
  double hfc_plus_per_s = kNaN;
  {
    Row r = make_row("baseline_full_car", "[HFC+] HFC with compiled vector ops and dense LU");
    const vsim::bench::SolverParts parts = vsim::bench::compiled_solver_parts();
    vsim::bench::HandcodedResult plus;
    const double t_plus = median_time([&] {
      plus = vsim::bench::run_handcoded_full_car(fc_params, fc_in, kFcDuration, kFcRtol, kFcAtol,
                                                 kFcDt, 5, parts);
    });
    hfc_plus_per_s = t_plus / kFcDuration;
    fill_handcoded(r, plus, t_plus, kFcDuration);
    r.value = t_plus / t_hfc;
    r.value_text = fmt("%.2fx HFC", r.value);
    r.check = info_text(
        compare(hfc_traj, traj3(plus.times, plus.zs_ztheta_zphi, {"zs", "ztheta", "zphi"}), kFcRtol,
                kFcAtol),
        "HFC");
    table.push_back(r);
  }
  // vsim's full car is the rigid-body (geometrically nonlinear) model, HFC the linear one: they
  // differ by more than the tolerance at 0.06 rad of roll, so vsim's full-car rows check against
  // the stored tighter-tolerance vsim run of the same 15 s (bench/reference/full_car_15s.csv).
  const fs::path fc_scenario = kSource / "bench/scenarios/full_car_15s.yaml";
  const fs::path fc_ref = kReferenceDir / "full_car_15s.csv";
  auto fc_check = [&](const Traj& t) {
    return fs::exists(fc_ref)
               ? check_text(compare(t, read_csv(fc_ref), kFcRtol, kFcAtol, 100.0,
                                    read_errors(kReferenceDir / "full_car_15s.baseline_error.csv")),
                            "stored ref")
               : std::string("no reference (full_car_15s.csv)");
  };

  // ---- 1. Full car in-process vs HFC.
  if (selected("full_car")) {
    InProcess v;
    const double t = median_time([&] {
      v = run_vsim(*fc.model, kFullCarInputs, {"zs", "ztheta", "zphi"}, kFcDuration, kFcRtol,
                   kFcAtol, kFcDt);
    });
    Row r = make_row("full_car", "full car 15 s, in-process");
    fill_run(r, v.stats, t, kFcDuration);
    r.value = t / t_hfc;
    r.value_text = fmt("%.2fx HFC", r.value);
    if (opt.write_references)
      write_reference(vsim::scenarios::load_scenario(fc_scenario), "full_car_15s", v.traj);
    r.check = fc_check(v.traj);
    table.push_back(r);
  }

  // ---- 1b. Whole process: `vsim run` vs the hand-coded program, and MuJoCo (7).
  double proc_vsim = kNaN, proc_hand = kNaN;
  if (selected("full_car")) {
    const fs::path scen = fc_scenario;
    const fs::path vdir = opt.out / "process_vsim", hcsv = opt.out / "process_handcoded.csv";
    const int runs = std::max(opt.repeats, opt.quick ? 1 : 5);
    const auto pv = median_process({VSIM_EXE, "run", scen.string(), "--out", vdir.string()}, runs);
    const auto ph = median_process({HANDCODED_RUN_EXE, hcsv.string()}, runs);
    proc_vsim = timed(pv);
    proc_hand = timed(ph);
    const Traj vt = read_csv(vdir / "timeseries.csv"), ht = read_csv(hcsv);
    Row a = make_row("full_car_process", "[HFP] hand-coded full car program 15 s");
    a.rtf = kFcDuration / ph.wall;
    a.cost = time_text(ph.wall) + " (cpu " + time_text(ph.cpu) + ")";
    a.value_text = "process";
    a.check = info_text(compare(ht, hfc_traj, kFcRtol, kFcAtol), "HFC");
    table.push_back(a);
    Row b = make_row("full_car_process", "full car 15 s, whole process (vsim run)");
    b.rtf = kFcDuration / pv.wall;
    b.cost = time_text(pv.wall) + " (cpu " + time_text(pv.cpu) + ")";
    b.value = timed(pv) / timed(ph);
    b.value_text = fmt("%.2fx HFP", b.value) +
                   (opt.wall ? fmt(" (cpu %.1fx)", pv.cpu / ph.cpu) : std::string(" (cpu)"));
    b.target = 1.5;
    b.target_text = "<= 1.5x";
    b.check = fc_check(vt);
    table.push_back(b);
    // The fair pair: the hand-coded program with the compiled SUNDIALS parts (as [HFC+]).
    const fs::path hcsv_plus = opt.out / "process_handcoded_plus.csv";
    const auto pp = median_process({HANDCODED_RUN_PLUS_EXE, hcsv_plus.string()}, runs);
    Row c = make_row("full_car_process", "[HFP+] HFP with compiled vector ops and dense LU");
    c.rtf = kFcDuration / pp.wall;
    c.cost = time_text(pp.wall) + " (cpu " + time_text(pp.cpu) + ")";
    c.value = timed(pp) / timed(ph);
    c.value_text = fmt("%.2fx HFP", c.value);
    c.check = info_text(compare(read_csv(hcsv_plus), hfc_traj, kFcRtol, kFcAtol), "HFC");
    table.push_back(c);
    Row d = make_row("full_car_process", "full car 15 s, whole process (vsim run) / HFP+");
    d.value = timed(pv) / timed(pp);
    d.value_text = fmt("%.2fx HFP+", d.value);
    table.push_back(d);
  }
  if (selected("startup")) {
    // Issue 12 item 1: start-up alone, CPU time (user + system) of `vsim --version` and of
    // `vsim info` of the quarter car, and the floor: a C++ hello world timed in the same run.
    const int runs = std::max(opt.repeats, opt.quick ? 1 : 11);
    auto startup_row = [&](const std::string& id, const std::string& name,
                           const std::vector<std::string>& command, bool targeted) {
      const auto p = median_process(command, runs);
      Row r = make_row(id, name);
      r.cost = time_text(p.wall) + " (cpu " + time_text(p.cpu) + ")";
      r.value = p.cpu;
      r.value_text = time_text(p.cpu) + " cpu";
      if (targeted) {
        r.target = 5e-3;
        r.target_text = "<= 5 ms";
      } else {
        r.check = "info";
      }
      table.push_back(r);
      return p;
    };
    const auto p =
        startup_row("startup", "start-up: vsim --version (process)", {VSIM_EXE, "--version"}, true);
    if (proc_vsim == proc_vsim)
      notes.push_back("whole process: vsim run " + time_text(proc_vsim) +
                      (opt.wall ? " wall" : " cpu") +
                      ", of which start-up and exit (vsim --version) " + time_text(timed(p)) +
                      "; the difference " + time_text(proc_vsim - timed(p)) +
                      fmt(" = %.2fx HFP", (proc_vsim - timed(p)) / proc_hand));
    startup_row("startup_info", "start-up: vsim info quarter_car.urdf (process)",
                {VSIM_EXE, "info", (kSource / "vehicles/models/quarter_car.urdf").string()}, true);
    const auto pf = startup_row("startup_floor", "[FLOOR] C++ hello world (PIE, shared libstdc++)",
                                {STARTUP_FLOOR_EXE}, false);
    notes.push_back("start-up: vsim --version " + time_text(p.cpu) +
                    " cpu = " + time_text(p.cpu - pf.cpu) + " above a C++ hello world's " +
                    time_text(pf.cpu) + " (exec, loader and libstdc++ on this machine)");
  }
  if (selected("mujoco") || selected("full_car")) {
    Row m = make_row("mujoco", "[MJ] MuJoCo RK4 1 ms, full car 15 s");
    vsim::bench::MujocoResult mr;
    double t = kNaN;
    try {
      t = median_time([&] {
        mr = vsim::bench::run_mujoco_full_car(fc_params, fc_in, kFcDuration, kFcDt, 1e-3,
                                              opt.out.string());
      });
    } catch (const std::exception& e) {
      m.check = std::string("error: ") + e.what();
    }
    if (!mr.built) {
      m.cost = "not built";
      table.push_back(m);
    } else {
      m.rtf = kFcDuration / t;
      m.steps = mr.steps;
      m.cost = time_text(t / kFcDuration) + "/s";
      // RK4 at a fixed step with inputs held over each step: no tolerance to check against;
      // 1 % of each signal's range against HFC.
      const Check c = compare(traj3(mr.times, mr.zs_ztheta_zphi, {"zs", "ztheta", "zphi"}),
                              hfc_traj, 1e-2, 0.0, 1.0);
      m.check = check_text(c, "HFC (1 % of range)");
      m.value = t / t_hfc;
      m.value_text = fmt("%.2fx HFC", m.value);
      table.push_back(m);
      if (proc_vsim == proc_vsim) {
        Row b = make_row("mujoco", "full car 15 s, whole process (vsim run) / MJ");
        b.value = proc_vsim / t;
        b.value_text = fmt("%.2fx MJ", b.value);
        b.target = 0.25;
        b.target_text = "<= 0.25x";
        b.cost = time_text(proc_vsim);
        table.push_back(b);
      }
    }
  }

  // ---- 6. Double-wishbone quarter car in-process vs its hand-coded baseline.
  if (selected("dw_quarter")) {
    const auto q = vsim::vehicles::load_vehicle(kSource / "bench/double_wishbone_quarter.urdf");
    const auto qp = parameters(q);
    const auto qin = handcoded_inputs(kDwqInputs);
    vsim::bench::DwQuarterResult h;
    const double th = median_time([&] {
      h = vsim::bench::run_handcoded_dw_quarter(qp, qin, kDwqDuration, kFcRtol, kFcAtol, kFcDt);
    });
    Row a = make_row("dw_quarter", "[HDWQ] hand-coded DW quarter car 10 s");
    a.rtf = kDwqDuration / th;
    a.steps = h.steps, a.res = h.residual_evals, a.jac = h.jac_evals;
    a.nlf = h.nonlinear_failures, a.etf = h.error_test_failures;
    a.cost = time_text(th / kDwqDuration) + "/s";
    a.value = (th / kDwqDuration) / hfc_per_s;
    a.value_text = fmt("%.2fx HFC/s", a.value);
    const auto tight = vsim::bench::run_handcoded_dw_quarter(qp, qin, kDwqDuration, kFcRtol / 100,
                                                             kFcAtol / 100, kFcDt);
    const Traj tight_traj = traj3(tight.times, tight.zs_zu_D, {"zs", "zu", "D"});
    const Traj h_traj = traj3(h.times, h.zs_zu_D, {"zs", "zu", "D"});
    const Errors h_err = worst_errors(h_traj, tight_traj);
    a.check = info_text(compare(h_traj, tight_traj, kFcRtol, kFcAtol), "HDWQ tol/100");
    table.push_back(a);
    InProcess v;
    const double tv = median_time([&] {
      v = run_vsim(*q.model, kDwqInputs, {"zs", "zu", "D"}, kDwqDuration, kFcRtol, kFcAtol, kFcDt);
    });
    Row b = make_row("dw_quarter", "DW quarter car 10 s, in-process");
    fill_run(b, v.stats, tv, kDwqDuration);
    b.value = tv / th;
    b.value_text = fmt("%.2fx HDWQ", b.value);
    b.target = 3.0;
    b.target_text = "<= 3x";
    // No less accurate than the hand-coded program at the same tolerance (within 3x).
    b.check =
        check_text(compare(v.traj, tight_traj, kFcRtol, kFcAtol, 100.0, h_err), "HDWQ tol/100");
    table.push_back(b);
  }

  // ---- 2-4. Scenario cases: per simulated second, as a multiple of HFC's.
  struct Case {
    std::string id, name;
    fs::path file;
    double target;
  };
  const std::vector<Case> cases = {
      {"trailing_arm_mf", "trailing arm, MF tyres 12 s (fig9_2_mf)",
       kSource / "scenarios/files/trailing_arm_fig9_2_mf.yaml", kNaN},
      {"dw_half", "DW half car 10 s, passive", kSource / "bench/scenarios/dw_half_bumps_loads.yaml",
       kNaN},
      {"dw_full", "DW full car 10 s, passive", kSource / "bench/scenarios/dw_full_bumps_loads.yaml",
       6.0},
      {"dw_full_active", "DW full car 10 s, thesis controller",
       kSource / "bench/scenarios/dw_full_bumps_loads_active.yaml", 10.0},
      {"e1", "E.1 car, MF tyres 10 s, passive", kSource / "bench/scenarios/e1_bumps_loads.yaml",
       kNaN},
      {"e1_active", "E.1 car, MF tyres 10 s, Ch. 7 controller",
       kSource / "bench/scenarios/e1_bumps_loads_active.yaml", 6.0},
  };
  std::map<std::string, double> per_second;  // wall time per simulated second, by case id
  for (const auto& c : cases) {
    if (!selected(c.id)) continue;
    Row r = make_row(c.id, c.name);
    try {
      const auto sr = run_scenario_timed(vsim::scenarios::load_scenario(c.file), c.id);
      fill_run(r, sr.stats, sr.wall, sr.duration);
      r.value = (sr.wall / sr.duration) / hfc_per_s;
      per_second[c.id] = sr.wall / sr.duration;
      r.value_text = fmt("%.1fx HFC/s", r.value);
      r.check = reference_check(sr, c.id);
    } catch (const std::exception& e) {
      r.check = std::string("error: ") + e.what();
    }
    r.target = c.target;
    if (c.target == c.target) r.target_text = fmt("<= %gx", c.target);
    table.push_back(r);
  }
  if (selected("dw_half"))
    notes.push_back(
        "DW half car with a controller: not run, controllers/thesis/ has no controller for "
        "double_wishbone_half.");
  if (!per_second.empty() && hfc_plus_per_s == hfc_plus_per_s) {
    std::string text = "against HFC+ (HFC with SUNDIALS' vector ops and LU compiled, " +
                       fmt("%.2fx HFC's time", hfc_plus_per_s / hfc_per_s) +
                       ") the per-second rows read:";
    for (const auto& [id, t] : per_second) text += " " + id + fmt(" %.1fx", t / hfc_plus_per_s);
    notes.push_back(text);
  }

  // ---- 6b. Hand-coded double-wishbone full car vs vsim on the same scenario.
  if (selected("dw_full")) {
    Row r = make_row("dw_full", "[HDWF] hand-coded DW full car 10 s");
    try {
      const auto sc =
          vsim::scenarios::load_scenario(kSource / "bench/scenarios/dw_full_bumps_loads.yaml");
      const auto v = vsim::vehicles::load_vehicle(sc.model);
      vsim::bench::HandcodedInputs in;
      for (const auto& s : sc.inputs) {
        auto& rows = in.tables[s.name].rows;
        for (const auto& row : s.signal.rows()) rows.push_back(row);
      }
      vsim::bench::DwFullResult h;
      const double th = median_time([&] {
        h = vsim::bench::run_handcoded_dw_full(parameters(v), in, sc.duration, sc.solver.rtol,
                                               sc.solver.atol, sc.output_dt);
      });
      fill_handcoded(r, h, th, sc.duration);
      r.value = (th / sc.duration) / hfc_per_s;
      r.value_text = fmt("%.1fx HFC/s", r.value);
      const fs::path f = kReferenceDir / "dw_full.csv";
      const auto stored_ref_check = [&](const vsim::bench::DwFullResult& res) -> std::string {
        if (!fs::exists(f)) return "-";
        Traj t;
        t.names = vsim::bench::DwFullResult::names();
        t.t = res.times;
        t.c = res.columns;
        return info_text(compare(t, read_csv(f), sc.solver.rtol, sc.solver.atol), "stored ref");
      };
      r.check = stored_ref_check(h);
      table.push_back(r);
      if (per_second.count("dw_full")) {
        Row b = make_row("dw_full", "DW full car 10 s, passive / HDWF");
        b.value = per_second.at("dw_full") / (th / sc.duration);
        b.value_text = fmt("%.2fx HDWF", b.value);
        table.push_back(b);
      }
      // The same with the compiled SUNDIALS parts, as [HFC+].
      Row p = make_row("dw_full", "[HDWF+] HDWF with compiled vector ops and dense LU");
      const vsim::bench::SolverParts parts = vsim::bench::compiled_solver_parts();
      vsim::bench::DwFullResult hp;
      const double tp = median_time([&] {
        hp = vsim::bench::run_handcoded_dw_full(parameters(v), in, sc.duration, sc.solver.rtol,
                                                sc.solver.atol, sc.output_dt, 5, parts);
      });
      fill_handcoded(p, hp, tp, sc.duration);
      p.value = tp / th;
      p.value_text = fmt("%.2fx HDWF", p.value);
      p.check = stored_ref_check(hp);
      table.push_back(p);
      if (per_second.count("dw_full")) {
        Row b = make_row("dw_full", "DW full car 10 s, passive / HDWF+");
        b.value = per_second.at("dw_full") / (tp / sc.duration);
        b.value_text = fmt("%.2fx HDWF+", b.value);
        table.push_back(b);
      }
    } catch (const std::exception& e) {
      r.check = std::string("error: ") + e.what();
      table.push_back(r);
    }
  }

  // ---- 5. Synthetic chain: cost per step against bodies, and the plot.
  if (selected("chain")) {
    const std::vector<int> sizes =
        opt.quick ? std::vector<int>{5, 10} : std::vector<int>{5, 10, 20, 30};
    std::vector<std::pair<int, double>> per_step;
    double per_body_5 = kNaN;
    for (int n : sizes) {
      const std::string id = "chain_" + std::to_string(n);
      Row r = make_row(id, "chain of " + std::to_string(n) + " bodies 5 s");
      try {
        const fs::path model = opt.out / (id + ".urdf");
        {
          std::ofstream f(model);
          f << chain_urdf(n);
        }
        const auto sc =
            vsim::scenarios::load_scenario_from_string(chain_scenario(model), id, opt.out);
        const auto sr = run_scenario_timed(sc, id);
        fill_run(r, sr.stats, sr.wall, sr.duration);
        const double c = sr.wall / static_cast<double>(sr.stats.steps);
        per_step.emplace_back(n, c);
        r.cost = time_text(c) + "/step";
        if (n == sizes.front()) per_body_5 = c / n;
        r.value = (c / n) / per_body_5;
        r.value_text = fmt("%.2fx per body", r.value);
        r.target = 1.5;
        r.target_text = "<= 1.5x";
        r.check = reference_check(sr, id);
      } catch (const std::exception& e) {
        r.check = std::string("error: ") + e.what();
      }
      table.push_back(r);
    }
    if (per_step.size() >= 2) {
      const fs::path dat = opt.out / "chain_cost_per_step.dat",
                     gp = opt.out / "chain_cost_per_step.gp",
                     png = opt.out / "chain_cost_per_step.png";
      {
        std::ofstream d(dat);
        d << "# bodies  wall_us_per_step  linear_from_first\n";
        for (const auto& [n, c] : per_step)
          d << n << " " << c * 1e6 << " "
            << per_step.front().second * 1e6 * n / per_step.front().first << "\n";
        std::ofstream g(gp);
        g << "set terminal pngcairo size 800,500\nset output '" << png.string() << "'\n"
          << "set title 'vsim: cost per IDA step against bodies (synthetic chain, this run)'\n"
          << "set xlabel 'bodies'\nset ylabel 'wall time per step (us)'\nset grid\n"
          << "set key left top\nset yrange [0:*]\n"
          << "plot '" << dat.string() << "' using 1:2 with linespoints lw 2 pt 7 title 'vsim', '"
          << dat.string() << "' using 1:3 with lines dt 2 title 'linear from the smallest'\n";
      }
      const int rc = std::system(("gnuplot '" + gp.string() + "' 2>/dev/null").c_str());
      if (rc == 0 && fs::exists(png))
        notes.push_back("chain plot: " + png.string());
      else {  // pngcairo may be missing in gnuplot-nox: the plain png terminal
        std::string s;
        {
          std::ifstream g(gp);
          std::stringstream ss;
          ss << g.rdbuf();
          s = ss.str();
        }
        s.replace(s.find("pngcairo"), 8, "png");
        std::ofstream(gp) << s;
        const int rc2 = std::system(("gnuplot '" + gp.string() + "' 2>/dev/null").c_str());
        notes.push_back(rc2 == 0 ? "chain plot: " + png.string() : "chain plot: gnuplot failed");
      }
    }
  }

  // ---- 8. In-process linearisation (and the equilibrium, separately).
  struct Lin {
    std::string id, name;
    fs::path model;
    double target;
  };
  const std::vector<Lin> lins = {
      {"linearise_full_car", "full car", kSource / "vehicles/models/full_car.urdf", 200e-6},
      {"linearise_dw_full", "DW full car", kSource / "vehicles/models/double_wishbone_full.urdf",
       1e-3}};
  for (const auto& l : lins) {
    if (!selected(l.id)) continue;
    Row e = make_row(l.id, "static equilibrium, " + l.name);
    Row r = make_row(l.id, "linearise in-process, " + l.name);
    try {
      const auto v = vsim::vehicles::load_vehicle(l.model);
      const auto& m = *v.model;
      const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
      std::vector<int> ins, outs;
      for (std::size_t i = 0; i < m.inputs.size(); ++i) ins.push_back(static_cast<int>(i));
      for (std::size_t i = 0; i < m.outputs.size(); ++i) outs.push_back(static_cast<int>(i));
      vsim::core::OperatingPoint eq;
      const double te = median_time(
          [&] { eq = vsim::core::static_equilibrium(m, vsim::core::nominal_point(m, u0)); }, 0.3,
          201);
      vsim::lti::StateSpace L;
      const double tl = median_time([&] { L = vsim::core::linearise(m, eq, ins, outs); }, 0.3, 201);
      e.cost = time_text(te);
      e.check = fmt("|y'| = %.2g", vsim::core::rate_norm(m, eq));
      r.cost = time_text(tl);
      r.value = tl;
      r.value_text = time_text(tl) + " (A " + std::to_string(L.A.rows()) + "x" +
                     std::to_string(L.A.cols()) + ")";
      r.target = l.target;
      r.target_text = "<= " + time_text(l.target);
      const auto ev = eigenvalues(L.A);
      const fs::path f = kReferenceDir / (l.id + "_eigenvalues.csv");
      if (opt.write_references) write_eigenvalues(ev, f);
      r.check = fs::exists(f)
                    ? check_text(compare_eigenvalues(ev, read_eigenvalues(f)), "stored ref")
                    : "no reference";
    } catch (const std::exception& ex) {
      r.check = std::string("error: ") + ex.what();
    }
    table.push_back(e);
    table.push_back(r);
  }

  if (selected("render")) {
    // Issue 19 item 4: the render time per frame of `make run`'s video (the E.1 full car,
    // passive | active side by side, 1280x480, follow camera, motion x5): the scenario is run
    // once without its plots and video, then `vsim render` draws both runs at 5 fps (76
    // frames of the 15 s; 3 s of them with --quick), timed as a process (ffmpeg included).
    Row r = make_row("render", "render: side-by-side 1280x480 frame (E.1 car)");
    try {
      std::ifstream in(kSource / "scenarios/files/full_car_accel_brake.yaml");
      std::ostringstream text;
      std::string line;
      bool in_plots = false;
      while (std::getline(in, line)) {
        if (line.rfind("plots:", 0) == 0) {
          in_plots = true;
          continue;
        }
        if (in_plots && line.rfind("  -", 0) == 0) continue;
        in_plots = false;
        if (line.rfind("render:", 0) == 0) continue;
        if (opt.quick && line.rfind("duration:", 0) == 0) line = "duration: 3";
        for (std::size_t at; (at = line.find("../../")) != std::string::npos;)
          line.replace(at, 6, kSource.string() + "/");
        text << line << "\n";
      }
      const fs::path scen = opt.out / "render_accel_brake.yaml", dir = opt.out / "render_run";
      std::ofstream(scen) << text.str();
      run_process({VSIM_EXE, "run", scen.string(), "--out", dir.string()});
      const double duration = opt.quick ? 3.0 : 15.0;
      const int fps = 5, frames = static_cast<int>(duration * fps) + 1;
      const auto p =
          run_process({VSIM_EXE, "render", dir.string(), (dir / "active").string(), "--camera",
                       "follow", "--exaggerate", "5", "--size", "1280x480", "--fps",
                       std::to_string(fps), "-o", (opt.out / "render_bench.mp4").string()});
      const double per_frame = p.wall / frames;
      r.cost = time_text(per_frame) + "/frame";
      // The 15 s video at the scenario's 25 fps is 376 frames.
      r.value = per_frame * 376;
      r.value_text = fmt("%.1f s / 15 s video", r.value);
      r.target = 60.0;
      r.target_text = "< 60 s";
      r.check = "info: " + std::to_string(frames) + " frames in " + time_text(p.wall) + " (cpu " +
                time_text(p.cpu) + ")";
    } catch (const std::exception& ex) {
      r.check = std::string("error: ") + ex.what();
    }
    table.push_back(r);
  }

  print_table();
  std::printf("bench_vsim: %.1f s\n", seconds_since(bench_start));
  bool failed = false;
  for (const auto& r : table)
    failed = failed || r.check.rfind("FAIL", 0) == 0 || r.check.rfind("error", 0) == 0;
  return failed ? 1 : 0;
}
