// vsim sweep end to end: --dry-run lists the cases, a run writes results.csv and sweep.json,
// a bad sweep file is one file:line error with exit code 1.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/types.h>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

struct Dir {
  fs::path path = fs::temp_directory_path() /
                  ("vsim_sweep_cli_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int vsim(const std::string& args, const fs::path& out, const fs::path& err) {
  const std::string cmd =
      std::string(VSIM_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

void write_sweep(const fs::path& file, const std::string& body) {
  std::ofstream(file) << "scenario: " << VSIM_SOURCE_DIR
                      << "/scenarios/files/quarter_car_road_step.yaml\n"
                      << body;
}

TEST(SweepCli, DryRunListsTheCases) {
  Dir d;
  write_sweep(d.path / "s.yaml",
              "parameters:\n  ks: {values: [1.0e4, 2.0e4]}\n"
              "  cs: {range: {from: 1000, to: 3000, steps: 3}}\n");
  ASSERT_EQ(
      vsim("sweep " + (d.path / "s.yaml").string() + " --dry-run", d.path / "o", d.path / "e"), 0)
      << slurp(d.path / "e");
  const std::string out = slurp(d.path / "o");
  EXPECT_THAT(out, StartsWith("s: 6 cases (scenario "));
  EXPECT_THAT(out, HasSubstr("   6           20000            3000\n"));
  EXPECT_FALSE(fs::exists(d.path / "runs"));
}

TEST(SweepCli, ABadSweepFileIsOneErrorWithItsLine) {
  Dir d;
  write_sweep(d.path / "s.yaml", "parameters:\n  ks: {values: [1.0e4]}\ncombine: grd\n");
  EXPECT_EQ(vsim("sweep " + (d.path / "s.yaml").string(), d.path / "o", d.path / "e"), 1);
  EXPECT_THAT(slurp(d.path / "e"),
              HasSubstr("s.yaml:4: key 'combine': expected grid, zip, random or latin_hypercube, "
                        "found \"grd\""));
}

TEST(SweepCli, BadJobsAndAnOutputPathThatIsAFileAreClearErrors) {
  Dir d;
  write_sweep(d.path / "s.yaml", "parameters:\n  ks: {values: [1.0e4]}\n");
  const std::string sweep = "sweep " + (d.path / "s.yaml").string();
  EXPECT_EQ(vsim(sweep + " -j -1", d.path / "o", d.path / "e"), 2);
  EXPECT_EQ(slurp(d.path / "e"),
            "vsim: error: --jobs: Value -1 not in range 0 to 1024 (see 'vsim sweep --help')\n");
  std::ofstream(d.path / "afile") << "x";
  EXPECT_EQ(vsim(sweep + " --out " + (d.path / "afile").string(), d.path / "o", d.path / "e"), 1);
  EXPECT_EQ(slurp(d.path / "e"), "vsim: error: " + (d.path / "afile").string() +
                                     ": the sweep's output directory exists and is not a "
                                     "directory\n");
  EXPECT_EQ(slurp(d.path / "afile"), "x");
}

TEST(SweepCli, RunWritesTheResultsTable) {
  Dir d;
  write_sweep(d.path / "s.yaml",
              "parameters:\n  ks: {values: [1.0e4, 2.0e4]}\n"
              "metrics: [zs.max]\n");
  ASSERT_EQ(
      vsim("sweep " + (d.path / "s.yaml").string() + " -j 2 --out " + (d.path / "out").string(),
           d.path / "o", d.path / "e"),
      0)
      << slurp(d.path / "e");
  EXPECT_THAT(slurp(d.path / "o"), HasSubstr("s: 2 cases, 2 run, 0 kept from before, 0 failed"));
  const std::string csv = slurp(d.path / "out" / "results.csv");
  EXPECT_THAT(csv, StartsWith("case,ks,status,error,zs.max\n1,10000,ok,,"));
  EXPECT_THAT(slurp(d.path / "e"), HasSubstr("sweep: 2/2 cases"));  // not a terminal: plain lines
  EXPECT_TRUE(fs::exists(d.path / "out" / "sweep.json"));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

// A sweep killed (SIGKILL) part-way keeps the rows it wrote; --resume runs only the others and
// leaves those rows as they were.
TEST(SweepCli, ResumeAfterAKillRedoesNoFinishedCase) {
  Dir d;
  write_sweep(d.path / "s.yaml",
              "parameters:\n  ks: {range: {from: 1.0e4, to: 3.0e4, steps: 6}}\n"
              "  cs: {values: [2.0e3, 4.0e3, 6.0e3]}\nmetrics: [zs.max, D.min]\n");
  const fs::path out = d.path / "out", csv = out / "results.csv";
  const std::string cmd = std::string(VSIM_BINARY) + " sweep " + (d.path / "s.yaml").string() +
                          " -j 1 --out " + out.string() + " > /dev/null 2>&1 & echo $! > " +
                          (d.path / "pid").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  pid_t pid = 0;
  for (int k = 0; k < 200 && pid == 0; ++k) {
    std::ifstream(d.path / "pid") >> pid;
    if (pid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(pid, 0);
  // Kill it once three cases are in (the header and three rows), before it ends.
  for (int k = 0; k < 2000 && lines_of(slurp(csv)).size() < 4; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  for (int k = 0; k < 200 && ::kill(pid, 0) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto before = lines_of(slurp(csv));
  ASSERT_GE(before.size(), 4u);
  ASSERT_LT(before.size(), 19u) << "the sweep ended before the kill";
  ASSERT_EQ(vsim("sweep " + (d.path / "s.yaml").string() + " -j 2 --resume --out " + out.string(),
                 d.path / "o", d.path / "e"),
            0)
      << slurp(d.path / "e");
  const long kept = static_cast<long>(before.size()) - 1;
  EXPECT_THAT(slurp(d.path / "o"),
              HasSubstr("s: 18 cases, " + std::to_string(18 - kept) + " run, " +
                        std::to_string(kept) + " kept from before, 0 failed"));
  const auto after = lines_of(slurp(csv));
  ASSERT_EQ(after.size(), 19u);
  for (std::size_t k = 1; k < before.size(); ++k) EXPECT_EQ(after[k], before[k]);  // not redone
  for (std::size_t k = 1; k < after.size(); ++k)
    EXPECT_THAT(after[k], StartsWith(std::to_string(k) + ","));
}

#ifdef VSIM_TEST_MPIRUN
// The same sweep on 1 thread, 2 threads and 3 MPI ranks (mpirun, oversubscribed on this
// machine): results.csv byte for byte the same.
TEST(SweepCli, OneThreadTwoThreadsAndThreeMpiRanksGiveTheSameResults) {
  Dir d;
  write_sweep(d.path / "s.yaml",
              "parameters:\n  ks: {values: [1.0e4, 2.0e4, -1]}\n"
              "  cs: {values: [2.0e3, 6.0e3]}\ncontrollers: [none, " VSIM_SOURCE_DIR
              "/controllers/thesis/quarter_car_hinf.yaml]\n");
  const std::string file = (d.path / "s.yaml").string();
  ASSERT_EQ(
      vsim("sweep " + file + " -j 1 --out " + (d.path / "j1").string(), d.path / "o", d.path / "e"),
      0)
      << slurp(d.path / "e");
  ASSERT_EQ(
      vsim("sweep " + file + " -j 2 --out " + (d.path / "j2").string(), d.path / "o", d.path / "e"),
      0)
      << slurp(d.path / "e");
  const std::string mpi = std::string(VSIM_TEST_MPIRUN) +
                          " --allow-run-as-root --oversubscribe -np 3 " VSIM_BINARY " sweep " +
                          file + " --out " + (d.path / "mpi").string() + " > " +
                          (d.path / "o").string() + " 2> " + (d.path / "e").string();
  ASSERT_EQ(std::system(mpi.c_str()), 0) << slurp(d.path / "e");
  EXPECT_THAT(slurp(d.path / "o"),
              HasSubstr("s: 12 cases, 12 run, 0 kept from before, 4 failed; "));
  EXPECT_THAT(slurp(d.path / "o"), HasSubstr(" on 3 MPI ranks x 1 thread\n"));
  const std::string j1 = slurp(d.path / "j1" / "results.csv");
  EXPECT_EQ(lines_of(j1).size(), 13u);
  EXPECT_EQ(slurp(d.path / "j2" / "results.csv"), j1);
  EXPECT_EQ(slurp(d.path / "mpi" / "results.csv"), j1);
  EXPECT_THAT(slurp(d.path / "mpi" / "sweep.json"), HasSubstr("\"mpi_ranks\": 3"));
}
#endif

}  // namespace
