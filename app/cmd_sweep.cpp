// vsim sweep SWEEP.yaml: a parameter study, every case in this process on worker threads.
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include <unistd.h>

#include "commands.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/scenarios/sweep.hpp"

namespace vsim::app {

namespace {

// A progress bar with count, rate and ETA on a terminal; a plain line every 10 s otherwise.
class Progress {
 public:
  Progress() : tty_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()) {}
  void operator()(long done, long total, long failed) {
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    if (tty_) {
      constexpr int width = 30;
      const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
      std::fprintf(stderr, "\r[%.*s%*s] %ld/%ld  %.3g cases/s  ETA %.0f s  %ld failed ", filled,
                   "##############################", width - filled, "", done, total, rate, eta,
                   failed);
      if (done == total) std::fputc('\n', stderr);
    } else if (done == total || t - last_ >= 10.0) {
      last_ = t;
      std::fprintf(stderr, "sweep: %ld/%ld cases, %.3g cases/s, ETA %.0f s, %ld failed\n", done,
                   total, rate, eta, failed);
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  double last_ = 0.0;
};

}  // namespace

void add_sweep_command(CLI::App& app) {
  struct Options {
    std::string file, out;
    int threads = 0;
    bool resume = false, dry_run = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "Parameter study (docs/sweeps.md): the cases of SWEEP.yaml (a scenario: or a linearise: "
      "case; parameters: values/range/log_range/random; combine: grid, zip, random or "
      "latin_hypercube; controllers: alternatives, none included) run on worker threads in this "
      "process. Writes DIR/results.csv (one row per case: case, parameters, status, error, "
      "metrics; appended as cases finish) and DIR/sweep.json (the expanded cases, timings, "
      "failures). A failing case is recorded and the sweep goes on");
  cmd->add_option("SWEEP", opt->file, "sweep file (.yaml)")->required();
  cmd->add_option("--out,-o", opt->out, "output directory (default: runs/<sweep name>)");
  cmd->add_option("-j,--jobs", opt->threads, "worker threads (default: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", opt->resume,
                "keep the cases already in DIR/results.csv and run only the others");
  cmd->add_flag("--dry-run", opt->dry_run, "list the cases without running them");
  cmd->callback([opt]() {
    const auto sweep = scenarios::load_sweep(opt->file);
    if (opt->dry_run) {
      if (sweep.kind == scenarios::Sweep::CaseKind::Scenario)
        (void)scenarios::load_scenario(sweep.scenario);  // names a bad scenario file
      const auto cases = scenarios::expand_cases(sweep);
      std::printf("%s: %zu cases (%s)\n", sweep.name.c_str(), cases.size(),
                  sweep.kind == scenarios::Sweep::CaseKind::Scenario
                      ? ("scenario " + sweep.scenario.string()).c_str()
                      : ("linearise " + sweep.linearise.model).c_str());
      std::fputs(scenarios::describe_cases(sweep, cases).c_str(), stdout);
      return;
    }
    scenarios::SweepRunOptions ro;
    ro.out_dir = opt->out.empty() ? std::filesystem::path("runs") / sweep.name
                                  : std::filesystem::path(opt->out);
    ro.threads = opt->threads;
    ro.resume = opt->resume;
    auto progress = std::make_shared<Progress>();
    ro.progress = [progress](long d, long t, long f) { (*progress)(d, t, f); };
    const auto s = scenarios::run_sweep(sweep, ro);
    std::printf(
        "%s: %ld cases, %ld run, %ld kept from before, %ld failed; %.3f s wall on %d "
        "threads\nwritten: %s\n         %s\n",
        sweep.name.c_str(), s.cases, s.run, s.skipped, s.failed, s.wall_time, s.threads,
        s.results.string().c_str(), s.sweep_json.string().c_str());
  });
}

}  // namespace vsim::app
