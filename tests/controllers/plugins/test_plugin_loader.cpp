// The plug-in loader against the example plug-ins and the broken ones built for these tests:
// every error names the library and says what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "vsim/controllers/plugin.hpp"

namespace vsim::controllers {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const fs::path kBroken = VSIM_TEST_PLUGIN_DIR;
const fs::path kExamples = VSIM_EXAMPLE_PLUGIN_DIR;

PluginRequest request(const fs::path& lib, std::vector<PluginParameter> params = {},
                      double rate = 0.0) {
  PluginRequest r;
  r.library = lib;
  r.parameters = std::move(params);
  r.rate = rate;
  r.context = "ctl.yaml:7: block 'K'";
  return r;
}

PluginParameter num(const std::string& name, double v) {
  return {name, v, std::to_string(v)};
}

std::string load_error(const PluginRequest& r) {
  try {
    Plugin::load(r);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PluginLoader, SkyhookReportsItsSizesAndNames) {
  auto p = Plugin::load(
      request(kExamples / "skyhook.so", {num("c_sky", 2000), num("k", 12000), num("tau", 0.01)}));
  EXPECT_EQ(p->num_inputs(), 1);
  EXPECT_EQ(p->num_outputs(), 1);
  EXPECT_EQ(p->num_states(), 1);
  EXPECT_FALSE(p->sampled());
  EXPECT_FALSE(p->direct_feedthrough());
  EXPECT_EQ(p->input_names().at(0), "zs_dot");
  EXPECT_EQ(p->state_names().at(0), "zs_dot_filtered");
  // u/zs_dot = -(c/k)/(tau s + 1): x' = (y - x)/tau, u = -(c/k) x.
  const double x = 0.3, y = 0.5;
  double xdot = 0, u = 0, x0 = 0;
  p->derivatives(0.0, &x, &y, &xdot);
  p->outputs(0.0, &x, &y, &u);
  p->initial_states(0.0, &y, &x0);
  EXPECT_DOUBLE_EQ(xdot, (y - x) / 0.01);
  EXPECT_DOUBLE_EQ(u, -2000.0 / 12000.0 * x);
  EXPECT_DOUBLE_EQ(x0, y);
}

TEST(PluginLoader, SkyhookWithoutFilterFeedsThrough) {
  auto p = Plugin::load(request(kExamples / "skyhook.so", {num("c_sky", 2000), num("k", 12000)}));
  EXPECT_EQ(p->num_states(), 0);
  EXPECT_TRUE(p->direct_feedthrough());
  EXPECT_EQ(p->state_names().size(), 0u);
}

TEST(PluginLoader, SampledPiFollowsItsLaw) {
  auto p = Plugin::load(request(kExamples / "sampled_pi.so", {num("kp", 2), num("ki", 10)}, 500));
  EXPECT_TRUE(p->sampled());
  EXPECT_DOUBLE_EQ(p->sample_rate(), 500.0);
  EXPECT_EQ(p->num_states(), 0);
  // e_k = -y_k, I_k = I_{k-1} + T e_k, u_k = kp e_k + ki I_k.
  const double T = 1.0 / 500.0;
  const double ys[] = {0.1, -0.2, 0.05};
  double integral = 0.0;
  for (int k = 0; k < 3; ++k) {
    double u = 0.0;
    p->step(k * T, &ys[k], &u);
    integral += T * -ys[k];
    EXPECT_DOUBLE_EQ(u, 2 * -ys[k] + 10 * integral) << k;
  }
}

TEST(PluginLoader, MissingFileNamesThePath) {
  const std::string e = load_error(request(kBroken / "does_not_exist.so"));
  EXPECT_THAT(e, AllOf(HasSubstr("ctl.yaml:7: block 'K'"), HasSubstr("does_not_exist.so"),
                       HasSubstr("no such file"), HasSubstr("expected a shared library")));
}

TEST(PluginLoader, NotALibrary) {
  const fs::path f = fs::temp_directory_path() / "vsim_not_a_plugin.so";
  std::ofstream(f) << "not an ELF file\n";
  const std::string e = load_error(request(f));
  EXPECT_THAT(e, AllOf(HasSubstr(f.string()), HasSubstr("cannot be loaded")));
  fs::remove(f);
}

TEST(PluginLoader, MissingSymbolIsNamed) {
  const std::string e = load_error(request(kBroken / "no_create.so"));
  EXPECT_THAT(e, AllOf(HasSubstr((kBroken / "no_create.so").string()),
                       HasSubstr("does not export the required function vsim_controller_create")));
}

TEST(PluginLoader, WrongAbiVersion) {
  const std::string e = load_error(request(kBroken / "wrong_abi.so"));
  EXPECT_THAT(e, AllOf(HasSubstr("wrong_abi.so"), HasSubstr("ABI version 999"),
                       HasSubstr("expects version 1")));
}

TEST(PluginLoader, CreateFailureCarriesThePluginsMessage) {
  const std::string e = load_error(request(kExamples / "skyhook.so", {num("k", 12000)}));
  EXPECT_THAT(e, AllOf(HasSubstr("skyhook.so"), HasSubstr("vsim_controller_create failed"),
                       HasSubstr("parameter c_sky (N s/m) missing")));
  const std::string e2 =
      load_error(request(kExamples / "skyhook.so", {num("c_sky", 1), num("k", 1), num("gain", 3)}));
  EXPECT_THAT(e2, HasSubstr("unknown parameter 'gain'"));
}

TEST(PluginLoader, SizeMismatchAgainstTheControllerFile) {
  PluginRequest r = request(kExamples / "skyhook.so", {num("c_sky", 1), num("k", 1)});
  r.expected_inputs = 2;
  EXPECT_THAT(load_error(r), AllOf(HasSubstr("skyhook.so"), HasSubstr("has 1 inputs, expected 2")));
  r.expected_inputs = 1;
  r.expected_outputs = 3;
  EXPECT_THAT(load_error(r), HasSubstr("has 1 outputs, expected 3"));
}

TEST(PluginLoader, RateRules) {
  // A continuous plug-in refuses a rate; a sampled one needs one (its own messages).
  EXPECT_THAT(load_error(request(kExamples / "skyhook.so", {num("c_sky", 1), num("k", 1)}, 100)),
              HasSubstr("remove 'rate:'"));
  EXPECT_THAT(load_error(request(kExamples / "sampled_pi.so", {num("kp", 1), num("ki", 1)})),
              HasSubstr("give the block a 'rate:'"));
  EXPECT_THAT(load_error(request(kExamples / "sampled_pi.so", {num("kp", 1), num("ki", 1)}, -5)),
              HasSubstr("expected a positive, finite sample rate"));
  // A plug-in may state its own rate when the block gives none.
  auto p = Plugin::load(request(kBroken / "failing_step.so"));
  EXPECT_DOUBLE_EQ(p->sample_rate(), 100.0);
}

TEST(PluginLoader, NanAndInfOutputsAreErrors) {
  auto p = Plugin::load(request(kBroken / "nan_output.so", {num("g", 2), num("t_bad", 1)}));
  const double x = 0, y = 3;
  double u = 0;
  p->outputs(0.5, &x, &y, &u);
  EXPECT_DOUBLE_EQ(u, 6.0);
  try {
    p->outputs(1.0, &x, &y, &u);
    FAIL() << "no error for NaN";
  } catch (const PluginError& e) {
    EXPECT_THAT(
        std::string(e.what()),
        AllOf(HasSubstr("nan_output.so"), HasSubstr("vsim_controller_outputs returned u[0]"),
              HasSubstr("nan"), HasSubstr("at t = 1 s"), HasSubstr("expected a finite")));
  }
  auto q = Plugin::load(
      request(kBroken / "nan_output.so", {num("t_bad", 0), num("mode", 1), num("states", 1)}));
  double xdot = 0;
  EXPECT_THROW(q->derivatives(0.0, &x, &y, &xdot), PluginError);
  try {
    q->derivatives(0.0, &x, &y, &xdot);
  } catch (const PluginError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("vsim_controller_derivatives returned xdot[0] (x1) = inf")));
  }
}

