// The shipped acceleration and braking scenarios (scenarios/files/*fig*.yaml): each runs, ends
// at rest, and pitches with the sign and size scenarios.md describes, checked against hand
// estimates (docs/tyres.md, "Shipped acceleration and braking runs").
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <map>
#include <string>

#include "vsim/scenarios/scenario.hpp"

namespace {

using namespace vsim;

std::map<std::string, scenarios::SignalSummary> run(const std::string& file,
                                                    const std::string& params = "") {
  const auto sc =
      scenarios::load_scenario(std::string(VSIM_SOURCE_DIR) + "/scenarios/files/" + file);
  scenarios::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() /
              ("vsim_tyre_scenario_" + std::to_string(::getpid()) + "_" + sc.name);
  o.quiet = true;
  o.parameter_set = params;
  const auto r = scenarios::run_scenario(sc, o);
  std::filesystem::remove_all(o.out_dir);
  std::map<std::string, scenarios::SignalSummary> out;
  for (const auto& s : r.signals) out[s.name] = s;
  return out;
}

struct FullRun {
  std::vector<scenarios::EventRecord> events;
  std::map<std::string, scenarios::SignalSummary> s;
};

FullRun run_full(const std::string& file) {
  const auto sc =
      scenarios::load_scenario(std::string(VSIM_SOURCE_DIR) + "/scenarios/files/" + file);
  scenarios::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() /
              ("vsim_tyre_scenario_" + std::to_string(::getpid()) + "_" + sc.name);
  o.quiet = true;
  const auto r = scenarios::run_scenario(sc, o);
  std::filesystem::remove_all(o.out_dir);
  FullRun out{r.events, {}};
  for (const auto& s : r.signals) out.s[s.name] = s;
  return out;
}

TEST(ShippedScenarios, FullCarFig77SquatsThenDivesAndStops) {
  const auto s = run("full_car_fig7_7.yaml");
  // Load transfer by hand: pitch = F h / K, K = 2 (kf ks/(kf + kt))(Lf^2 + Lr^2) = 116.5 kN m/rad,
  // F = 2 x 3.29 kN (drive, saturating front slip), 2 x 2.74 + 2 x 1.81 kN (braking), h = 1 m.
  EXPECT_NEAR(s.at("ztheta").min, -6582.0 / 116481.0, 0.01);  // nose up (squat)
  EXPECT_NEAR(s.at("ztheta").max, 9112.0 / 116481.0, 0.01);   // nose down (dive)
  EXPECT_GT(s.at("ztheta").t_max, 9.0);
  EXPECT_LT(std::fabs(s.at("v_forward").final), 1e-3);  // stopped
  // Brakes released at rest (when:): no roll-back (it was -0.22 m/s passive, -0.14 active);
  // what is left is the body rocking on its springs as the dive unwinds (-0.028, -0.016).
  EXPECT_GT(s.at("v_forward").min, -0.03);
  // Speed at 6 s: 2 x 1000 N m / 0.3 m over 1600 + 200 kg + 4 I/r^2, 5 s at full torque plus
  // the 1 s ramp (half), less the slip: about 19.9 m/s.
  EXPECT_NEAR(s.at("v_forward").max, 2000.0 / 0.3 / (1800.0 + 4.0 / 0.09) * 5.5, 0.3);
}

TEST(ShippedScenarios, FullCarFig77ActiveStiffensPitchByTheControllersDcGain) {
  // The same run with the Ch. 7 controller (controllers/thesis/full_car.yaml). In the steady
  // phases the accelerations are zero, so the U2 rows pass D alone and u = Kc(0) D: the strut
  // becomes a spring of k (1 - Kc(0)) (controllers.md section 1.3), Kc(0) = b0/a0 of (6.11)'s C
  // code. Same load transfer as the passive estimate, with that strut in series with the tyre.
  const auto s = run("full_car_fig7_7_active.yaml");
  const double kc0 = -7.3904e6 / 1.8891e5;
  const double ka = 20000.0 * (1.0 - kc0), kt = 250000.0;
  const double K = 2.0 * (ka * kt / (ka + kt)) * (1.15 * 1.15 + 1.35 * 1.35);
  EXPECT_NEAR(s.at("ztheta").min, -6582.0 / K, 0.05 * 6582.0 / K);  // squat, ~1/11 of passive
  EXPECT_NEAR(s.at("ztheta").max, 9112.0 / K, 0.05 * 9112.0 / K);   // dive
  EXPECT_LT(std::fabs(s.at("v_forward").final), 1e-3);               // stopped
  // Brakes released at rest (when:): no roll-back (it was -0.22 m/s passive, -0.14 active);
  // what is left is the body rocking on its springs as the dive unwinds (-0.028, -0.016).
  EXPECT_GT(s.at("v_forward").min, -0.03);
}

TEST(ShippedScenarios, TrailingArmFig35EachDesignIsPerfectInItsPhase) {
  // Rigid wheels. The anti-dive design (main run) pitches only while driving, the anti-squat
  // design (compare run, --params) only while braking.
  const auto dive = run("trailing_arm_fig3_5.yaml");
  EXPECT_GT(dive.at("phi3").max, 0.01);
  EXPECT_LT(dive.at("phi3").t_max, 3.0);  // its largest pitch is in the driving phase
  const auto squat = run("trailing_arm_fig3_5.yaml", "fig3_5_anti_squat");
  EXPECT_GT(squat.at("phi3").t_max, 3.0);  // pitches only once braking
  EXPECT_LT(std::fabs(squat.at("v_forward").final), 1e-3);
  EXPECT_NEAR(squat.at("v_forward").max, 15.0 + 2.0 * 1800.0 / 0.15 / (1800.0 + 2.0 / 0.0225),
              0.01);
}

TEST(ShippedScenarios, TrailingArmRunsEndAtRestOnEveryTyre) {
  for (const char* f : {"trailing_arm_fig3_2.yaml", "trailing_arm_fig3_2_mf.yaml",
                        "trailing_arm_fig3_7.yaml", "trailing_arm_fig9_2.yaml",
                        "trailing_arm_fig9_2_rigid.yaml", "trailing_arm_fig9_2_mf.yaml"}) {
    const auto s = run(f);
    EXPECT_LT(std::fabs(s.at("v_forward").final), 2e-3) << f;
    EXPECT_GT(s.at("v_forward").max, 8.0) << f;
  }
  // Fig. 3.2 with virtual-road tyres: peak speed 3000 N m s / (0.15 m x 1888.9 kg) = 10.59 m/s;
  // nose up under the drive, nose down under the brakes.
  const auto s = run("trailing_arm_fig3_2.yaml");
  EXPECT_NEAR(s.at("v_forward").max, 3000.0 / 0.15 / (1800.0 + 2.0 / 0.0225), 0.02);
  EXPECT_GT(s.at("phi3").max, 0.01);
  EXPECT_LT(s.at("phi3").min, -0.01);
}

TEST(ShippedScenarios, EveryRunThatBrakesToRestReleasesItsBrakesThereAndDoesNotRollBack) {
  // (The E.1 full-car runs are checked in the tests above.)
  // The event {signal: v_forward, below: 0, after: T, stop: [brakes]} of each run: it fires
  // once, when the car stops, and the car stays where it stopped. Before the events the brakes'
  // stick compliance let the cars roll back (Fig. 3.2 -0.050 m/s, Fig. 9.2 -0.074 m/s). With
  // the brakes off, the body still rocks on its springs while the dive unwinds (the free
  // wheels let the sprung mass move fore and aft): v_forward dips to -0.004 .. -0.027 m/s
  // (-0.027: Magic Formula tyres) and comes back to rest.
  for (const char* f :
       {"trailing_arm_fig3_2.yaml", "trailing_arm_fig3_2_mf.yaml", "trailing_arm_fig3_2_no_arm.yaml",
        "trailing_arm_fig3_5.yaml", "trailing_arm_fig3_7.yaml", "trailing_arm_fig9_2.yaml",
        "trailing_arm_fig9_2_active.yaml", "trailing_arm_fig9_2_rigid.yaml",
        "trailing_arm_fig9_2_rigid_active.yaml", "trailing_arm_fig9_2_mf.yaml",
        "trailing_arm_fig9_2_mf_active.yaml"}) {
    const auto r = run_full(f);
    ASSERT_FALSE(r.events.empty()) << f;
    const auto& release = r.events.back();
    EXPECT_NE(release.what.find("v_forward below 0"), std::string::npos) << f;
    EXPECT_GT(r.s.at("v_forward").min, -0.03) << f;  // rocking only, no roll-back
    EXPECT_LT(std::fabs(r.s.at("v_forward").final), 1e-3) << f;
  }
}

TEST(ShippedScenarios, Fig37CutsTheDriveAt12MetresPerSecond) {
  // Rigid wheels, no slip: a = (1500 + 750) / 0.15 / 1888.9 kg = 7.941 m/s^2 from 1e-3 m/s, so
  // 12 m/s at 1.5110 s (the anti-dive geometry's small pitch changes the speed by < 1e-3);
  // the drive inputs are zero from there on.
  const auto r = run_full("trailing_arm_fig3_7.yaml");
  ASSERT_GE(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].what, "v_forward above 12: stop drive1, drive2");
  const double a = 2250.0 / 0.15 / (1800.0 + 2.0 / 0.0225);
  EXPECT_NEAR(r.events[0].time, (12.0 - 1e-3) / a, 2e-3);
  EXPECT_NEAR(r.s.at("v_forward").max, 12.0, 0.02);
}

