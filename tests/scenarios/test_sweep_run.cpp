// Running sweeps: cases run concurrently equal the same cases run alone, bit for bit; a failing
// case is recorded and the sweep goes on; --resume runs only what is missing; linearise cases
// give the closed-form d.c. gain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsim/scenarios/scenario.hpp"
#include "vsim/scenarios/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using namespace vsim::scenarios;

fs::path models_dir() {
  return fs::path(VSIM_SOURCE_DIR) / "vehicles" / "models";
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t a = 0;
  for (std::size_t b; (b = text.find('\n', a)) != std::string::npos; a = b + 1)
    out.push_back(text.substr(a, b - a));
  return out;
}

// A scratch folder with a short quarter-car road-step scenario in it.
class SweepRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsim_sweep_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "qc.yaml")
        << "name: qc\nmodel: " << (models_dir() / "quarter_car.urdf").string()
        << "\nduration: 0.3\n"
           "inputs:\n  zr: {step: {time: 0.05, value: 0.01}}\n"
           "output: {dt: 0.002, signals: [zs, zu, D]}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  Sweep sweep(const std::string& extra = "") const {
    return load_sweep_from_string(
        "scenario: qc.yaml\n"
        "parameters:\n"
        "  ks: {values: [10.0e3, 12.0e3, -5, 20.0e3]}\n"
        "  cs: {values: [3.0e3, 5.0e3]}\n" +
            extra,
        (dir_ / "s.yaml").string(), dir_);
  }
  fs::path dir_;
};

TEST_F(SweepRun, ConcurrentCasesEqualEachCaseRunAloneBitForBit) {
  const Sweep s = sweep();
  SweepRunOptions one;
  one.out_dir = dir_ / "one";
  one.threads = 1;
  const auto r1 = run_sweep(s, one);
  SweepRunOptions four = one;
  four.out_dir = dir_ / "four";
  four.threads = 4;
  const auto r4 = run_sweep(s, four);
  EXPECT_EQ(r1.cases, 8);
  EXPECT_EQ(r4.threads, 4);
  const std::string t1 = read(r1.results), t4 = read(r4.results);
  EXPECT_EQ(t1, t4);

  // Each row against run_scenario of that case alone, here on this thread.
  const auto rows = lines(t4);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0].substr(0, 48), "case,ks,cs,status,error,zs.min,zs.t_min,zs.max,z");
  const auto cases = expand_cases(s);
  for (const auto& c : cases) {
    if (c.values[0] < 0) continue;
    RunOptions ro;
    ro.out_dir = dir_ / "alone";
    ro.quiet = true;
    ro.overrides = {{"ks", format_value(c.values[0])}, {"cs", format_value(c.values[1])}};
    const auto r = run_scenario(load_scenario(dir_ / "qc.yaml"), ro);
    const auto j = nlohmann::ordered_json::parse(read(r.summary));
    std::string expected = std::to_string(c.id) + "," + format_value(c.values[0]) + "," +
                           format_value(c.values[1]) + ",ok,";
    for (const auto& [name, f] : j["signals"].items())
      for (const char* k : {"min", "t_min", "max", "t_max", "peak_abs", "final", "rms"})
        expected += "," + format_value(f[k].get<double>());
    expected += "," + format_value(j["max_position_constraint_violation"].get<double>()) + "," +
                format_value(j["max_velocity_constraint_violation"].get<double>()) + "," +
                format_value(j["solver"]["steps"].get<double>());
    EXPECT_EQ(rows[static_cast<std::size_t>(c.id)], expected) << "case " << c.id;
  }
  EXPECT_FALSE(fs::exists(dir_ / "four" / "runs" / "case-0001"));  // keep_runs: false
}

