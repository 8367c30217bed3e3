// Stroke and rate limits of the Sharp actuator (core::Strut): smooth saturations that leave
// small signals linear.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

using namespace vsim;

namespace {

vehicles::Vehicle quarter_car(const std::string& limits) {
  std::ifstream in(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/quarter_car.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const std::string key = "delta=\"${delta}\"";
  t.replace(t.find(key), key.size(), key + " " + limits);
  return vehicles::load_vehicle_from_string(t, "qc.urdf");
}

// Actuator extension e and its rate over time after a command step of `u` at t = 0.
std::vector<std::pair<double, double>> extension(const vehicles::Vehicle& v, double u) {
  const auto& m = *v.model;
  core::InputSchedule s(m.inputs.size());
  s.set(static_cast<std::size_t>(m.find_input("u")), core::PiecewiseLinear({{0, 0}, {0, u}}));
  core::SolverOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-12;
  core::Simulator sim(m, s, o);
  sim.initialize(0, Eigen::VectorXd::Zero(m.ny()));
  std::vector<std::pair<double, double>> r;
  const int xo = 2 * m.nv();  // the strut's states come first
  for (int k = 1; k <= 200; ++k) {
    sim.advance_to(0.005 * k);
    r.emplace_back(sim.y()[xo], sim.y()[xo + 1]);
  }
  return r;
}

}  // namespace

TEST(ActuatorLimits, SmallSignalsUnchanged) {
  const auto free = extension(quarter_car(""), 1e-4);
  const auto lim = extension(quarter_car("stroke=\"0.05\" rate_limit=\"0.5\""), 1e-4);
  for (std::size_t k = 0; k < free.size(); ++k)
    EXPECT_NEAR(lim[k].first, free[k].first, 1e-3 * 1e-4) << k;
}

TEST(ActuatorLimits, StrokeLimitsTheSteadyExtension) {
  // e -> S tanh(u/S) at rest: 0.02 tanh(2.5) for u = 0.05, S = 0.02.
  const auto r = extension(quarter_car("stroke=\"0.02\""), 0.05);
  EXPECT_NEAR(r.back().first, 0.02 * std::tanh(2.5), 1e-7);
}

TEST(ActuatorLimits, RateLimitBoundsTheRate) {
  // Unlimited, a 2 cm step reaches e' ~ 0.02 wn / e ~ 0.6 m/s; limited to 0.1 m/s it ramps.
  const auto free = extension(quarter_car(""), 0.02);
  const auto lim = extension(quarter_car("rate_limit=\"0.1\""), 0.02);
  double max_free = 0, max_lim = 0;
  for (std::size_t k = 0; k < free.size(); ++k) {
    max_free = std::max(max_free, std::fabs(free[k].second));
    max_lim = std::max(max_lim, std::fabs(lim[k].second));
  }
  EXPECT_GT(max_free, 0.5);
  EXPECT_LE(max_lim, 0.1 * (1 + 1e-9));
  EXPECT_GT(max_lim, 0.09);
  EXPECT_NEAR(lim.back().first, 0.02, 1e-6);  // the same end point, later
}

TEST(ActuatorLimits, BadLimitIsALoadError) {
  EXPECT_THROW(quarter_car("stroke=\"-1\""), vehicles::LoadError);
}
