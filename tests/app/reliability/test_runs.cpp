// No silent NaN and bounded runs (issue 18, parts 2 and 3), end to end through `vsim`: each
// case is a minimised input with its exact error; a failed run writes nothing.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support.hpp"

namespace vsim::reliability {
namespace {

const std::string kQuarter = source("vehicles/models/quarter_car.urdf");

std::string quarter_scenario(const std::string& extra) {
  return "name: q\nmodel: " + kQuarter +
         "\nduration: 1\ninputs: {Fs: {step: {time: 0.1, value: 1000}}}\noutput: {dt: 0.01}\n" +
         extra;
}

TEST(NoSilentNan, TyreWithAHugeCoefficientIsAnError) {
  // The fuzzer's case: LKY = 1e308 printed -nan and exited 0.
  TempDir t;
  std::string tir = slurp(source("tyres/data/example_205_60R15.tir"));
  const auto at = tir.find("LKY                      = 1");
  ASSERT_NE(at, std::string::npos);
  tir.replace(at, 28, "LKY                      = 1e308");
  write_file(t / "big.tir", tir);
  const auto r = vsim("tyre big.tir --fz 4000 --slip 0 -o out.csv", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: big.tir: mz is not finite (-nan) at fz 4000 N, slip 0, "
            "slip_angle 0 rad: check the file's coefficients\n");
  EXPECT_FALSE(fs::exists(t / "out.csv"));
  EXPECT_EQ(r.out, "");
}

TEST(NoSilentNan, ControllerThatOverflowsStopsTheRun) {
  // A gain of 1e308 on the measured deflection: the command overflows as soon as the car moves
  // at all (the load step at 0.1 s, or the rounding of the static equilibrium, whichever the
  // linear solve's rounding makes first); the error names the time, nothing is written.
  TempDir t;
  write_file(t / "k.yaml",
             "vsim_controller: 1\nname: k\nmodel: quarter_car\ninputs: [D]\noutputs: [u]\n"
             "controller: {gain: 1e308}\n");
  write_file(t / "s.yaml", quarter_scenario("controller: k.yaml\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(
      r.err.rfind("vsim: error: scenario 'q' (s.yaml): solver failure in IDASolve at t = ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("(flag -9, IDA_REP_RES_ERR)"), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("the residual is not finite at t = [0-9.]+ s: ")))
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line";
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(NoSilentNan, RideAtAnAbsurdSpeedIsAnError) {
  // Printed "zs m inf" and exited 0: the road's band n V overflows.
  TempDir t;
  const auto r = vsim("ride " + kQuarter + " --road iso8608:C --speed 1e308", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: the ride figures of 'zs' are not finite (rms inf, rms_wk 0) at 1e+308 "
            "m/s, where the road's band reaches inf Hz\n");
  EXPECT_EQ(r.out, "");
}

TEST(BoundedRuns, FrequencyPointsAreBounded) {
  // 10^8 points ran for minutes.
  TempDir t;
  const auto r =
      vsim("freqresp " + kQuarter + " --inputs Fs --outputs zs --points 100000000", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "vsim: error: --points: expected 2 to 100000 frequencies, found 100000000\n");
}

TEST(BoundedRuns, AnEquilibriumThatOverflowsSaysWhatFailed) {
  // Was the relaxation's bare IDA failure, without "equilibrium" in it.
  TempDir t;
  const auto r = vsim("equilibrium " + kQuarter + " --input-value Fs=1e300", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("vsim: error: static equilibrium of model 'quarter_car' not found: "
                        "Newton from the start did not converge (accelerations at rest inf), and "
                        "letting the model come to rest failed: solver failure in IDASolve at t "
                        "= 0 s",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("coordinate 'zs' = -nan"), std::string::npos) << r.err;
}

TEST(BoundedRuns, MaxStepsStopsTheRunWithTheStiffestComponents) {
  TempDir t;
  write_file(t / "s.yaml", quarter_scenario("solver: {max_steps: 40}\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  const std::regex expected(
      "vsim: error: scenario 'q' \\(s.yaml\\): solver failure in IDASolve at t = [0-9.e-]+ s: "
      "the run took solver.max_steps = 40 steps; step size [0-9.e-]+ s; largest weighted local "
      "errors: [^;]+ \\([-0-9.e]+\\), [^;]+ \\([-0-9.e]+\\), [^;]+ \\([-0-9.e]+\\); "
      "largest input 'Fs' = [-0-9.e+]+; largest element value: [^\n]+\n");
  EXPECT_TRUE(std::regex_match(r.err, expected)) << r.err;
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(BoundedRuns, MaxWallTime) {
  TempDir t;
  write_file(t / "s.yaml", quarter_scenario("solver: {max_wall_time: 1e-9}\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("solver failure in IDASolve at t = 0 s: the run took more than "
                       "solver.max_wall_time = 1e-09 s of wall time; step size "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(BoundedRuns, MinStep) {
  // A step no smaller than 0.05 s cannot follow a load step to rtol 1e-10.
  TempDir t;
  write_file(t / "s.yaml",
             quarter_scenario("solver: {min_step: 0.05, rtol: 1e-10, atol: 1e-12}\n"));
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("solver failure in IDASolve"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("largest weighted local errors: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(BoundedRuns, SolverKeysAreChecked) {
  TempDir t;
  write_file(t / "s.yaml", quarter_scenario("solver: {max_steps: 1.5}\n"));
  auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'solver.max_steps': expected an integer from 1 "
            "to 1e12, found \"1.5\"\n");
  write_file(t / "s.yaml", quarter_scenario("solver: {min_step: 0}\n"));
  r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'solver.min_step': expected a positive number, "
            "found \"0\"\n");
}

TEST(BoundedRuns, AssemblyFromAFarInitialPositionGivesUp) {
  // An upper arm at 3 rad (kept, as given) cannot close its loop. (The fuzzer's zs = 10 m on
  // the full car assembles: the car starts 10 m up and falls.)
  TempDir t;
  write_file(t / "s.yaml",
             "name: dw\nmodel: " + source("vehicles/models/double_wishbone_half.urdf") +
                 "\nduration: 0.1\ninitial: {positions: {upper1: 3}}\n");
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("vsim: error: scenario 'dw' (s.yaml): at t = 0 s: cannot assemble the "
                        "loops from this "
                        "initial position (model 'double_wishbone_half', largest |g| = ",
                        0),
            0u)
      << r.err;
  for (const char* loop : {"loop1_y", "loop1_z", "loop2_y", "loop2_z"})
    EXPECT_NE(r.err.find(std::string("'") + loop + "' "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("residual of each loop: 'loop1_y' "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t / "out"));
}

TEST(BoundedRuns, ControllerOrderIsBounded) {
  // The fuzzer's 1999th-order transfer function took 48 s per simulated second (the Newton
  // matrix is dense in the controller's states): refused with the limit named. 100 first-order
  // blocks in series are 100 states, well inside it.
  TempDir t;
  std::string den = "1";
  for (int i = 0; i < 1999; ++i) den += ", 1";
  write_file(t / "k.yaml",
             "vsim_controller: 1\nname: k\nmodel: quarter_car\ninputs: [D]\noutputs: [u]\n"
             "controller: {tf: {num: [1], den: [" +
                 den + "]}}\n");
  write_file(t / "s.yaml", quarter_scenario("controller: k.yaml\n"));
  auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: k.yaml:6: key 'controller' (tf): has 1999 states; a controller "
            "may have at most 500\n");
  EXPECT_FALSE(fs::exists(t / "out"));

  std::string blocks, names;
  for (int i = 0; i < 100; ++i) {
    blocks += "  b" + std::to_string(i) + ": {tf: {num: [1], den: [0.001, 1]}}\n";
    names += (i ? ", b" : "b") + std::to_string(i);
  }
  write_file(t / "k.yaml",
             "vsim_controller: 1\nname: k\nmodel: quarter_car\ninputs: [D]\noutputs: [u]\n"
             "blocks:\n" +
                 blocks + "controller: {series: [" + names + "]}\n");
  r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace
}  // namespace vsim::reliability
