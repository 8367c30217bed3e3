// vsim sweep end to end: --dry-run lists the cases, a run writes results.csv and sweep.json,
// a bad sweep file is one file:line error with exit code 1.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace
