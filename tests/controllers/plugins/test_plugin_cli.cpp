// End to end: `vsim run` with plug-in controllers. The sky-hook plug-in against the same law
// written as a built-in transfer-function block; every plug-in error is one line on stderr that
// names the plug-in, the exit code is non-zero and the run directory holds no file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../app/csv.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const fs::path kSource = VSIM_SOURCE_DIR;
const fs::path kBroken = VSIM_TEST_PLUGIN_DIR;

struct RunOutput {
  int code = 0;
  std::string err;
};

RunOutput vsim_run(const fs::path& scenario, const fs::path& out) {
  const fs::path err = out.string() + ".stderr";
  const std::string cmd = std::string(VSIM_BINARY) + " run " + scenario.string() + " --out " +
                          out.string() + " > /dev/null 2> " + err.string();
  RunOutput r;
  r.code = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(err);
  return r;
}

// A scratch directory with a scenario on the quarter car using `controller_yaml`.
class PluginRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsim_plugin_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path scenario(const std::string& controller_yaml, const std::string& extra = "",
                    double duration = 0.5) {
    std::ofstream(dir_ / "ctl.yaml") << controller_yaml;
    const fs::path s = dir_ / "scenario.yaml";
    std::ofstream(s) << "model: " << (kSource / "vehicles/models/quarter_car.urdf").string()
                     << "\ncontroller: ctl.yaml\nduration: " << duration
                     << "\ninputs:\n  zr: {step: {time: 0.1, value: 0.01}}\n"
                     << "output: {dt: 0.001, signals: [zs, zu, D, zs_ddot, u]}\n"
                     << "solver: {rtol: 1.0e-10, atol: 1.0e-12}\n"
                     << extra;
    return s;
  }

  // Runs a scenario expected to fail: returns stderr; asserts that nothing was left behind.
  std::string failing(const fs::path& s) {
    const fs::path out = dir_ / "out";
    const RunOutput r = vsim_run(s, out);
    EXPECT_NE(r.code, 0);
    std::size_t files = 0;
    if (fs::exists(out))
      for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.is_regular_file()) {
          ++files;
          ADD_FAILURE() << "left behind: " << e.path();
        }
    EXPECT_EQ(files, 0u);
    // One line.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    return r.err;
  }

  fs::path dir_;
};

std::string plugin_controller(const std::string& library, const std::string& params,
                              const std::string& inputs = "[zs_dot]",
                              const std::string& rate = "") {
  return "vsim_controller: 1\nname: p\nmodel: quarter_car\ninputs: " + inputs +
         "\noutputs: [u]\ncontroller:\n  plugin:\n    library: " + library +
         "\n    parameters: " + params + (rate.empty() ? "" : "\n    rate: " + rate) + "\n";
}

TEST_F(PluginRun, SkyhookEqualsTheBuiltInTransferFunction) {
  // The plug-in's law u/zs_dot = -(c_sky/k)/(tau s + 1) as a tf block.
  const double c_sky = 3000, k = 12000, tau = 0.01;
  const fs::path out_plugin = dir_ / "plugin", out_tf = dir_ / "tf";
  {
    const fs::path s =
        scenario(plugin_controller("skyhook.so", "{c_sky: 3000, k: 12000, tau: 0.01}"), "", 1.5);
    ASSERT_EQ(vsim_run(s, out_plugin).code, 0);
  }
  {
    std::ostringstream tf;
    tf.precision(17);
    tf << "vsim_controller: 1\nname: tf\ninputs: [zs_dot]\noutputs: [u]\n"
       << "controller: {tf: [[{num: [" << -c_sky / k << "], den: [" << tau << ", 1]}]]}\n";
    const fs::path s = scenario(tf.str(), "", 1.5);
    ASSERT_EQ(vsim_run(s, out_tf).code, 0);
  }
  // The built-in C++ twin from the registry, too.
  const fs::path out_reg = dir_ / "registered";
  {
    const fs::path s = scenario(
        "vsim_controller: 1\nname: r\ninputs: [zs_dot]\noutputs: [u]\ncontroller: {registered: "
        "{name: skyhook, parameters: {c_sky: 3000, k: 12000, tau: 0.01}}}\n",
        "", 1.5);
    ASSERT_EQ(vsim_run(s, out_reg).code, 0);
  }
  for (const fs::path& other : {out_plugin, out_reg}) {
    const auto a = testing::read_csv((other / "timeseries.csv").string());
    const auto b = testing::read_csv((out_tf / "timeseries.csv").string());
    ASSERT_EQ(a.header, b.header);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t c = 1; c < a.header.size(); ++c) {
      double err = 0, scale = 0;
      for (std::size_t r = 0; r < a.rows.size(); ++r) {
        err = std::max(err, std::fabs(a.rows[r][c] - b.rows[r][c]));
        scale = std::max(scale, std::fabs(b.rows[r][c]));
      }
      EXPECT_GT(scale, 0.0) << a.header[c];
      EXPECT_LT(err, 1e-7 * scale) << a.header[c] << " " << other;
    }
  }
}

