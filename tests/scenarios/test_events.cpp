// Events in scenarios (`when:`, docs/file-formats.md#events): IDA stops at the trigger with a
// root function, the actions change the inputs, the controller or end the run, and IDA
// restarts there. The trigger times are checked against closed forms (free fall, a spring-mass
// oscillation) to the solver's tolerance; chattering and unknown names are clear errors.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "vsim/scenarios/scenario.hpp"

namespace {

using namespace vsim;
namespace fs = std::filesystem;

const std::string kData = std::string(VSIM_SOURCE_DIR) + "/tests/scenarios/data";
constexpr double g = 9.81;

struct Run {
  scenarios::RunResult result;
  std::map<std::string, scenarios::SignalSummary> s;
  std::string csv;  // timeseries.csv
};

Run run_text(const std::string& yaml, const std::string& base = kData) {
  const auto sc = scenarios::load_scenario_from_string(yaml, "events.yaml", base);
  scenarios::RunOptions o;
  o.out_dir =
      fs::temp_directory_path() / ("vsim_events_" + std::to_string(::getpid()) + "_" + sc.name);
  o.quiet = true;
  Run r;
  r.result = scenarios::run_scenario(sc, o);
  for (const auto& x : r.result.signals) r.s[x.name] = x;
  std::ifstream in(o.out_dir / "timeseries.csv");
  r.csv.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove_all(o.out_dir);
  return r;
}

std::string error_of(const std::string& yaml, const std::string& base = kData) {
  try {
    run_text(yaml, base);
  } catch (const scenarios::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kDrop = R"(name: drop
model: events_drop.urdf
duration: 1
output: {dt: 0.01, signals: [z, z_dot, Fs]}
solver: {rtol: 1.0e-10, atol: 1.0e-12}
)";

TEST(Events, FreeFallCrossesAHeightAtTheClosedFormTime) {
  // z = -g t^2 / 2 reaches -1 m at sqrt(2 / g); then a force m g holds the speed g t*.
  const auto r = run_text(std::string(kDrop) + R"(when:
  - {signal: z, below: -1, start: {Fs: 19.62}}
)");
  ASSERT_EQ(r.result.events.size(), 1u);
  const double t_star = std::sqrt(2.0 / g), v_star = g * t_star;
  // Solver tolerance in time: the position error rtol |z| + atol over the speed there.
  const double tol = 10 * (1e-10 * 1.0 + 1e-12) / v_star;
  EXPECT_NEAR(r.result.events[0].time, t_star, tol);
  EXPECT_NEAR(r.s.at("z_dot").final, -v_star, 1e-7);  // held from the event on
  EXPECT_NEAR(r.s.at("z").final, -1.0 - v_star * (1.0 - t_star), 1e-7);
  EXPECT_EQ(r.result.events[0].what, "z below -1: start Fs");
}

TEST(Events, ConstantAccelerationReachesASpeedAndEndsTheRun) {
  // Fs = m g / 2 up: a = -g / 2, so z_dot = -3 at t = 6 / g; the run ends there.
  const auto r = run_text(std::string(kDrop) + R"(inputs: {Fs: 9.81}
when:
  - {signal: z_dot, crosses: -3, end: true}
)");
  ASSERT_EQ(r.result.events.size(), 1u);
  const double t_star = 6.0 / g;
  EXPECT_NEAR(r.result.events[0].time, t_star, 10 * (1e-10 * 3 + 1e-12) / (g / 2));
  EXPECT_NEAR(r.result.end_time, r.result.events[0].time, 1e-15);
  EXPECT_NEAR(r.s.at("z_dot").final, -3.0, 1e-8);  // the last row is at the event
  EXPECT_EQ(r.result.rows, static_cast<long>(std::floor(t_star / 0.01)) + 2);
}

TEST(Events, SpringMassCrossingMatchesTheCosine) {
  // k = 200 N/m, m = 2 kg, no gravity, from z = 0.1 at rest: z = 0.1 cos(10 t) falls through
  // 0.05 at (pi / 3) / 10 and rises through it again at (5 pi / 3) / 10 (repeat: both below
  // crossings: 0.1047, then 0.7330; the rising crossing in between is not a 'below').
  const auto r = run_text(R"(name: spring
model: events_drop.urdf
parameters: {g: 0, k: 200}
duration: 1
initial: {positions: {z: 0.1}}
output: {dt: 0.01, signals: [z, z_dot]}
solver: {rtol: 1.0e-10, atol: 1.0e-12}
when:
  - {signal: z, below: 0.05, repeat: true, replace: {Fs: 0}}
  - {signal: z, above: 0.05, after: 0.2, replace: {Fs: 0}}
)");
  ASSERT_EQ(r.result.events.size(), 3u);
  const double w = 10.0, v = 0.1 * w * std::sin(M_PI / 3);  // speed at the crossings
  // The solver's tolerance in time, with room for the global (phase) error of the 1.2
  // periods integrated: 100 (rtol |z| + atol) / |z_dot|.
  const double tol = 100 * (1e-10 * 0.1 + 1e-12) / v;
  EXPECT_EQ(r.result.events[0].index, 0);
  EXPECT_NEAR(r.result.events[0].time, M_PI / 3 / w, tol);
  EXPECT_EQ(r.result.events[1].index, 1);  // armed at 0.2 s, while z < 0.05: rises at 5 pi / 3
  EXPECT_NEAR(r.result.events[1].time, 5 * M_PI / 3 / w, tol);
  EXPECT_EQ(r.result.events[2].index, 0);  // the next fall: 7 pi / 3
  EXPECT_NEAR(r.result.events[2].time, 7 * M_PI / 3 / w, tol);
}

TEST(Events, TimeTriggerAndAConditionThatHoldsWhenArmed) {
  // after: 0.25 alone fires at 0.25 s; a 'below' that already holds when it is armed (z < 0 at
  // 0.5 s) fires there.
  const auto r = run_text(std::string(kDrop) + R"(when:
  - {after: 0.25, replace: {Fs: {table: [[0, 0], [0.25, 0], [0.25, 19.62]]}}}
  - {signal: z, below: 0, after: 0.5, stop: Fs}
)");
  ASSERT_EQ(r.result.events.size(), 2u);
  EXPECT_NEAR(r.result.events[0].time, 0.25, 1e-12);
  EXPECT_NEAR(r.result.events[1].time, 0.5, 1e-12);
  // Free fall to 0.25 s, constant speed to 0.5 s, free fall again.
  const double v1 = g * 0.25, z1 = -g * 0.25 * 0.25 / 2, z2 = z1 - v1 * 0.25;
  EXPECT_NEAR(r.s.at("z").final, z2 - v1 * 0.5 - g * 0.25 / 2, 1e-7);
  EXPECT_NEAR(r.s.at("Fs").final, 0.0, 0.0);
}

TEST(Events, ChatteringStopsWithAnError) {
  // Two repeating triggers on an input with the same threshold, each moving it back across the
  // other's: they would re-trigger at once for ever.
  const std::string e = error_of(std::string(kDrop) + R"(when:
  - {signal: Fs, below: 0.5, repeat: true, replace: {Fs: 1}}
  - {signal: Fs, above: 0.5, repeat: true, replace: {Fs: 0}}
)");
  EXPECT_NE(e.find("events.yaml:7: key 'when[0]': the event chatters: it fired 100 times"),
            std::string::npos)
      << e;
}

TEST(Events, AnEventThatReTriggersAtOnceFiresOnceWithoutRepeat) {
  // Without repeat the same pair fires once each and the run goes on.
  const auto r = run_text(std::string(kDrop) + R"(when:
  - {signal: Fs, below: 0.5, replace: {Fs: 1}}
  - {signal: Fs, above: 0.5, replace: {Fs: 0}}
)");
  ASSERT_EQ(r.result.events.size(), 2u);
  EXPECT_EQ(r.result.events[1].time, 0.0);
  EXPECT_NEAR(r.s.at("z").final, -g / 2, 1e-7);
}

TEST(Events, UnknownNamesAreErrorsWithFileLineAndASuggestion) {
  EXPECT_EQ(error_of(std::string(kDrop) + "when:\n  - {signal: z_dto, above: 1, end: true}\n"),
            "events.yaml:7: key 'when[0].signal': 'z_dto' is not a signal of model "
            "'events_drop'; did you mean 'z_dot'? (outputs: z, z_dot, z_ddot, Fs, zr)");
  EXPECT_EQ(error_of(std::string(kDrop) + "when:\n  - {after: 0.5, stop: [Fz]}\n"),
            "events.yaml:7: key 'when[0].stop': model 'events_drop' has no input 'Fz'; did you "
            "mean 'Fs'?; its inputs are: Fs, zr");
  const std::string parse =
      error_of(std::string(kDrop) + "when:\n  - {signal: z, above: 1, below: 2, end: true}\n");
  EXPECT_NE(parse.find("events.yaml:7"), std::string::npos) << parse;
  EXPECT_NE(parse.find("expected one of above, below, crosses, not several"), std::string::npos)
      << parse;
  const std::string no_action = error_of(std::string(kDrop) + "when:\n  - {after: 0.5}\n");
  EXPECT_NE(no_action.find("expected an action: stop, start, replace, end or controller"),
            std::string::npos)
      << no_action;
  const std::string bad_key =
      error_of(std::string(kDrop) + "when:\n  - {signal: z, abvoe: 1, end: true}\n");
  EXPECT_NE(bad_key.find("events.yaml:7"), std::string::npos) << bad_key;
  EXPECT_NE(bad_key.find("abvoe"), std::string::npos) << bad_key;
}

TEST(Events, ControllerOffCommandsZeroFromTheTrigger) {
  // The Ex. 6.1 half-car controller switched off at 0.5 s, during a load step: its commands
  // (the recorded u1, u2) are zero from there on.
  const auto r = run_text(R"(name: ctrl
model: ../../vehicles/models/half_car.urdf
controller: ../../controllers/thesis/half_car.yaml
duration: 0.8
inputs: {Fs: {step: {time: 0.1, value: 1000}}}
output: {dt: 0.01, signals: [zs, u1, u2]}
when:
  - {after: 0.5, controller: off}
)",
                          std::string(VSIM_SOURCE_DIR) + "/scenarios/files");
  ASSERT_EQ(r.result.events.size(), 1u);
  EXPECT_EQ(r.result.events[0].what, "after 0.5 s: controller off");
  EXPECT_GT(r.s.at("u1").max - r.s.at("u1").min, 1e-6);  // active before
  EXPECT_EQ(r.s.at("u1").final, 0.0);
  EXPECT_EQ(r.s.at("u2").final, 0.0);
}

}  // namespace
