// The parameter-study benchmark (issue 15; `make bench` runs it after bench_vsim): vsim sweep
// against a shell loop of `vsim run`, its speed-up on 2 threads and on 2 MPI ranks, and what a
// 64-rank run should give, estimated from the per-case cost and the result-message size.
// Everything is timed as whole processes, as a user runs them; medians of --repeats runs.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsim/scenarios/sweep.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using vsim::scenarios::format_value;

// Wall time of a command; with `cpu`, also its user + system CPU time (wait4's rusage).
double wall_of(const std::vector<std::string>& argv, double* cpu = nullptr) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = Clock::now();
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ) != 0)
    throw std::runtime_error("cannot start " + argv[0]);
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  const double w = std::chrono::duration<double>(Clock::now() - t0).count();
  if (cpu)
    *cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  posix_spawn_file_actions_destroy(&fa);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += a + " ";
    throw std::runtime_error(cmd + "failed (status " + std::to_string(status) + ")");
  }
  return w;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--quick")
      repeats = 1;
    else if (a == "--help") {
      std::printf("usage: %s [--repeats N | --quick]\n", argv[0]);
      return 0;
    }
  }
  const std::string vsim = VSIM_EXE;
  const fs::path dir = fs::temp_directory_path() / ("vsim_bench_sweep_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string scenario =
      std::string(VSIM_SOURCE_DIR) + "/scenarios/files/half_car_road_bump.yaml";
  // 96 cases of the half car over its road bump: front and rear springs and dampers (about a
  // second of work on one core, so that the fixed costs of a sweep, its start and its last
  // uneven cases, are small against the cases, as in a real study).
  const std::vector<double> k1 = {30e3, 40e3, 50e3, 60e3}, k2 = {30e3, 40e3, 50e3, 60e3},
                            c1 = {6e3, 8e3, 10e3, 12e3, 14e3, 16e3};
  std::ofstream(dir / "bench.yaml")
      << "scenario: " << scenario
      << "\nparameters:\n  k1: {values: [30.0e3, 40.0e3, 50.0e3, 60.0e3]}\n"
         "  k2: {values: [30.0e3, 40.0e3, 50.0e3, 60.0e3]}\n"
         "  c1: {values: [6.0e3, 8.0e3, 10.0e3, 12.0e3, 14.0e3, 16.0e3]}\n";
  const std::string sweep = (dir / "bench.yaml").string();
  const long n = static_cast<long>(k1.size() * k2.size() * c1.size());

  // The shell loop: one `vsim run` per case.
  std::vector<double> loop;
  for (int r = 0; r < repeats; ++r) {
    double sum = 0.0;
    for (double a : k1)
      for (double b : k2)
        for (double c : c1)
          sum += wall_of({vsim, "run", scenario, "--out", (dir / "run").string(), "--set",
                          "k1=" + format_value(a), "--set", "k2=" + format_value(b), "--set",
                          "c1=" + format_value(c)});
    loop.push_back(sum);
  }
  const auto timed_sweep = [&](std::vector<std::string> cmd, const std::string& out, double* inside,
                               double* case_mean, double* cpu = nullptr) {
    std::vector<double> w, in, cm, c;
    cmd.insert(cmd.end(), {"--out", (dir / out).string()});
    for (int r = 0; r < repeats; ++r) {
      fs::remove_all(dir / out);
      double ct = 0.0;
      w.push_back(wall_of(cmd, &ct));
      c.push_back(ct);
      const auto j = nlohmann::json::parse(read(dir / out / "sweep.json"));
      in.push_back(j["wall_time_s"].get<double>());
      cm.push_back(j["case_wall_time_s"]["mean"].get<double>());
    }
    if (inside) *inside = median(in);
    if (case_mean) *case_mean = median(cm);
    if (cpu) *cpu = median(c);
    return median(w);
  };
  double in1 = 0, in2 = 0, inm = 0, case_mean = 0, cpu1 = 0, cpu2 = 0;
  const double w1 = timed_sweep({vsim, "sweep", sweep, "-j", "1"}, "j1", &in1, &case_mean, &cpu1);
  const double w2 = timed_sweep({vsim, "sweep", sweep, "-j", "2"}, "j2", &in2, nullptr, &cpu2);
  double wm = 0;
  bool mpi = false;
  std::string mpi_note = "not measured: no mpirun, or vsim built without its MPI module";
  const fs::path module = fs::path(VSIM_EXE).parent_path().parent_path() / "lib" / "vsim-mpi.so";
  if (fs::exists(module) && std::system("command -v mpirun > /dev/null 2>&1") == 0) {
    try {
      wm = timed_sweep({"mpirun", "--allow-run-as-root", "-np", "2", vsim, "sweep", sweep}, "mpi",
                       &inm, nullptr);
      mpi = read(dir / "mpi" / "results.csv") == read(dir / "j1" / "results.csv");
      mpi_note = mpi ? "results.csv equal to -j 1's" : "results.csv DIFFERS from -j 1's";
    } catch (const std::exception& e) {
      mpi_note = e.what();
    }
  }
  const bool threads_equal = read(dir / "j2" / "results.csv") == read(dir / "j1" / "results.csv");

  // Rank 0's work per result: decode the message, write the row (one fputs + fflush), answer.
  const std::string header = read(dir / "j1" / "results.csv");
  const std::string first_row = header.substr(
      header.find('\n') + 1, header.find('\n', header.find('\n') + 1) - header.find('\n') - 1);
  vsim::scenarios::CaseResult r;
  r.id = 17;
  r.ok = true;
  {
    std::stringstream ss(header.substr(0, header.find('\n')));
    std::string col;
    int k = 0;
    while (std::getline(ss, col, ','))
      if (++k > 6) r.metrics.emplace_back(col, 0.1234567890123 * k);  // after case..error
  }
  const std::string message = vsim::scenarios::encode_case_result(r);
  std::FILE* journal = std::fopen((dir / "journal.csv").c_str(), "w");
  const int reps = 20000;
  const auto t0 = Clock::now();
  for (int k = 0; k < reps; ++k) {
    const auto back = vsim::scenarios::decode_case_result(message);
    std::string line = std::to_string(back.id);
    for (const auto& [name, v] : back.metrics) line += "," + format_value(v);
    line += "\n";
    std::fputs(line.c_str(), journal);
    std::fflush(journal);
  }
  const double serve = std::chrono::duration<double>(Clock::now() - t0).count() / reps;
  std::fclose(journal);

  const double loop_t = median(loop);
  std::printf("vsim sweep benchmark: %ld cases of %s (k1 x k2 x c1), median of %d\n\n", n,
              "scenarios/files/half_car_road_bump.yaml", repeats);
  std::printf("| measure | value | target |\n|---|---|---|\n");
  std::printf("| shell loop, %ld x `vsim run` | %.3f s (%.1f ms per case) | |\n", n, loop_t,
              1e3 * loop_t / static_cast<double>(n));
  std::printf(
      "| `vsim sweep -j 1` | %.3f s (%.1f ms per case; sweep itself %.3f s, mean case %.1f ms) | "
      "|\n",
      w1, 1e3 * w1 / static_cast<double>(n), in1, 1e3 * case_mean);
  std::printf("| per-case overhead, sweep -j 1 against the loop | %+.1f %% | <= 5 %% (%s) |\n",
              100 * (w1 / loop_t - 1), w1 / loop_t - 1 <= 0.05 ? "met" : "missed");
  std::printf(
      "| `vsim sweep -j 2` | %.3f s: speed-up %.2fx (sweep itself %.2fx); results %s | >= 1.8x "
      "(%s) |\n",
      w2, w1 / w2, in1 / in2, threads_equal ? "equal" : "DIFFER",
      w1 / w2 >= 1.8 ? "met" : "missed");
  // Load-independent: the CPU the threads spend for the same cases (1.00 = no contention, no
  // threading overhead) and how many cores the machine gave the -j 2 run (2.00 on an idle one).
  std::printf(
      "| threads' overhead: CPU of `-j 2` against `-j 1` | %.3f s against %.3f s: %.2fx | "
      "about 1 |\n",
      cpu2, cpu1, cpu2 / cpu1);
  std::printf(
      "| cores the machine gave: CPU / wall | -j 1 %.2f, -j 2 %.2f | (the speed-up's bound) |\n",
      cpu1 / w1, cpu2 / w2);
  if (wm > 0)
    std::printf(
        "| `mpirun -np 2 vsim sweep` | %.3f s: speed-up %.2fx (sweep itself, MPI start-up "
        "excluded: %.2fx); %s | >= 1.8x (%s) |\n",
        wm, w1 / wm, in1 / inm, mpi_note.c_str(), w1 / wm >= 1.8 ? "met" : "missed");
  else
    std::printf("| `mpirun -np 2 vsim sweep` | %s | >= 1.8x |\n", mpi_note.c_str());
  // 64 ranks: each of the 64 workers (63 ranks, and rank 0's own thread) sends a result every
  // case_mean seconds; rank 0 serves one in `serve` seconds, so it is busy 64 serve / case_mean
  // of the time. A worker waits, per case, a round trip (2 x 50 us assumed: Ethernet; 2 x 2 us
  // on InfiniBand) plus at most 250 us of rank 0's polling sleep when it was idle.
  const double busy = 64 * serve / case_mean;
  const double wait = 2 * 50e-6 + 250e-6 + serve;
  const double eff = busy < 1 ? case_mean / (case_mean + wait) : 1.0 / busy;
  std::printf("| result message | %zu bytes (%zu metrics); rank 0 serves one in %.1f us | |\n",
              message.size(), r.metrics.size(), 1e6 * serve);
  std::printf(
      "| 64 ranks, estimated | rank 0 busy %.2f %% of the time; worst per-case wait %.0f us = %.1f "
      "%% of a case: speed-up >= %.1fx (efficiency %.1f %%) | |\n",
      100 * busy, 1e6 * wait, 100 * wait / case_mean, 64 * eff, 100 * eff);
  std::printf("\n(first row: %s)\n", first_row.c_str());
  fs::remove_all(dir);
  return 0;
}
