// Every error locates itself (issue 18, part 4), end to end through `vsim`: a .tir key missing
// with its section, passivity-spec errors, an unknown parameter set chosen by a scenario, and
// what drove a solver failure. Each is a minimised input with its exact error.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support.hpp"

namespace vsim::reliability {
namespace {

const std::string kQuarter = source("vehicles/models/quarter_car.urdf");

// The text without its first line that starts with `key`.
std::string without_line(std::string text, const std::string& key) {
  const auto at = text.find("\n" + key);
  EXPECT_NE(at, std::string::npos) << key;
  if (at != std::string::npos) text.erase(at + 1, text.find('\n', at + 1) - at);
  return text;
}

// A .tir file: a missing key names its section's line; a key whose whole section is missing is
// reported at the file's last line (where the section would go).
TEST(ErrorLocations, TirKeyMissingWithItsSectionGivesTheLastLine) {
  TempDir t;
  write_file(t / "t.tir",
             "[MODEL]\n"                                                   // 1
             "FITTYP = 61\n"                                               // 2
             "[DIMENSION]\n"                                               // 3
             "UNLOADED_RADIUS = 0.3\n"                                     // 4
             "[LONGITUDINAL_COEFFICIENTS]\n"                               // 5
             "PCX1 = 1.6\nPDX1 = 1.1\nPKX1 = 20\n"                         // 6-8
             "[LATERAL_COEFFICIENTS]\n"                                    // 9
             "PCY1 = 1.3\nPDY1 = 0.9\nPKY1 = -15\nPKY2 = 2\nPKY4 = 2\n");  // 10-14
  const auto r = vsim("tyre t.tir --fz 4000 --slip 0", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: t.tir:14: missing key 'FNOMIN' in [VERTICAL] (required by MF 6.1); the "
            "file has no such section\n");
}

TEST(ErrorLocations, TirKeyMissingInItsSectionGivesTheSectionLine) {
  // The fuzzer's deletion of one line of a shipped file.
  TempDir t;
  const std::string tir = slurp(source("tyres/data/example_205_60R15.tir"));
  const std::string cut = without_line(tir, "FNOMIN");
  write_file(t / "t.tir", cut);
  const auto r = vsim("tyre t.tir --fz 4000 --slip 0", t.path);
  EXPECT_EQ(r.status, 1);
  const std::regex expected(
      "vsim: error: t.tir:([0-9]+): missing key 'FNOMIN' in \\[VERTICAL\\] \\(required by MF "
      "[0-9.]+\\)\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.err, m, expected)) << r.err;
  // The line is the [VERTICAL] header's.
  const int line = std::stoi(m[1]);
  int n = 1;
  std::size_t pos = 0;
  while (n < line && (pos = cut.find('\n', pos)) != std::string::npos) ++pos, ++n;
  EXPECT_EQ(cut.compare(pos, 10, "[VERTICAL]"), 0) << cut.substr(pos, 40);
}

std::string passivity_spec(const std::string& hard, const std::string& load_force) {
  return "name: q\n"  // 1
         "model: " +
         kQuarter +
         "\n"  // 2
         "hard: " +
         hard +
         "\n"             // 3
         "soft: soft\n"   // 4
         "load_ports:\n"  // 5
         "  - {force: " +
         load_force +
         ", displacement: zs}\n"                                // 6
         "road_ports:\n"                                        // 7
         "  - {force: Fr, road: zr}\n"                          // 8
         "frequency: {from: 1.0e-2, to: 1.0e3, points: 10}\n";  // 9
}

TEST(ErrorLocations, PassivitySpecUnknownParameterSetIsTheSpecsKey) {
  TempDir t;
  write_file(t / "p.yaml", passivity_spec("stiff", "Fs"));
  const auto r = vsim("passivity p.yaml", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "vsim: error: p.yaml:3: key 'hard': unknown parameter set 'stiff' of model " +
                       kQuarter + "; this model has: soft, hard\n");
}

TEST(ErrorLocations, PassivitySpecUnknownPortIsThePortsLine) {
  TempDir t;
  write_file(t / "p.yaml", passivity_spec("hard", "Fz"));
  const auto r = vsim("passivity p.yaml", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("vsim: error: p.yaml:6: key 'load_ports[0].force': model 'quarter_car' (" +
                            kQuarter + ") has no input 'Fz'; it has: Fs, zr",
                        0),
            0u)
      << r.err;
}

TEST(ErrorLocations, PassivitySpecMissingModelIsTheModelKey) {
  TempDir t;
  write_file(t / "p.yaml",
             "name: q\nmodel: nope.urdf\nhard: hard\nsoft: soft\n"
             "load_ports: [{force: Fs, displacement: zs}]\n"
             "road_ports: [{force: Fr, road: zr}]\n");
  const auto r = vsim("passivity p.yaml", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: p.yaml:2: key 'model': the file 'nope.urdf' does not exist "
            "(paths are relative to the spec file)\n");
}

// An unknown parameter set chosen by a scenario is the scenario's key, naming the model file.
TEST(ErrorLocations, ScenarioUnknownParameterSetIsTheScenariosKey) {
  TempDir t;
  write_file(t / "s.yaml",
             "name: q\nmodel: " + kQuarter + "\nparameter_set: medium\nduration: 0.1\n");
  auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:3: key 'parameter_set': unknown parameter set 'medium' "
            "of model " +
                kQuarter + "; this model has: soft, hard\n");
  EXPECT_FALSE(fs::exists(t / "out"));
  // --params replaces it: the option is named.
  r = vsim("run s.yaml --out out --params firm", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "vsim: error: --params firm: unknown parameter set 'firm' of model " + kQuarter +
                       "; this model has: soft, hard\n");
}

TEST(ErrorLocations, CompareUnknownParameterSetIsTheComparesKey) {
  TempDir t;
  write_file(t / "s.yaml", "name: q\nmodel: " + kQuarter +
                               "\nduration: 0.1\ncompare:\n  label: other\n"
                               "  parameter_set: medium\n");
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: s.yaml:6: key 'compare.parameter_set': unknown parameter set "
            "'medium' of model " +
                kQuarter + "; this model has: soft, hard\n");
  EXPECT_FALSE(fs::exists(t / "out"));
}

// A solver failure names the input and the element value that drove it: the fuzzer's input of
// 1e18 N on the quarter car, with a step budget that stops the run at once.
TEST(ErrorLocations, SolverFailureNamesTheInputThatDroveIt) {
  TempDir t;
  write_file(t / "s.yaml", "name: q\nmodel: " + kQuarter +
                               "\nduration: 1\ninputs: {Fs: {step: {time: 0, value: 1e18}}}\n"
                               "solver: {max_steps: 40}\n");
  const auto r = vsim("run s.yaml --out out", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(
      r.err.rfind("vsim: error: scenario 'q' (s.yaml): solver failure in IDASolve at t = ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("; largest input 'Fs' = 1e+18; largest element value: 'load' (line_force) "
                       "force = 1e+18\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line";
  EXPECT_FALSE(fs::exists(t / "out"));
}

}  // namespace
}  // namespace vsim::reliability
