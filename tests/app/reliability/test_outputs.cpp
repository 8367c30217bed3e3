// Nothing half-written, nothing overwritten (issue 18, part 4), end to end through `vsim`.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <string>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support.hpp"

extern char** environ;

namespace vsim::reliability {
namespace {

const std::string kQuarter = source("vehicles/models/quarter_car.urdf");

std::string scenario(const std::string& extra, double duration = 0.2) {
  return "name: q\nmodel: " + kQuarter + "\nduration: " + std::to_string(duration) +
         "\ninputs: {Fs: {step: {time: 0.1, value: 1000}}}\noutput: {dt: 0.01, signals: [zs, "
         "zu]}\n" +
         extra;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> v;
  if (!fs::exists(dir)) return v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Outputs, PlotNamedLikeTheTimeSeriesIsRefusedBeforeTheRun) {
  TempDir t;
  write_file(t / "s.yaml", scenario("plots: [{file: timeseries.csv, signals: [zs]}]\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'plots[0].file': 'timeseries.csv' would overwrite "
            "timeseries.csv, a file the run also writes\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(Outputs, VideoNamedLikeTheSummaryIsRefused) {
  TempDir t;
  write_file(t / "s.yaml", scenario("render: {video: summary.json}\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'render.video': 'summary.json' would overwrite "
            "summary.json, a file the run also writes\n");
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(Outputs, NamesThatAreNotPlainFilesAreRefused) {
  TempDir t;
  write_file(t / "s.yaml", scenario("plots: [{file: ., signals: [zs]}]\n"));
  auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'plots[0].file': '.' is not a file name (expected "
            "e.g. pitch.png)\n");
  write_file(t / "s.yaml", scenario("plots: [{file: a.png, signals: [zs]}, {file: ./a.png, "
                                    "signals: [zu]}]\n"));
  r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'plots[1].file': './a.png' would overwrite a.png, "
            "a file the run also writes\n");
  write_file(t / "s.yaml", scenario("plots: [{file: ../a.png, signals: [zs]}]\n"));
  r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'plots[0].file': '../a.png' is outside the run "
            "directory out\n");
  fs::create_directories(t / "out" / "p.png");
  write_file(t / "s.yaml", scenario("plots: [{file: p.png, signals: [zs]}]\n"));
  r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'plots[0].file': 'p.png' exists and is not a plain "
            "file (out/p.png)\n");
  write_file(t / "out" / "frames", "a file");
  write_file(t / "s.yaml", scenario("render: {frames: frames}\n"));
  r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'render.frames': 'frames' exists and is not a "
            "directory (out/frames)\n");
  EXPECT_EQ(listing(t / "out"), (std::vector<std::string>{"frames", "p.png"}));
}

TEST(Outputs, EmptyOutIsAUsageError) {
  TempDir t;
  write_file(t / "s.yaml", scenario(""));
  const auto r = vsim("run s.yaml --out ''", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "vsim: error: --out: expected a directory, found an empty string (see 'vsim run "
            "--help')\n");
  EXPECT_FALSE(fs::exists(t / "runs"));
}

TEST(Outputs, FailureAfterTheResultsLeavesTheDirectoryAsItWas) {
  // The plot asks for a signal the run does not record: the render step fails after the
  // results were written. The earlier run's files are back, and nothing new is left.
  TempDir t;
  fs::create_directories(t / "out");
  write_file(t / "out" / "timeseries.csv", "earlier\n");
  write_file(t / "out" / "notes.txt", "mine\n");
  write_file(t / "s.yaml", scenario("plots: [{file: p.png, signals: [nope]}]\n"));
  auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(slurp(t / "out" / "timeseries.csv"), "earlier\n");
  EXPECT_EQ(listing(t / "out"), (std::vector<std::string>{"notes.txt", "timeseries.csv"}));
  // Into a directory that did not exist: it does not exist afterwards.
  r = vsim("run s.yaml --out new", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(fs::exists(t / "new"));
}

TEST(Outputs, UnknownCommandNamesItselfAndTheNearest) {
  TempDir t;
  const auto r = vsim("rnu s.yaml", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "vsim: error: unknown command 'rnu'; did you mean 'run'? (see 'vsim --help')\n");
}

TEST(Outputs, EveryCommandIsListedAndTheAliasRuns) {
  TempDir t;
  // `vsim` builds only the command it is given; --help still lists them all.
  const auto help = vsim("--help", t.path);
  EXPECT_EQ(help.status, 0);
  for (const char* c :
       {"info", "run", "sweep", "linearise, linearize", "modes", "freqresp", "ride", "equilibrium",
        "report", "render", "plot", "tyre", "controllers", "passivity", "design", "geometry"})
    EXPECT_NE(help.out.find(std::string("\n  ") + c + " "), std::string::npos) << c;
  const auto us = vsim("linearise " + kQuarter + " --format json", t.path);
  const auto them = vsim("linearize " + kQuarter + " --format json", t.path);
  EXPECT_EQ(us.status, 0) << us.err;
  EXPECT_EQ(them.status, 0) << them.err;
  EXPECT_EQ(them.out, us.out);
  EXPECT_GT(us.out.size(), 100u);
}

TEST(Outputs, UsageErrorsNameTheCommand) {
  TempDir t;
  auto r = vsim("design strukture", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "vsim: error: vsim design: unknown command 'strukture'; did you mean 'structure'? "
            "(see 'vsim design --help')\n");
  // The unknown option is the cause, not the required option CLI11 would name first.
  r = vsim("design structure m.urdf --rod iso8608:C", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "vsim: error: vsim design structure: unknown option '--rod'; did you mean '--road'? "
            "(see 'vsim design structure --help')\n");
  r = vsim("design", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "vsim: error: vsim design: a command is required: one of structure, loopshape, "
            "compose (see 'vsim design --help')\n");
  r = vsim("run", t.path);
  EXPECT_EQ(r.err, "vsim: error: SCENARIO is required (see 'vsim run --help')\n");
  r = vsim("run a.yaml b.yaml", t.path);
  EXPECT_EQ(r.err, "vsim: error: vsim run: unexpected argument 'b.yaml' (see 'vsim run --help')\n");
  // No far-fetched suggestion.
  r = vsim("run a.yaml --ports x", t.path);
  EXPECT_EQ(r.err, "vsim: error: vsim run: unknown option '--ports' (see 'vsim run --help')\n");
  r = vsim("frobnicate", t.path);
  EXPECT_EQ(r.err, "vsim: error: unknown command 'frobnicate' (see 'vsim --help')\n");
}

TEST(Outputs, UnknownOptionNamesItselfAndTheNearest) {
  TempDir t;
  const auto r = vsim("run s.yaml --ot x", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "vsim: error: vsim run: unknown option '--ot'; did you mean '--out'? (see "
            "'vsim run --help')\n");
}

TEST(Outputs, AnOptionIsNotTakenAsAnotherOptionsValue) {
  TempDir t;
  write_file(t / "s.yaml", scenario(""));
  // CLI11 alone would run into a directory named "--help".
  const auto r = vsim("run s.yaml --out --help", t.path);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "vsim: error: vsim run: option '--out' expects a value, not the option '--help' (a "
            "value that begins with '-' is written --out=--help) (see 'vsim run --help')\n");
  EXPECT_EQ(listing(t.path), std::vector<std::string>{"s.yaml"});
  // The explicit form is taken as meant, and a negative number is a value.
  const auto e = vsim("run s.yaml --out=--x", t.path);
  EXPECT_EQ(e.status, 0) << e.err;
  EXPECT_TRUE(fs::exists(t / "--x" / "timeseries.csv"));
  const auto n =
      vsim("tyre " + source("tyres/data/example_205_60R15.tir") + " --fz 4000 --slip -0.1:0.1:0.1",
           t.path);
  EXPECT_EQ(n.status, 0) << n.err;
  EXPECT_EQ(std::count(n.out.begin(), n.out.end(), '\n'), 4) << n.out;
}

TEST(Outputs, APlotPathThatCannotBeWrittenIsRefusedBeforeGnuplotRuns) {
  TempDir t;
  write_file(t / "s.yaml", scenario(""));
  ASSERT_EQ(vsim("run s.yaml --out run", t.path).status, 0);
  const auto before = listing(t.path);
  // Was gnuplot's own multi-line "cannot open file" for the first, and a failed rename of the
  // written plot for the second.
  auto r = vsim("plot run --signals zs -o nodir/p.png", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: nodir/p.png: cannot write: the directory 'nodir' does not exist\n");
  r = vsim("plot run --signals zs -o run", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "vsim: error: run: is a directory; expected a file name to write\n");
  r = vsim("plot run --signals zs -o s.yaml/p.png", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml/p.png: cannot write: the directory 's.yaml' is not a "
            "directory\n");
  EXPECT_EQ(listing(t.path), before);  // nothing written, no .partial left
}

TEST(Outputs, ControllerPathThatIsADirectory) {
  TempDir t;
  fs::create_directories(t / "k.yaml");
  write_file(t / "s.yaml", scenario("controller: k.yaml\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "vsim: error: k.yaml: cannot open the controller file: it is a directory\n");
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(Outputs, InvalidUtf8InANameIsNotALibraryError) {
  TempDir t;
  write_file(t / "s.yaml", "label: ab\xff\n" + scenario(""));  // a raw byte 0xff
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(t / "out" / "summary.json").find("\"label\": \"ab\xef\xbf\xbd\""),
            std::string::npos);
}

TEST(Outputs, FileSizeLimitIsAFailedWriteAndLeavesNothing) {
  TempDir t;
  write_file(t / "s.yaml", scenario("", 20.0));
  ASSERT_EQ(vsim("run s.yaml --out out", t.path).status, 0);
  // A limit of a few kB: the time series (2000 rows) does not fit.
  const auto r = vsim(
      "--version > /dev/null; ulimit -f 8; " + std::string(VSIM_BINARY) + " run s.yaml --out out",
      t.path);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("write failed (File too large)"), std::string::npos) << r.err;
  // The first, unlimited run's results are still there, and no .partial file.
  EXPECT_EQ(listing(t / "out"),
            (std::vector<std::string>{"states.csv", "summary.json", "timeseries.csv"}));
}

int spawn_and_signal(const fs::path& dir, const std::string& scenario_file, int sig) {
  const std::string bin = VSIM_BINARY;
  const std::string out = (dir / "out").string();
  const std::string sc = (dir / scenario_file).string();
  const char* argv[] = {bin.c_str(), "run", sc.c_str(), "--out", out.c_str(), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, bin.c_str(), &fa, nullptr, const_cast<char**>(argv), environ) != 0)
    return -1;
  posix_spawn_file_actions_destroy(&fa);
  // Until the run is writing its partial files (at most 10 s).
  for (int i = 0; i < 1000 && !fs::exists(dir / "out" / "timeseries.csv.partial"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Outputs, SigtermAndSigintRemoveThePartialFiles) {
  TempDir t;
  // Long enough to be interrupted (about a minute of steps at rtol 1e-12).
  write_file(t / "s.yaml", scenario("solver: {rtol: 1e-12, atol: 1e-14}\n", 5000.0));
  EXPECT_EQ(spawn_and_signal(t.path, "s.yaml", SIGTERM), 143);
  EXPECT_EQ(listing(t / "out"), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(t / "out"));
  EXPECT_EQ(spawn_and_signal(t.path, "s.yaml", SIGINT), 130);
  EXPECT_FALSE(fs::exists(t / "out"));
}

}  // namespace
}  // namespace vsim::reliability