TEST_F(SweepRun, AFailingCaseIsRecordedAndTheSweepGoesOn) {
  SweepRunOptions o;
  o.out_dir = dir_ / "out";
  o.threads = 2;
  const auto r = run_sweep(sweep("keep_runs: true\n"), o);
  EXPECT_EQ(r.failed, 2);  // ks = -5 with both cs
  const auto rows = lines(read(r.results));
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_THAT(rows[5], ::testing::StartsWith("5,-5,3000,failed,"));
  // The error names the sweep file's key the value came from, not a --set option.
  EXPECT_THAT(rows[5], HasSubstr("value -5 (from " + (dir_ / "s.yaml").string() +
                                 ":3: key 'parameters.ks') is below the minimum 0"));
  EXPECT_THAT(rows[7], ::testing::StartsWith("7,20000,3000,ok,,"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "runs" / "case-0007" / "summary.json"));
  const auto j = nlohmann::json::parse(read(r.sweep_json));
  EXPECT_EQ(j["failures"], 2);
  EXPECT_EQ(j["cases"].size(), 8u);
  EXPECT_EQ(j["cases"][4]["ks"], -5.0);
}

TEST_F(SweepRun, ResumeRunsOnlyTheCasesNotInTheResults) {
  const Sweep s = sweep();
  SweepRunOptions o;
  o.out_dir = dir_ / "out";
  o.threads = 2;
  const auto full = run_sweep(s, o);
  const std::string complete = read(full.results);
  // As a kill leaves it: the header, three whole rows (out of order) and a cut one.
  const auto rows = lines(complete);
  std::ofstream(full.results) << rows[0] << "\n"
                              << rows[6] << "\n"
                              << rows[2] << "\n"
                              << rows[3] << "\n"
                              << rows[4].substr(0, 10);
  o.resume = true;
  long ran = 0;
  o.progress = [&](long, long total, long) { ran = total; };
  const auto again = run_sweep(s, o);
  EXPECT_EQ(again.skipped, 3);
  EXPECT_EQ(again.run, 5);
  EXPECT_EQ(ran, 5);
  EXPECT_EQ(read(again.results), complete);

  // Another sweep's results are refused.
  const Sweep other = load_sweep_from_string(
      "scenario: qc.yaml\nparameters:\n  ks: {values: [11.0e3, 12.0e3]}\n  cs: {values: [3.0e3]}\n",
      (dir_ / "s.yaml").string(), dir_);
  try {
    run_sweep(other, o);
    ADD_FAILURE() << "no error";
  } catch (const SweepError& e) {
    EXPECT_THAT(e.what(), HasSubstr("results.csv:2: case 1 has other parameter values"));
  }
}

TEST_F(SweepRun, LinearCasesGiveTheStaticDeflectionOfSpringsInSeries) {
  const Sweep s = load_sweep_from_string(
      "linearise: {model: " + (models_dir() / "quarter_car.urdf").string() +
          ", inputs: [Fs], outputs: [zs]}\n"
          "parameters:\n  ks: {values: [10.0e3, 40.0e3]}\n  kt: {values: [1.0e5, 2.0e5]}\n"
          "metrics: [dc_gain.zs.Fs, mode1.damping]\n",
      "lin.yaml", dir_);
  SweepRunOptions o;
  o.out_dir = dir_ / "lin";
  o.threads = 2;
  const auto r = run_sweep(s, o);
  ASSERT_EQ(r.failed, 0) << read(r.results);
  const auto rows = lines(read(r.results));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "case,ks,kt,status,error,dc_gain.zs.Fs,mode1.damping");
  for (const auto& c : expand_cases(s)) {
    const auto row = rows[static_cast<std::size_t>(c.id)];
    const auto parts = row.substr(row.find(",ok,,") + 5);
    const double gain = std::stod(parts.substr(0, parts.find(',')));
    const double closed_form = 1.0 / c.values[0] + 1.0 / c.values[1];  // ks and kt in series
    EXPECT_NEAR(gain, closed_form, 1e-9 * closed_form) << row;
  }
}

