// Scenarios with a controller in the loop: the `controller:` key, its errors, the commands and
// controller states as columns, and the passive compare run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vsim/scenarios/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using namespace vsim::scenarios;

fs::path models_dir() {
  return fs::path(VSIM_SOURCE_DIR) / "vehicles" / "models";
}

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("vsim_scenario_ctrl_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const std::string kCtrl = "../../controllers/thesis/quarter_car_hinf.yaml";

std::string base(const std::string& extra) {
  return "name: t\nmodel: quarter_car.urdf\nduration: 0.5\ncontroller: " + kCtrl + "\n" + extra;
}

std::string run_error(const std::string& yaml, const fs::path& out) {
  try {
    RunOptions o;
    o.out_dir = out;
    run_scenario(load_scenario_from_string(yaml, "s.yaml", models_dir()), o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ScenarioController, CommandedInputInTheScenarioIsAnError) {
  TempDir d;
  const std::string e = run_error(base("inputs:\n  u: 0.01\n"), d.path() / "r");
  EXPECT_THAT(e, HasSubstr("s.yaml:6: key 'inputs.u': the input is commanded by the controller "
                           "'quarter_car_hinf'"));
  EXPECT_FALSE(fs::exists(d.path() / "r"));
}

TEST(ScenarioController, MissingControllerFile) {
  TempDir d;
  const std::string e =
      run_error("name: t\nmodel: quarter_car.urdf\nduration: 0.5\ncontroller: nothing.yaml\n",
                d.path() / "r");
  EXPECT_THAT(e, HasSubstr("s.yaml:4: key 'controller': the file"));
  EXPECT_THAT(e, HasSubstr("does not exist"));
}

TEST(ScenarioController, ControllerForAnotherModel) {
  TempDir d;
  const std::string yaml =
      "name: t\nmodel: half_car.urdf\nduration: 0.5\ncontroller: " + kCtrl + "\n";
  EXPECT_THAT(run_error(yaml, d.path() / "r"), HasSubstr("is for model 'quarter_car'"));
}

TEST(ScenarioController, CommandsAndStatesAreColumnsAndComparePassive) {
  TempDir d;
  const std::string yaml = base(
      "inputs:\n  Fs: {step: {time: 0.1, value: 1000}}\noutput:\n  dt: 0.05\n"
      "  signals: [zs, u, \"ctrl:K1.x1\"]\ncompare: {label: passive, controller: none}\n");
  const Scenario sc = load_scenario_from_string(yaml, "s.yaml", models_dir());
  EXPECT_TRUE(sc.compare.controller_set);
  EXPECT_TRUE(sc.compare.controller.empty());
  RunOptions o;
  o.out_dir = d.path() / "r";
  const auto r = run_scenario(sc, o);
  std::ifstream in(r.timeseries);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time,zs,u,ctrl:K1.x1");
  // The command moves once the load acts (negative: the actuator shortens against the load,
  // the stiffening of controllers.md §1.3), and the states with it.
  double u_min = 0.0, x_abs = 0.0;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string t, zs, u, x;
    std::getline(ss, t, ',');
    std::getline(ss, zs, ',');
    std::getline(ss, u, ',');
    std::getline(ss, x, ',');
    u_min = std::min(u_min, std::stod(u));
    x_abs = std::max(x_abs, std::fabs(std::stod(x)));
  }
  EXPECT_LT(u_min, -1e-3);
  EXPECT_GT(x_abs, 0.0);
  // The passive run via run_scenario with the compare's controller.
  Scenario passive = sc;
  passive.controller = sc.compare.controller;
  o.out_dir = d.path() / "p";
  const auto rp = run_scenario(passive, o);
  EXPECT_GT(rp.signals[0].final, 5 * r.signals[0].final);  // zs: softer without the controller
}

TEST(ScenarioController, ShippedActiveScenariosRunWithTheirTwins) {
  // Every shipped scenario with a controller runs (first 0.5 s) with its compare twin, and the
  // controller's commands move.
  TempDir d;
  int n = 0;
  for (const auto& f : fs::directory_iterator(fs::path(VSIM_SOURCE_DIR) / "scenarios/files")) {
    if (f.path().extension() != ".yaml") continue;
    Scenario sc = load_scenario(f.path());
    if (sc.controller.empty()) continue;
    ASSERT_TRUE(sc.compare.present && sc.compare.controller_set) << f.path();
    sc.duration = std::min(sc.duration, 0.5);
    sc.metrics.from = std::min(sc.metrics.from, sc.duration);
    sc.render.present = false;
    sc.plots.clear();
    RunOptions o;
    o.out_dir = d.path() / sc.name;
    const auto r = run_scenario(sc, o);
    Scenario twin = sc;
    twin.controller = sc.compare.controller;
    o.out_dir = d.path() / (sc.name + "_twin");
    const auto rt = run_scenario(twin, o);
    double moved = 0.0;
    for (const auto& s : r.signals)
      if (s.name.size() >= 1 && s.name[0] == 'u')
        moved = std::max({moved, std::fabs(s.min), std::fabs(s.max)});
    EXPECT_GT(moved, 0.0) << f.path();
    EXPECT_EQ(rt.rows, r.rows) << f.path();
    ++n;
  }
  EXPECT_GE(n, 11);
}
