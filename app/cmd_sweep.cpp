// vsim sweep SWEEP.yaml: a parameter study, every case in this process on worker threads.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>

#include <dlfcn.h>
#include <unistd.h>

#include "cli_main.hpp"
#include "commands.hpp"
#include "module.hpp"
#include "mpi_module_abi.h"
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

// Started by an MPI launcher (mpirun, mpiexec, srun)? Open MPI's mpirun sets
// OMPI_COMM_WORLD_SIZE; PMI-1/2 launchers (srun --mpi=pmi2, MPICH's hydra) PMI_SIZE; PMIx
// launchers (srun --mpi=pmix) PMIX_RANK.
int launcher_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v)) return std::max(1, std::atoi(n));
  return std::getenv("PMIX_RANK") ? 2 : 0;  // PMIx gives no size before MPI_Init: assume many
}

// The ranks of an MPI sweep through lib/vsim-mpi.so, which is loaded (with libmpi) only here,
// so that vsim without mpirun never loads Open MPI.
class MpiTransport : public scenarios::SweepTransport {
 public:
  explicit MpiTransport(int launched) {
    const auto path = module_path("mpi");
    // RTLD_GLOBAL: Open MPI's own plug-ins (MCA components) resolve symbols of libmpi.
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!h) {
      const char* why = dlerror();
      throw std::runtime_error(
          "vsim sweep was started by an MPI launcher (" + std::to_string(launched) +
          " ranks) but cannot load its MPI module " + path.string() + ": " +
          (why ? why : "unknown error") +
          ". vsim builds it when Open MPI is installed (scripts/install-deps.sh: "
          "libopenmpi-dev, openmpi-bin); rebuild, or run without mpirun to use threads");
    }
    auto get = reinterpret_cast<const vsim_mpi* (*)()>(dlsym(h, "vsim_mpi_get"));
    m_ = get ? get() : nullptr;
    if (!m_ || m_->abi_version != VSIM_MPI_ABI_VERSION)
      throw std::runtime_error("the MPI module " + path.string() +
                               " is not one of this vsim (rebuild vsim)");
    char error[256] = "";
    if (m_->init(&rank_, &size_, error, sizeof error) != 0)
      throw std::runtime_error(std::string("MPI: ") + error);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int to, int tag, const std::string& bytes) override {
    if (m_->send(to, tag, bytes.data(), static_cast<long>(bytes.size())) != 0)
      throw std::runtime_error("MPI: sending to rank " + std::to_string(to) + " failed");
  }
  std::string receive(int& from, int& tag) override {
    long n = 0;
    if (m_->probe(&from, &tag, &n) != 0) throw std::runtime_error("MPI: probe failed");
    std::string b(static_cast<std::size_t>(n), '\0');
    if (m_->receive(from, tag, b.data(), n) != 0)
      throw std::runtime_error("MPI: receiving from rank " + std::to_string(from) + " failed");
    return b;
  }
  void finalize() { m_->finalize(); }
  [[noreturn]] void abort(int status) {
    m_->abort(status);
    std::_Exit(status);
  }

 private:
  const vsim_mpi* m_ = nullptr;
  int rank_ = 0, size_ = 1;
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
      "Parameter study (docs/sweeps.md): the cases of SWEEP.yaml (a scenario:, linearise: or "
      "ride: case; parameters: values/range/log_range/random; combine: grid, zip, random or "
      "latin_hypercube; controllers: alternatives, none included; plots: lines, tradeoff with "
      "the Pareto front, carpet) run on worker threads in this process, or spread over the "
      "ranks when started by mpirun or srun (rank 0 hands out the cases). Writes "
      "DIR/results.csv (one row per case: case, parameters, status, error, metrics; appended "
      "as cases finish), DIR/sweep.json (the expanded cases, timings, failures) and the plots. "
      "A failing case is recorded and the sweep goes on");
  cmd->add_option("SWEEP", opt->file, "sweep file (.yaml)")->required();
  cmd->add_option("--out,-o", opt->out, "output directory (default: runs/<sweep name>)");
  cmd->add_option("-j,--jobs", opt->threads,
                  "worker threads (default: every core; under mpirun or srun: 1 per rank)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--resume", opt->resume,
                "keep the cases already in DIR/results.csv and run only the others");
  cmd->add_flag("--dry-run", opt->dry_run, "list the cases without running them");
  cmd->callback([opt]() {
    // Under an MPI launcher: one rank of a distributed sweep (docs/sweeps.md, "MPI").
    std::unique_ptr<MpiTransport> mpi;
    if (const int launched = launcher_ranks(); launched > 0 && !opt->dry_run)
      mpi = std::make_unique<MpiTransport>(launched);
    const bool leader = !mpi || mpi->rank() == 0;
    scenarios::Sweep sweep;
    try {
      sweep = scenarios::load_sweep(opt->file);
    } catch (...) {
      if (!mpi) throw;
      mpi->finalize();  // every rank reads the same file and fails here alike
      if (leader) throw;
      throw ModuleFailed(1);
    }
    if (opt->dry_run) {
      if (sweep.kind == scenarios::Sweep::CaseKind::Scenario)
        (void)scenarios::load_scenario(sweep.scenario);  // names a bad scenario file
      const auto cases = scenarios::expand_cases(sweep);
      using Kind = scenarios::Sweep::CaseKind;
      const std::string what = sweep.kind == Kind::Scenario ? "scenario " + sweep.scenario.string()
                               : sweep.kind == Kind::Linearise
                                   ? "linearise " + sweep.linearise.model
                                   : "ride " + sweep.ride.model + " on " + sweep.ride.road +
                                         " at " + scenarios::format_value(sweep.ride.speed) +
                                         " m/s";
      std::printf("%s: %zu cases (%s)\n", sweep.name.c_str(), cases.size(), what.c_str());
      std::fputs(scenarios::describe_cases(sweep, cases).c_str(), stdout);
      return;
    }
    scenarios::SweepRunOptions ro;
    ro.out_dir = opt->out.empty() ? std::filesystem::path("runs") / sweep.name
                                  : std::filesystem::path(opt->out);
    ro.threads = opt->threads;
    if (mpi && mpi->size() > 1 && ro.threads == 0) ro.threads = 1;  // the cores go to the ranks
    ro.resume = opt->resume;
    ro.transport = mpi.get();
    auto progress = std::make_shared<Progress>();
    if (leader) ro.progress = [progress](long d, long t, long f) { (*progress)(d, t, f); };
    scenarios::SweepSummary s;
    try {
      s = scenarios::run_sweep(sweep, ro);
    } catch (const std::exception& e) {
      if (!mpi || mpi->size() == 1) throw;
      // The other ranks wait for this one: stop them all.
      std::fprintf(stderr, "vsim: error: %s\n", e.what());
      std::fflush(stderr);
      mpi->abort(1);
    }
    if (mpi) mpi->finalize();
    if (!leader) return;
    std::printf(
        "%s: %ld cases, %ld run, %ld kept from before, %ld failed; %.3f s wall on %s\n"
        "written: %s\n         %s\n",
        sweep.name.c_str(), s.cases, s.run, s.skipped, s.failed, s.wall_time,
        s.ranks > 1 ? (std::to_string(s.ranks) + " MPI ranks x " + std::to_string(s.threads) +
                       (s.threads == 1 ? " thread" : " threads"))
                          .c_str()
                    : (std::to_string(s.threads) + " threads").c_str(),
        s.results.string().c_str(), s.sweep_json.string().c_str());
    for (const auto& f : s.plots) std::printf("         %s\n", f.string().c_str());
  });
}

}  // namespace vsim::app