TEST_F(SweepRun, AnUnknownChannelIsNamedByTheSweepFilesKey) {
  const Sweep s =
      load_sweep_from_string("linearise: {model: " + (models_dir() / "quarter_car.urdf").string() +
                                 ", inputs: [Fz], outputs: [zs]}\n"
                                 "parameters:\n  ks: {values: [10.0e3]}\n",
                             "lin.yaml", dir_);
  SweepRunOptions o;
  o.out_dir = dir_ / "lin";
  o.threads = 1;
  const auto r = run_sweep(s, o);
  EXPECT_EQ(r.failed, 1);
  EXPECT_THAT(read(r.results), HasSubstr("lin.yaml: key 'linearise.inputs': model 'quarter_car' "
                                         "has no input 'Fz'; it has: Fs, zr, u"));
}

TEST_F(SweepRun, AnUnknownMetricFailsEachCaseWithTheFiguresItHas) {
  SweepRunOptions o;
  o.out_dir = dir_ / "m";
  o.threads = 2;
  const auto r = run_sweep(sweep("metrics: [zs.max, zs.peak]\n"), o);
  EXPECT_EQ(r.failed, 8);
  const auto rows = lines(read(r.results));
  EXPECT_EQ(rows[0], "case,ks,cs,status,error,zs.max,zs.peak");
  EXPECT_THAT(rows[1], HasSubstr("metric 'zs.peak' is not a summary figure of this case; it has: "
                                 "zs.min, zs.t_min"));
}

}  // namespace

namespace {

// ride: cases against the closed-form variances of the quarter car on a white road-velocity
// input (as tests/app/test_ride_cli.cpp derives them), for every ks x cs of the grid.
TEST_F(SweepRun, RideCasesGiveTheClosedFormQuarterCarVariances) {
  const Sweep s = load_sweep_from_string(
      "ride: {model: " + (models_dir() / "quarter_car.urdf").string() +
          ", road: 'iso8608:C', speed: 20, n_min: 0, n_max: inf, outputs: [zs_ddot, D, Fr]}\n"
          "parameters:\n  ks: {values: [1.0e4, 2.5e4]}\n  cs: {values: [2.0e3, 6.0e3]}\n",
      "ride.yaml", dir_);
  SweepRunOptions o;
  o.out_dir = dir_ / "ride";
  o.threads = 2;
  const auto r = run_sweep(s, o);
  ASSERT_EQ(r.failed, 0) << read(r.results);
  const auto rows = lines(read(r.results));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "case,ks,cs,status,error,zs_ddot.rms,zs_ddot.rms_wk,D.rms,Fr.rms");
  const double v = 20.0, gd0 = 256e-6, n0 = 0.1, ms = 250, mu = 35, kt = 150e3, M = ms + mu;
  const double q = 2 * std::numbers::pi * std::numbers::pi * gd0 * n0 * n0 * v;  // G0 / 2
  for (const auto& c : expand_cases(s)) {
    const double k = c.values[0], cs = c.values[1];
    const auto row = rows[static_cast<std::size_t>(c.id)];
    std::vector<double> f;
    std::size_t a = row.find(",ok,,") + 5;
    for (std::size_t b; a != std::string::npos; a = b == std::string::npos ? b : b + 1) {
      b = row.find(',', a);
      f.push_back(std::stod(row.substr(a, b - a)));
    }
    ASSERT_EQ(f.size(), 4u) << row;
    EXPECT_NEAR(f[0] * f[0] / (q * (cs * cs * kt + k * k * M) / (2 * cs * ms * ms)), 1.0, 1e-6);
    EXPECT_NEAR(f[2] * f[2] / (q * M / (2 * cs)), 1.0, 1e-6);
    EXPECT_NEAR(f[3] * f[3] /
                    (q *
                     (cs * cs * kt * M * M + k * k * M * M * M - 2 * k * kt * ms * mu * M +
                      kt * kt * ms * ms * mu) /
                     (2 * cs * ms * ms)),
                1.0, 1e-6);
    EXPECT_LT(f[1], f[0]);  // the weighting lowers the figure (Wk < 1 away from 4-8 Hz)
  }
}

}  // namespace
