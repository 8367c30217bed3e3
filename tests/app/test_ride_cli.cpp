// vsim ride (docs/ride.md) against the closed-form variances of the quarter car on a white
// road-velocity input, and the wheelbase delay's notches in the half car's pitch and heave.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "vsim/analysis/linear_problem.hpp"
#include "vsim/scenarios/ride_frequency.hpp"
#include "vsim/scenarios/road_input.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_ride(const std::string& args, const std::string& tag) {
  const fs::path out = fs::temp_directory_path() / ("vsim_ride_" + tag + ".json");
  fs::remove(out);
  const std::string cmd =
      std::string(VSIM_BINARY) + " ride " + args + " -o " + out.string() + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  nlohmann::json j;
  in >> j;
  return j;
}

// The quarter car (sprung ms, unsprung mu, spring k, damper c, tyre kt) on a road whose
// velocity is white with one-sided PSD G0 = (2 pi)^2 Gd(n0) n0^2 v (ISO 8608 with w = 2 and an
// unbounded band). With x = [zs - zu, zs', zu - zr, zu'] and w = zr', the covariance P solves
// A P + P A^T + (G0 / 2) B B^T = 0; solved symbolically (docs/ride.md):
//   E[zs''^2]   = q (c^2 kt + k^2 (ms + mu)) / (2 c ms^2),
//   E[D^2]      = q (ms + mu) / (2 c),
//   E[Fr^2]     = q (c^2 kt (ms + mu)^2 + k^2 (ms + mu)^3 - 2 k kt ms mu (ms + mu)
//                    + kt^2 ms^2 mu) / (2 c ms^2),
// with q = G0 / 2 (the familiar forms, e.g. Smith and Wang, Vehicle System Dynamics 42, 2004).
TEST(RideCli, QuarterCarMatchesTheClosedFormOnAWhiteVelocityRoad) {
  const std::string model = std::string(VSIM_SOURCE_DIR) + "/vehicles/models/quarter_car.urdf";
  const double v = 20.0, gd0 = 256e-6, n0 = 0.1;
  const auto j = run_ride(model +
                              " --road iso8608:C --speed 20 --n-min 0 --n-max inf "
                              "--outputs zs_ddot,D,Fr",
                          "closed_form");
  const double ms = 250, mu = 35, k = 12e3, c = 4e3, kt = 150e3;  // the model's defaults
  const double G0 = 4 * std::numbers::pi * std::numbers::pi * gd0 * n0 * n0 * v, q = G0 / 2;
  const double M = ms + mu;
  const double acc = q * (c * c * kt + k * k * M) / (2 * c * ms * ms);
  const double defl = q * M / (2 * c);
  const double fr =
      q *
      (c * c * kt * M * M + k * k * M * M * M - 2 * k * kt * ms * mu * M + kt * kt * ms * ms * mu) /
      (2 * c * ms * ms);
  const auto& o = j["outputs"];
  EXPECT_NEAR(std::pow(o["zs_ddot"]["rms"].get<double>(), 2) / acc, 1.0, 1e-6);
  EXPECT_NEAR(std::pow(o["D"]["rms"].get<double>(), 2) / defl, 1.0, 1e-6);
  EXPECT_NEAR(std::pow(o["Fr"]["rms"].get<double>(), 2) / fr, 1.0, 1e-6);
  EXPECT_TRUE(o["zs_ddot"].contains("rms_wk"));
  EXPECT_FALSE(o["D"].contains("rms_wk"));
  EXPECT_EQ(j["speed"], 20.0);
  EXPECT_EQ(j["road"]["iso8608"]["class"], "C");
}

TEST(RideCli, WheelbaseDelayPutsNotchesInPitchAndHeave) {
  // A half car symmetric front to rear: the rear wheel sees the front's road L / v later, so
  // pitch vanishes where e^{-jwL/v} = 1 (f = k v / L) and heave where it is -1
  // (f = (k + 1/2) v / L), exactly only with the exact delay.
  analysis::LinearProblemSpec spec;
  spec.model = std::string(VSIM_SOURCE_DIR) + "/vehicles/models/half_car.urdf";
  spec.sets = {{"l2", "1.15"}};
  spec.inputs = {"zr1", "zr2"};
  spec.outputs = {"zs", "zpsi"};
  const auto p = analysis::prepare_linear_problem(spec);
  const auto L = analysis::linearise(p);
  const auto wheels = scenarios::road_wheels(*p.vehicle.model, {}, "half_car", "half_car");
  ASSERT_EQ(wheels.size(), 2u);
  const double base = wheels[0].x - wheels[1].x;
  EXPECT_NEAR(base, 2.3, 1e-12);
  scenarios::Iso8608 road;
  const double v = 20.0;
  for (int k = 1; k <= 3; ++k) {
    const double f_pitch = k * v / base, f_heave = (k + 0.5) * v / base;
    const auto at_pitch_notch = scenarios::ride_psd(L, wheels, road, v, f_pitch);
    const auto at_heave_notch = scenarios::ride_psd(L, wheels, road, v, f_heave);
    const auto beside = scenarios::ride_psd(L, wheels, road, v, 0.5 * (f_pitch + f_heave));
    EXPECT_LT(at_pitch_notch[1], 1e-12 * beside[1]) << k;
    EXPECT_LT(at_heave_notch[0], 1e-12 * beside[0]) << k;
  }
}

}  // namespace
}  // namespace vsim