TEST_F(PluginRun, ShippedPluginScenariosRun) {
  for (const char* name : {"quarter_car_plugin.yaml", "quarter_car_plugin_sampled.yaml"}) {
    // Shortened copies (the shipped files run for seconds).
    std::ifstream in(kSource / "scenarios/files" / name);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::string rel = "../../";
    for (std::size_t p; (p = text.find(rel)) != std::string::npos;)
      text.replace(p, rel.size(), (kSource / "").string());
    text.replace(text.find("duration: 3.0"), 13, "duration: 0.3");
    const fs::path s = dir_ / name;
    std::ofstream(s) << text;
    const fs::path out = dir_ / (std::string(name) + ".out");
    const RunOutput r = vsim_run(s, out);
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    const auto csv = testing::read_csv((out / "timeseries.csv").string());
    const int u = csv.column("u");
    double umax = 0;
    for (const auto& row : csv.rows) umax = std::max(umax, std::fabs(row[u]));
    EXPECT_GT(umax, 1e-3) << name;  // the plug-in acted
    EXPECT_TRUE(fs::exists(out / "passive" / "timeseries.csv")) << name;
  }
}

TEST_F(PluginRun, MissingLibrary) {
  const std::string e = failing(scenario(plugin_controller("./nowhere/libnothing.so", "{}")));
  EXPECT_THAT(e, AllOf(HasSubstr("ctl.yaml:"), HasSubstr("nowhere/libnothing.so"),
                       HasSubstr("no such file")));
}

TEST_F(PluginRun, MissingBareName) {
  const std::string e = failing(scenario(plugin_controller("libnothing.so", "{}")));
  EXPECT_THAT(e, AllOf(HasSubstr("'libnothing.so' not found"), HasSubstr("VSIM_PLUGIN_PATH")));
}

TEST_F(PluginRun, MissingSymbol) {
  const std::string e =
      failing(scenario(plugin_controller((kBroken / "no_create.so").string(), "{}")));
  EXPECT_THAT(e, AllOf(HasSubstr("no_create.so"), HasSubstr("vsim_controller_create")));
}

TEST_F(PluginRun, AbiMismatch) {
  const std::string e =
      failing(scenario(plugin_controller((kBroken / "wrong_abi.so").string(), "{}")));
  EXPECT_THAT(e, AllOf(HasSubstr("wrong_abi.so"), HasSubstr("ABI version 999"),
                       HasSubstr("expects version 1")));
}

TEST_F(PluginRun, CreateFailure) {
  const std::string e = failing(scenario(plugin_controller("skyhook.so", "{k: 12000}")));
  EXPECT_THAT(e, AllOf(HasSubstr("skyhook.so"), HasSubstr("parameter c_sky (N s/m) missing")));
}

TEST_F(PluginRun, SizeMismatch) {
  const std::string e =
      failing(scenario(plugin_controller("skyhook.so", "{c_sky: 1, k: 1}", "[zs_dot, D]")));
  EXPECT_THAT(e, AllOf(HasSubstr("skyhook.so"), HasSubstr("1 inputs"), HasSubstr("2 inputs")));
}

TEST_F(PluginRun, NanDuringTheRunLeavesNothing) {
  const std::string e = failing(scenario(
      plugin_controller((kBroken / "nan_output.so").string(), "{g: 0, t_bad: 0.25}", "[zs]")));
  EXPECT_THAT(e, AllOf(HasSubstr("nan_output.so"), HasSubstr("vsim_controller_outputs"),
                       HasSubstr("nan"), HasSubstr("expected a finite number")));
}

TEST_F(PluginRun, NanInTheComparedRunLeavesNothing) {
  // The main run (passive) succeeds; its files must go too when the compare run fails.
  fs::path s = scenario(
      plugin_controller((kBroken / "nan_output.so").string(), "{g: 0, t_bad: 0.25}", "[zs]"),
      "compare: {label: also, controller: ctl.yaml}\n");
  {
    std::ifstream in(s);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    text.replace(text.find("controller: ctl.yaml\nduration"), 20, "controller: none");
    std::ofstream(s) << text;
  }
  const std::string e = failing(s);
  EXPECT_THAT(e, HasSubstr("nan_output.so"));
}

}  // namespace
}  // namespace vsim

namespace vsim {
namespace {

std::string capture(const std::string& args, int* code) {
  const fs::path out = fs::temp_directory_path() / "vsim_controllers_cmd.txt";
  const std::string cmd = std::string(VSIM_BINARY) + " " + args + " > " + out.string() + " 2>&1";
  *code = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(out);
  return ss.str();
}

TEST(ControllersCommand, ListsThePluginFolderAndDescribesAPlugin) {
  int code = 0;
  std::string s = capture("controllers", &code);
  EXPECT_EQ(code, 0);
  EXPECT_THAT(s, AllOf(HasSubstr("registered controllers"), HasSubstr("skyhook.so"),
                       HasSubstr("sampled_pi.so")));
  s = capture("controllers --plugin skyhook.so --param c_sky=3000 --param k=12000 --param tau=0.01",
              &code);
  EXPECT_EQ(code, 0);
  EXPECT_THAT(s,
              AllOf(HasSubstr("continuous, 1 states, no direct feedthrough"),
                    HasSubstr("inputs    1: zs_dot"), HasSubstr("states    1: zs_dot_filtered")));
  s = capture("controllers --plugin sampled_pi.so --param kp=1 --param ki=2 --rate 500", &code);
  EXPECT_EQ(code, 0);
  EXPECT_THAT(s, HasSubstr("sampled, 500 Hz"));
  s = capture("controllers --plugin " + (kBroken / "wrong_abi.so").string(), &code);
  EXPECT_NE(code, 0);
  EXPECT_THAT(s, AllOf(HasSubstr("vsim: error: --plugin: plug-in"), HasSubstr("ABI version 999")));
}

}  // namespace
}  // namespace vsim