TEST(PluginLoader, FailingStepReportsCodeAndMessage) {
  auto p = Plugin::load(request(kBroken / "failing_step.so"));
  const double y = 4.5;
  double u = 1;
  p->step(0.0, &y, &u);
  EXPECT_EQ(u, 0.0);
  try {
    p->step(0.01, &y, &u);
    FAIL();
  } catch (const PluginError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("failing_step.so"), HasSubstr("vsim_controller_step failed"),
                      HasSubstr("code 7"), HasSubstr("sensor out of range (y = 4.5)")));
  }
}

TEST(PluginLoader, ResolveBareNamesAndPaths) {
  const fs::path base = "/some/dir";
  EXPECT_EQ(resolve_plugin_library("../lib/x.so", base), base / "../lib/x.so");
  EXPECT_EQ(resolve_plugin_library("/abs/x.so", base), fs::path("/abs/x.so"));
  // Bare names: VSIM_PLUGIN_PATH first, then the file's directory, then vsim's plug-in dir.
  setenv("VSIM_PLUGIN_PATH", (std::string("/nonexistent:") + kBroken.string()).c_str(), 1);
  EXPECT_EQ(resolve_plugin_library("wrong_abi.so", base), kBroken / "wrong_abi.so");
  unsetenv("VSIM_PLUGIN_PATH");
  EXPECT_EQ(resolve_plugin_library("wrong_abi.so", kBroken), kBroken / "wrong_abi.so");
  // The test binary lives in <build>/bin, so vsim's plug-in dir is <build>/lib/vsim/plugins.
  EXPECT_TRUE(fs::equivalent(resolve_plugin_library("skyhook.so", base).parent_path(), kExamples));
  try {
    resolve_plugin_library("nothing_here.so", base, "c.yaml:3: block 'P'");
    FAIL();
  } catch (const PluginError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("c.yaml:3: block 'P'"), HasSubstr("'nothing_here.so' not found"),
                      HasSubstr("/some/dir")));
  }
}

}  // namespace
}  // namespace vsim::controllers
