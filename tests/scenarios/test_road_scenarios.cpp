// The road: section of scenario files (docs/ride.md): errors, the rear wheel's delay at a
// speed, and sampling under the contact points of a model with a forward coordinate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kModels = fs::path(VSIM_SOURCE_DIR) / "vehicles/models";

std::string run_error(const std::string& yaml) {
  try {
    const Scenario sc = load_scenario_from_string(yaml, "road.yaml", kModels);
    RunOptions o;
    o.out_dir = fs::temp_directory_path() / "vsim_road_error";
    o.quiet = true;
    run_scenario(sc, o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(RoadScenario, ErrorsNameTheKey) {
  EXPECT_THAT(run_error("model: quarter_car.urdf\nduration: 1\nroad: {speed: 20, isos: 1}\n"),
              HasSubstr("road.yaml:3: key 'road.isos': unknown key"));
  EXPECT_THAT(run_error("model: quarter_car.urdf\nduration: 1\nroad:\n  iso8608: {class: C}\n"),
              HasSubstr("expected a 'speed'"));
  EXPECT_THAT(run_error("model: quarter_car.urdf\nduration: 1\n"
                        "road: {speed: 20, iso8608: {class: J}}\n"),
              HasSubstr("key 'road.iso8608.class': expected one of A, B, C"));
  EXPECT_THAT(run_error("model: quarter_car.urdf\nduration: 1\nroad: {speed: 20}\n"
                        "inputs: {zr: 0.01}\n"),
              HasSubstr("road.yaml:4: key 'inputs.zr': the input follows the road"));
  EXPECT_THAT(run_error("model: trailing_arm.urdf\nduration: 1\nroad: {speed: 10}\n"),
              HasSubstr("road.yaml:3: key 'road.speed': model 'trailing_arm' has a forward "
                        "coordinate 'body.t1'"));
  EXPECT_THAT(
      run_error("model: quarter_car.urdf\nduration: 1\nroad:\n  speed: 1\n"
                "  wheels: {zq: {x: 0, y: 0}}\n"),
      HasSubstr("road.yaml:5: key 'road.wheels.zq': model 'quarter_car' has no input 'zq'"));
  EXPECT_THAT(run_error("model: quarter_car.urdf\nduration: 1\nroad:\n  speed: 1\n  events:\n"
                        "    - bump: {at: 1, height: 0.1}\n"),
              HasSubstr("road.yaml:6: key 'road.events[0].bump': missing required key 'length'"));
  EXPECT_THAT(run_error("model: quarter_car.urdf\nduration: 1\nmetrics: {from: 2}\n"),
              HasSubstr("key 'metrics.from': expected at most the duration"));
}

TEST(RoadScenario, RigidWheelsCannotTakeARoadAndSayWhy) {
  // trailing_arm_rigid's wheels are held at a fixed height above a flat road (kt = infinity):
  // with or without a speed, with or without declared wheels, the road is refused, naming the
  // constraints, not run with its zr inputs silently unused.
  for (const char* road : {"road: {events: [{bump: {at: 1, height: 0.05, length: 1}}]}\n",
                           "road: {speed: 10, iso8608: {class: C}}\n",
                           "road:\n  events: [{step: {at: 1, height: 0.01}}]\n"
                           "  wheels: {zr1: {x: 1.3, y: 0}, zr2: {x: -1.5, y: 0}}\n"}) {
    const std::string e =
        run_error(std::string("model: trailing_arm_rigid.urdf\nduration: 1\n") + road);
    EXPECT_THAT(e, ::testing::StartsWith("road.yaml:")) << road;  // the road: section's line
    EXPECT_THAT(e, HasSubstr(": key 'road': model 'trailing_arm_rigid' cannot take a road: its "
                             "wheels are rigid"))
        << road;
    EXPECT_THAT(e, HasSubstr("tyre1.height, tyre2.height")) << road;
  }
}

// Time of the largest value of `signal` in a run's timeseries.csv.
double peak_time(const fs::path& csv, const std::string& signal) {
  std::ifstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::stringstream hs(line);
  int col = -1, k = 0;
  while (std::getline(hs, cell, ',')) {
    if (cell == signal) col = k;
    ++k;
  }
  double best = -1e300, t_best = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    double t = 0, v = 0;
    for (int c = 0; std::getline(ss, cell, ','); ++c) {
      if (c == 0) t = std::stod(cell);
      if (c == col) v = std::stod(cell);
    }
    if (v > best) best = v, t_best = t;
  }
  return t_best;
}

TEST(RoadScenario, RearWheelSeesTheFrontProfileWheelbaseOverSpeedLater) {
  // Half car: front contact at x = l1 = 1.15, rear at -l2 = -1.35. A cosine bump 0.5 m long at
  // 4 m: its top (4.25 m) reaches the front wheel at 4.25/5 s and the rear 2.5/5 s later.
  const Scenario sc = load_scenario_from_string(
      "model: half_car.urdf\nduration: 2\noutput: {dt: 0.001}\n"
      "road:\n  speed: 5\n  events:\n    - bump: {at: 4, height: 0.01, length: 0.5, shape: "
      "cosine}\n",
      "bump.yaml", kModels);
  RunOptions o;
  o.out_dir = fs::temp_directory_path() / "vsim_road_delay";
  o.quiet = true;
  const RunResult r = run_scenario(sc, o);
  EXPECT_NEAR(peak_time(r.timeseries, "zr1"), 0.85, 1e-9);
  EXPECT_NEAR(peak_time(r.timeseries, "zr2"), 0.85 + 0.5, 1e-9);
  nlohmann::json j;
  std::ifstream(r.summary) >> j;
  EXPECT_DOUBLE_EQ(j["road"]["wheels"]["zr2"]["distance_behind_front"].get<double>(), 2.5);
  // The ride block: the static loads carry the weight (1600 + 2 x 100 kg) and share it by
  // the lever rule l2 : l1 plus each unsprung mass, to the geometry's change at the
  // equilibrium (the body sinks and pitches; a few parts in 1e5).
  const double g = 9.81, W = 1600 * g;
  const double f1 = j["ride"]["corners"]["zr1"]["static_load"].get<double>();
  const double f2 = j["ride"]["corners"]["zr2"]["static_load"].get<double>();
  EXPECT_NEAR(f1 + f2, W + 200 * g, 1e-6);
  EXPECT_NEAR(f1 / (W * 1.35 / 2.5 + 100 * g), 1.0, 1e-4);
  EXPECT_NEAR(f2 / (W * 1.15 / 2.5 + 100 * g), 1.0, 1e-4);
  EXPECT_EQ(j["ride"]["corners"]["zr1"]["strut"], "strut1");
  fs::remove_all(o.out_dir);
}

TEST(RoadScenario, ForwardModelSamplesUnderTheContactPoints) {
  // The trailing arm rolling at 10 m/s: the bump's top (5.5 m) reaches the front contact point
  // near 0.55 s (the speed varies by under 1 % over the bump) and the rear one a wheelbase
  // later, the wheelbase the distance between the contact points.
  const Scenario sc =
      load_scenario(fs::path(VSIM_SOURCE_DIR) / "scenarios/files/trailing_arm_speed_bump.yaml");
  RunOptions o;
  o.out_dir = fs::temp_directory_path() / "vsim_road_forward";
  o.quiet = true;
  const RunResult r = run_scenario(sc, o);
  nlohmann::json j;
  std::ifstream(r.summary) >> j;
  const double base = j["road"]["wheels"]["zr2"]["distance_behind_front"].get<double>();
  EXPECT_GT(base, 2.0);
  EXPECT_NEAR(peak_time(r.timeseries, "zr1"), 0.55, 0.01);
  EXPECT_NEAR(peak_time(r.timeseries, "zr2"), (5.5 + base) / 10, 0.01);
  EXPECT_THAT(j["road"]["sampled"].get<std::string>(), HasSubstr("body.t1"));
  fs::remove_all(o.out_dir);
}

}  // namespace
}  // namespace vsim::scenarios
