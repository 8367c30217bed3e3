// double_wishbone_full_longitudinal.urdf: the thesis's double-wishbone full car (M9) with
// side-view pin inclination and longitudinal tyre forces. Checked by statics that hold for any
// stiffness and geometry of the roll plane (the linearised d.c. gains, i.e. the static
// deflections per newton):
//  - with the thesis geometry (pins along X) a corner is rigid in side view, so a longitudinal
//    force at a contact point reaches the body as the pitch moment h F (h = 0.35 m, the contact
//    point below the pitch axis): the same static deflections as Ttheta = -h F;
//  - the model has no forward coordinate, so the pitch moment of the longitudinal forces is
//    taken by the tyres as the load transfer h F / L; a wheel whose side-view path is tilted by
//    beta sees the generalized force F (-sin beta) + dFz cos beta along it, which vanishes for
//    front braking at tan(beta_f) = -h / L (100 % anti-dive) and for rear drive at
//    tan(beta_r) = h / L (100 % anti-squat): those struts do not move;
//  - at half those inclinations the struts move half as much: a pin rotation moves a point at
//    lateral offset r_y by cos(beta) r_y in the roll plane and the generalized force is
//    r_y cos(beta) (dFz - F tan(beta)), so the static deflection is proportional to
//    dFz - F tan(beta), i.e. to 1 - anti-dive (or 1 - anti-squat), exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "vsim/core/equilibrium.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

constexpr double kH = 0.35, kL = 3.0, kSpacing = 0.3;  // pitch axis height, wheelbase, run

struct Gains {
  Eigen::MatrixXd g;  // outputs D1..D4, ztheta x inputs
  std::vector<std::string> inputs;
  double at(int output, const std::string& input) const {
    for (std::size_t j = 0; j < inputs.size(); ++j)
      if (inputs[j] == input) return g(output, static_cast<Eigen::Index>(j));
    ADD_FAILURE() << input;
    return 0.0;
  }
};

// Static deflections per unit input: the d.c. gains of the linearisation at rest.
Gains dc_gains(double rise_f, double rise_r) {
  vehicles::LoadOptions lo;
  lo.overrides = {{"rise_f", std::to_string(rise_f)}, {"rise_r", std::to_string(rise_r)}};
  const auto veh = vehicles::load_vehicle(
      std::string(VSIM_SOURCE_DIR) + "/vehicles/models/double_wishbone_full_longitudinal.urdf", lo);
  const core::Model& m = *veh.model;
  Gains r;
  r.inputs = {"Fb1", "Fb2", "Fb3", "Fb4", "Fd3", "Fd4", "Ttheta"};
  std::vector<int> in, out;
  for (const auto& n : r.inputs) in.push_back(m.find_input(n));
  for (const char* n : {"D1", "D2", "D3", "D4", "ztheta"}) out.push_back(m.find_output(n));
  const auto op =
      core::nominal_point(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size())));
  r.g = lti::dc_gain(core::linearise(m, op, in, out));
  return r;
}

TEST(DoubleWishboneLongitudinal, PinsAlongXPassLongitudinalForcesAsThePitchMoment) {
  const Gains g = dc_gains(0.0, 0.0);
  for (int o = 0; o < 5; ++o) {
    const double moment = g.at(o, "Ttheta");
    ASSERT_GT(std::fabs(g.at(4, "Ttheta")), 0.0);
    for (const char* f : {"Fb1", "Fb2", "Fb3", "Fb4", "Fd3", "Fd4"})
      EXPECT_NEAR(g.at(o, f), -kH * moment, 1e-7 * std::fabs(kH * g.at(4, "Ttheta")) + 1e-12)
          << "output " << o << " input " << f;
  }
}

TEST(DoubleWishboneLongitudinal, FullAntiDiveAndAntiSquatLeaveThoseStrutsAtRest) {
  const double rise_ad = -kSpacing * kH / kL, rise_as = kSpacing * kH / kL;  // 100 %
  const Gains flat = dc_gains(0.0, 0.0), full = dc_gains(rise_ad, rise_as),
              half = dc_gains(rise_ad / 2, rise_as / 2);
  // Front braking on both front wheels, rear drive on both rear wheels.
  auto front_braking = [](const Gains& g, int o) { return g.at(o, "Fb1") + g.at(o, "Fb2"); };
  auto rear_drive = [](const Gains& g, int o) { return g.at(o, "Fd3") + g.at(o, "Fd4"); };
  for (int o : {0, 1}) {  // the front struts under front braking
    const double ref = front_braking(flat, o);
    ASSERT_GT(std::fabs(ref), 1e-9);
    EXPECT_LT(std::fabs(front_braking(full, o)), 1e-6 * std::fabs(ref)) << "D" << o + 1;
    EXPECT_NEAR(front_braking(half, o) / ref, 0.5, 1e-6) << "D" << o + 1;
  }
  for (int o : {2, 3}) {  // the rear struts under rear drive
    const double ref = rear_drive(flat, o);
    ASSERT_GT(std::fabs(ref), 1e-9);
    EXPECT_LT(std::fabs(rear_drive(full, o)), 1e-6 * std::fabs(ref)) << "D" << o + 1;
    EXPECT_NEAR(rear_drive(half, o) / ref, 0.5, 1e-6) << "D" << o + 1;
  }
  // The other axle still moves: the rear lifts under front braking whatever the front geometry.
  EXPECT_GT(std::fabs(front_braking(full, 2)), 0.5 * std::fabs(front_braking(flat, 2)));
}

}  // namespace
}  // namespace vsim