TEST(NoArmModel, SteadyDrivePitchIsTheLoadTransferThroughTheStruts) {
  // M7.2 (vehicles/models/trailing_arm_no_arm.urdf) under a constant rear drive T = 20 N m:
  // a = T / (r (M + 2 I / r^2)); whole-car moments about the ground under the CG (no gravity):
  // (L / 2)(N1 - N2) + (ms h + 2 m r + 2 I / r) a = 0, N1 + N2 = 0; with no arms the normal-force
  // changes go through the struts, so the body pitches phi3 = -2 N1 (1/k + 1/kt) / L (nose up).
  // Small T: the strut tilt's share of the horizontal force (phi3 T / r vs N1) is 0.3 %.
  const auto sc = scenarios::load_scenario_from_string(R"(name: no_arm_steady
model: ../../vehicles/models/trailing_arm_no_arm.urdf
duration: 4
inputs: {drive2: 20}
output: {dt: 0.01, signals: [phi3, x_ddot, Fz1, Fz2, D1, D2]}
solver: {rtol: 1.0e-9, atol: 1.0e-11}
)",
                                                       "no_arm.yaml",
                                                       std::string(VSIM_SOURCE_DIR) +
                                                           "/scenarios/files");
  scenarios::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() /
              ("vsim_no_arm_" + std::to_string(::getpid()));
  o.quiet = true;
  const auto r = scenarios::run_scenario(sc, o);
  std::filesystem::remove_all(o.out_dir);
  std::map<std::string, scenarios::SignalSummary> s;
  for (const auto& x : r.signals) s[x.name] = x;
  const double ms = 1600, m = 100, I = 1, rr = 0.15, h = 0.5, L = 2.6, k = 40e3, kt = 500e3;
  const double a = 20.0 / (rr * (ms + 2 * m + 2 * I / (rr * rr)));
  const double N1 = -(ms * h + 2 * m * rr + 2 * I / rr) * a / L;
  EXPECT_NEAR(s.at("x_ddot").final, a, 1e-3 * a);
  EXPECT_NEAR(s.at("Fz1").final - s.at("Fz2").final, 2 * N1, 0.01 * std::fabs(2 * N1));
  EXPECT_NEAR(s.at("phi3").final, -2 * N1 * (1 / k + 1 / kt) / L, 0.01 * 2 * std::fabs(N1) *
                                                                   (1 / k + 1 / kt) / L);
  EXPECT_NEAR(std::fabs(s.at("D1").final), std::fabs(N1) / k, 0.01 * std::fabs(N1) / k);
}

}  // namespace
