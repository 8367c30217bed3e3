// The warp scenarios (scenarios/files/*_warp.yaml, issue 19): a diagonal road twist of
// amplitude a (zr1 = zr4 = a, zr2 = zr3 = -a, so (zr)warp = a). Ch. 7.3.3 designs the warp loop
// so that the closed-loop d.c. gain (zr)warp -> (zu)warp is 1: at rest the active car's wheels
// follow the twist and its body stays level. The passive linear full car's wheels follow
// kt / (ks + kt) of it (the warp quarter car of spec models.md M5: ks = 2 (kf + kr),
// kt = 2 (ktf + ktr)), its body level too (equal front and rear roll stiffness).
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "vsim/scenarios/scenario.hpp"

namespace {

using namespace vsim;

// (zu)warp = (tr rho_f - tf rho_r) / (tf + tr), rho_f = (zu1 - zu2) / 2, rho_r = (zu3 - zu4) / 2
// (thesis 7.10, 7.14), from the corners' final values; tf = tr.
double zu_warp(const std::map<std::string, scenarios::SignalSummary>& s) {
  const double rho_f = (s.at("zu1").final - s.at("zu2").final) / 2;
  const double rho_r = (s.at("zu3").final - s.at("zu4").final) / 2;
  return (rho_f - rho_r) / 2;
}

std::map<std::string, scenarios::SignalSummary> run(const std::string& file, bool passive) {
  auto sc = scenarios::load_scenario(std::string(VSIM_SOURCE_DIR) + "/scenarios/files/" + file);
  if (passive) sc.controller.clear();  // the compare run: controller none
  scenarios::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() /
              ("vsim_warp_" + std::to_string(::getpid()) + "_" + sc.name);
  o.quiet = true;
  const auto r = scenarios::run_scenario(sc, o);
  std::filesystem::remove_all(o.out_dir);
  std::map<std::string, scenarios::SignalSummary> out;
  for (const auto& s : r.signals) out[s.name] = s;
  return out;
}

TEST(Warp, FullCarActiveWarpDcGainIsOneAndTheBodyStaysLevel) {
  const double a = 0.03, t = 0.75;
  const auto s = run("full_car_warp.yaml", false);
  EXPECT_NEAR(zu_warp(s) / a, 1.0, 1e-4);  // Ch. 7.3.3: T(0) = 1
  // The axles twist with the road: front minus rear axle roll, 2 a / t.
  const double warp = (s.at("zu1").final - s.at("zu2").final) / (2 * t) -
                      (s.at("zu3").final - s.at("zu4").final) / (2 * t);
  EXPECT_NEAR(warp, 2 * a / t, 1e-4 * 2 * a / t);
  for (const char* body : {"zphi", "ztheta", "zs"}) {
    EXPECT_LT(std::max(std::fabs(s.at(body).min), std::fabs(s.at(body).max)), 1e-6)
        << body;  // level all along
  }
  // Wheels on the road: every corner's tyre force back to zero (no diagonal load change).
  for (const char* f : {"Fr1", "Fr2", "Fr3", "Fr4"}) EXPECT_LT(std::fabs(s.at(f).final), 1.0) << f;
  // The struts take the twist: D = -zu at each corner with the body level.
  EXPECT_NEAR(s.at("D1").final, -a, 1e-4 * a);
  EXPECT_NEAR(s.at("D2").final, a, 1e-4 * a);
}

TEST(Warp, FullCarPassiveWheelsFollowKtOverKsPlusKt) {
  const double a = 0.03, ks = 2 * (20e3 + 20e3), kt = 2 * (250e3 + 250e3);
  const auto s = run("full_car_warp.yaml", true);
  EXPECT_NEAR(zu_warp(s) / a, kt / (ks + kt), 1e-4);
  EXPECT_LT(std::max(std::fabs(s.at("zphi").min), std::fabs(s.at("zphi").max)), 1e-6);
  // One diagonal unloads: Fr1 = kt (zr1 - zu1) = ktf a ks / (ks + kt) per corner.
  EXPECT_NEAR(s.at("Fr1").final, 250e3 * a * (1 - kt / (ks + kt)), 1e-3 * 250e3 * a);
}

}  // namespace
