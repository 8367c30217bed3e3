// Bounded parsing (issue 18, part 1): every recursive reader has a depth limit and numbers are
// read strictly. Each case is a minimised hostile input with its exact error.
#include <gtest/gtest.h>

#include <string>

#include "support.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/files/expression.hpp"
#include "vsim/files/text.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::reliability {
namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::string expression_error(const std::string& text) {
  try {
    files::evaluate_expression(text, [](const std::string&) { return std::nullopt; });
  } catch (const files::ExpressionError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoundedParsing, ExpressionDepthLimitIsExact) {
  // 256 levels are fine, 257 are not: parentheses, function calls and unary signs alike.
  EXPECT_EQ(files::evaluate_expression(repeat("(", 255) + "2" + repeat(")", 255), {}), 2.0);
  EXPECT_EQ(files::evaluate_expression(repeat("-", 256) + "2", {}), 2.0);
  const std::string deep = repeat("(", 300) + "1" + repeat(")", 300);
  EXPECT_EQ(expression_error(deep),
            "in expression \"" + repeat("(", 80) +
                "...\" at column 258: nested more than 256 levels deep (parentheses, function "
                "calls or signs)");
}

TEST(BoundedParsing, HostileExpressionsFromTheFuzzerAreErrorsNotCrashes) {
  // The three stack overflows of the issue, at the sizes the fuzzer found.
  EXPECT_NE(expression_error(repeat("(", 15000) + "1" + repeat(")", 15000)).find("nested more"),
            std::string::npos);
  EXPECT_NE(expression_error(repeat("sqrt(", 20000) + "4" + repeat(")", 20000)).find("nested more"),
            std::string::npos);
  EXPECT_NE(expression_error(repeat("-", 1000000) + "1").find("nested more"), std::string::npos);
  EXPECT_NE(expression_error(repeat("2^", 100000) + "1").find("nested more"), std::string::npos);
}

TEST(BoundedParsing, ExpressionNumbersAreFinite) {
  EXPECT_EQ(expression_error("1e999"), "expression \"1e999\" does not evaluate to a finite number");
  EXPECT_EQ(expression_error("1e-310"),
            "expression \"1e-310\" does not evaluate to a normal number (it is subnormal, 1e-310)");
  EXPECT_FALSE(files::parse_number("1e-310"));
  EXPECT_FALSE(files::parse_number("inf"));
  EXPECT_FALSE(files::parse_number("nan"));
  EXPECT_EQ(files::parse_number("0"), 0.0);
}

TEST(BoundedParsing, EscapedTextIsOnePrintableLine) {
  EXPECT_EQ(files::escape_text("a\nb\tc\x01"), "a\\nb\\tc\\x01");
  EXPECT_EQ(files::escape_text("caf\xc3\xa9"), "caf\xc3\xa9");       // valid UTF-8 kept
  EXPECT_EQ(files::escape_text("ab\xff\xc3(d"), "ab\\xff\\xc3(d");   // invalid escaped
  EXPECT_EQ(files::escape_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(files::escape_text(std::string(300, 'x'), 10), std::string(10, 'x') + "...");
}

std::string scenario_error(const std::string& yaml) {
  try {
    scenarios::load_scenario_from_string(yaml, "sc.yaml", ".");
  } catch (const scenarios::ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoundedParsing, ScenarioNumbersAreStrict) {
  EXPECT_EQ(scenario_error("model: m.urdf\nduration: 1e999\n"),
            "sc.yaml:2: key 'duration': expected a finite number, found \"1e999\"");
  EXPECT_EQ(scenario_error("model: m.urdf\nduration: .inf\n"),
            "sc.yaml:2: key 'duration': expected a number, found \".inf\"");
  EXPECT_EQ(scenario_error("model: m.urdf\nduration: 1\ninputs: {Fs: 1e-320}\n"),
            "sc.yaml:3: key 'inputs.Fs': expected a number that is zero or at least 2.2e-308 in "
            "magnitude, found \"1e-320\"");
  EXPECT_EQ(scenario_error("model: m.urdf\nduration: 1\nrender: {fps: 1e300}\n"),
            "sc.yaml:3: key 'render.fps': expected an integer from 1 to 240, found \"1e300\"");
  EXPECT_EQ(
      scenario_error("model: m.urdf\nduration: 1\nsolver: {max_order: 99999999999999999999}\n"),
      "sc.yaml:3: key 'solver.max_order': expected an integer from 1 to 5, found "
      "\"99999999999999999999\"");
}

TEST(BoundedParsing, DeepYamlIsAnErrorWithItsLine) {
  const std::string e =
      scenario_error("model: m.urdf\nduration: 1\ndescription: " + repeat("[", 100000));
  EXPECT_EQ(e, "sc.yaml:3: malformed YAML: nested more than 2000 levels deep") << e;
}

TEST(BoundedParsing, ControlCharactersInKeysAreEscaped) {
  EXPECT_EQ(scenario_error("model: m.urdf\nduration: 1\n\"dur\\nation\\x01\": 2\n"),
            "sc.yaml:3: key 'dur\\nation\\x01': unknown key; expected one of: allow_other_model, "
            "compare, controller, description, duration, initial, inputs, label, metrics, model, "
            "name, output, parameter_set, parameters, plots, render, road, solver, when");
}

std::string controller_error(const std::string& yaml) {
  try {
    controllers::load_controller_from_string(yaml, "k.yaml", ".");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoundedParsing, ControllerBlocksNestAtMost256Deep) {
  // A chain of names b0 -> b1 -> ... (each a line of its own) and a nested series.
  std::string chain = "vsim_controller: 1\nname: k\ninputs: [a]\noutputs: [b]\nblocks:\n";
  for (int i = 0; i < 300; ++i)
    chain += "  b" + std::to_string(i) + ": b" + std::to_string(i + 1) + "\n";
  chain += "  b300: {gain: 1}\ncontroller: b0\n";
  EXPECT_EQ(controller_error(chain),
            "k.yaml:261: block 'b255': blocks nested (or referring to each other by name) more "
            "than 256 levels deep");
  // Blocks nested inside one another in the YAML meet yaml-cpp's own depth limit first.
  const std::string nested =
      "vsim_controller: 1\nname: k\ninputs: [a]\noutputs: [b]\ncontroller: " +
      repeat("{series: [", 300) + "{gain: 1}" + repeat("]}", 300) + "\n";
  EXPECT_EQ(controller_error(nested),
            "k.yaml:5: malformed YAML: nested more than 2000 levels deep");
}

TEST(BoundedParsing, ControllerNumbersAreStrict) {
  const std::string head = "vsim_controller: 1\nname: k\ninputs: [a]\noutputs: [b]\n";
  EXPECT_EQ(
      controller_error(head + "controller: {gain: 1e999}\n"),
      "k.yaml:5: key 'controller' (gain): cannot evaluate '1e999': expression \"1e999\" does not "
      "evaluate to a finite number (names are the controller's parameters and the model's)");
}

const char* kModel = R"(<?xml version="1.0"?>
<robot name="m" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:parameter name="ms" value="250"/>
  <vsim:parameter name="k" value="%s"/>
  <link name="world"/>
  <link name="body"><inertial><mass value="${ms}"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="zs" type="prismatic"><parent link="world"/><child link="body"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)";

std::string model_error(const std::string& k, const std::string& set = "") {
  char buf[4096];
  std::snprintf(buf, sizeof buf, kModel, k.c_str());
  vehicles::LoadOptions lo;
  if (!set.empty()) lo.overrides.push_back({"k", set, "--set"});
  try {
    vehicles::load_vehicle_from_string(buf, "m.urdf", lo);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoundedParsing, ModelExpressionsAndNumbers) {
  EXPECT_EQ(model_error("1"), "no error");
  EXPECT_EQ(model_error("1e999"),
            "m.urdf:4: <vsim:parameter name=\"k\">: attribute 'value': expression \"1e999\" does "
            "not evaluate to a finite number");
  const std::string e = model_error(repeat("(", 1000) + "1" + repeat(")", 1000));
  EXPECT_EQ(e.rfind("m.urdf:4: <vsim:parameter name=\"k\">: attribute 'value': in expression", 0),
            0u)
      << e;
  EXPECT_NE(e.find("nested more than 256 levels deep"), std::string::npos) << e;
}

TEST(BoundedParsing, SetValuesAreBoundedOnTheCommandLine) {
  TempDir t;
  const auto r = vsim("info " + source("vehicles/models/quarter_car.urdf") +
                          " --set 'ks=" + repeat("(", 20000) + "1" + repeat(")", 20000) + "'",
                      t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nested more than 256 levels deep"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line";
}

TEST(BoundedParsing, PassivityPointsAreBounded) {
  TempDir t;
  write_file(t / "p.yaml",
             "model: " + source("vehicles/models/quarter_car.urdf") +
                 "\nhard: hard\nsoft: soft\nload_ports: [{force: Fs, displacement: zs}]\n"
                 "road_ports: []\nfrequency: {points: 1e12}\n");
  const auto r = vsim("passivity p.yaml", t.path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "vsim: error: p.yaml:6: key 'frequency.points': expected an integer from 2 to "
            "100000, found \"1e12\"\n");
}

}  // namespace
}  // namespace vsim::reliability
