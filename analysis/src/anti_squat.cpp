#include "vsim/analysis/anti_squat.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <unistd.h>

#include "vsim/scenarios/scenario.hpp"

namespace vsim::analysis {

void TrailingArmData::check() const {
  auto positive = [](double v, const char* n) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(n) + " must be positive, got " + std::to_string(v));
  };
  auto nonneg = [](double v, const char* n) {
    if (!(v >= 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(n) + " must be >= 0, got " + std::to_string(v));
  };
  positive(ms, "ms");
  nonneg(m1, "m1");
  nonneg(m2, "m2");
  nonneg(I1, "I1");
  nonneg(I2, "I2");
  positive(r1, "r1");
  positive(r2, "r2");
  positive(h, "h");
  positive(L, "L (wheelbase)");
}

double TrailingArmData::My() const {
  return (ms * h + m1 * r1 + m2 * r2 + I1 / r1 + I2 / r2) / L;
}

TrailingArmData TrailingArmData::massless() const {
  TrailingArmData d = *this;
  d.m1 = d.m2 = d.I1 = d.I2 = 0;
  return d;
}

double force_ratio_from_torque_ratio(const TrailingArmData& d, double rho) {
  return (rho * (d.Mx() * d.r2 + d.I2 / d.r2) - d.I1 / d.r1) / (d.Mx() * (d.r1 + rho * d.r2));
}

std::pair<double, double> wheel_torques(const TrailingArmData& d, double p, double a) {
  return {-a * (p * d.Mx() * d.r1 + d.I1 / d.r1), -a * ((1 - p) * d.Mx() * d.r2 + d.I2 / d.r2)};
}

// (3.6): p Mx (x1 - r1) - My y1 - m1 (x1 - r1) = 0; (3.10): q Mx x1 - My y1 - m1 (x1 - r1) + I1/r1
// = 0.
double front_condition(const TrailingArmData& d, double p, Reaction r, double x1, double y1) {
  const double base = -d.My() * y1 - d.m1 * (x1 - d.r1);
  return r == Reaction::Body ? p * d.Mx() * (x1 - d.r1) + base
                             : p * d.Mx() * x1 + base + d.I1 / d.r1;
}

// (3.8): (1-p) Mx (x2 - r2) - My y2 - m2 (x2 - r2) = 0; (3.11): (1-q) Mx x2 - My y2 - m2 (x2 - r2)
// + I2/r2 = 0.
double rear_condition(const TrailingArmData& d, double p, Reaction r, double x2, double y2) {
  const double base = -d.My() * y2 - d.m2 * (x2 - d.r2);
  return r == Reaction::Body ? (1 - p) * d.Mx() * (x2 - d.r2) + base
                             : (1 - p) * d.Mx() * x2 + base + d.I2 / d.r2;
}

double front_distance(const TrailingArmData& d, double p, Reaction r, double x1) {
  return front_condition(d, p, r, x1, 0.0) / d.My();
}

double rear_distance(const TrailingArmData& d, double p, Reaction r, double x2) {
  return rear_condition(d, p, r, x2, 0.0) / d.My();
}

namespace {

// alpha cos(phi) - beta sin(phi) + gamma0 = 0, the root in (0, pi).
double solve_angle(double alpha, double beta, double gamma0, const char* arm) {
  const double R = std::hypot(alpha, beta);
  if (R == 0 || std::abs(gamma0) > R)
    throw std::runtime_error(
        std::string(arm) + " arm: no angle satisfies the condition (|gamma0| = " +
        std::to_string(std::abs(gamma0)) + " > " + std::to_string(R) + "); the arm is too short");
  // R cos(phi + delta) = -gamma0 with delta = atan2(beta, alpha).
  const double delta = std::atan2(beta, alpha), c = std::acos(-gamma0 / R);
  for (double phi0 : {c - delta, -c - delta}) {
    for (int k = -2; k <= 2; ++k) {
      const double phi = phi0 + 2 * std::numbers::pi * k;
      if (phi > 0 && phi < std::numbers::pi) return phi;
    }
  }
  throw std::runtime_error(
      std::string(arm) +
      " arm: no root with 0 < phi < pi (the pivot would not lie between the wheel and the CG)");
}

}  // namespace

double front_arm_angle(const TrailingArmData& d, double p, Reaction r, double l4) {
  if (!(l4 > 0)) throw std::invalid_argument("front arm length must be positive");
  // x1 = l4 cos + r1, y1 = l4 sin: condition = a cos - b sin + g0 with
  const double g0 = front_condition(d, p, r, d.r1, 0.0);
  const double a = front_condition(d, p, r, d.r1 + l4, 0.0) - g0,
               b = -(front_condition(d, p, r, d.r1, l4) - g0);
  return solve_angle(a, b, g0, "front");
}

double rear_arm_angle(const TrailingArmData& d, double p, Reaction r, double l5) {
  if (!(l5 > 0)) throw std::invalid_argument("rear arm length must be positive");
  const double g0 = rear_condition(d, p, r, d.r2, 0.0);
  const double a = rear_condition(d, p, r, d.r2 + l5, 0.0) - g0,
               b = -(rear_condition(d, p, r, d.r2, l5) - g0);
  return solve_angle(a, b, g0, "rear");
}

namespace {

template <class F>
Pivot combined(F cond, double p, double q, const char* which) {
  // Both conditions are affine in (x, y): c(x, y) = c0 + cx x + cy y.
  auto coeffs = [&](Reaction r, double share) {
    const double c0 = cond(share, r, 0.0, 0.0);
    return std::array<double, 3>{c0, cond(share, r, 1.0, 0.0) - c0, cond(share, r, 0.0, 1.0) - c0};
  };
  const auto s = coeffs(Reaction::Body, p), o = coeffs(Reaction::Arm, q);
  const double det = s[1] * o[2] - s[2] * o[1];
  if (std::abs(det) < 1e-12 * (std::abs(s[1] * o[2]) + std::abs(s[2] * o[1])))
    throw std::runtime_error(
        std::string(which) +
        " pivot: the anti-squat and anti-dive conditions are parallel (no combined geometry)");
  return {(-s[0] * o[2] + s[2] * o[0]) / det, (-s[1] * o[0] + s[0] * o[1]) / det};
}

}  // namespace

Pivot combined_front(const TrailingArmData& d, double p, double q) {
  return combined([&](double share, Reaction r, double x,
                      double y) { return front_condition(d, share, r, x, y); },
                  p, q, "front");
}

Pivot combined_rear(const TrailingArmData& d, double p, double q) {
  return combined([&](double share, Reaction r, double x,
                      double y) { return rear_condition(d, share, r, x, y); },
                  p, q, "rear");
}

TrailingArmData trailing_arm_data(const std::function<double(const std::string&)>& parameter) {
  using P = TrailingArmParameters;
  return {parameter(P::data[0]), parameter(P::data[1]), parameter(P::data[2]),
          parameter(P::data[3]), parameter(P::data[4]), parameter(P::data[5]),
          parameter(P::data[6]), parameter(P::data[7]),
          parameter(P::front_contact_x) - parameter(P::rear_contact_x)};
}

double verify_pitch(const PitchRun& run) {
  using P = TrailingArmParameters;
  scenarios::Scenario s;
  s.file = "geometry --verify";
  s.name = s.label = "geometry_verify";
  s.model = std::filesystem::absolute(run.model);
  s.duration = run.duration;
  s.output_dt = 0.01;
  s.signals = {P::pitch, "v_forward"};
  s.initial_velocities[P::forward_speed_coordinate] = run.initial_speed;
  for (int i = 0; i < 2; ++i)
    s.inputs.push_back({P::torques[i], "constant", core::PiecewiseLinear(i == 0 ? run.T1 : run.T2)});
  s.solver.rtol = 1e-9;
  s.solver.atol = 1e-11;
  scenarios::RunOptions ro;
  ro.out_dir = std::filesystem::temp_directory_path() /
               ("vsim_geometry_" + std::to_string(::getpid()));
  ro.parameter_set = run.parameter_set;
  ro.quiet = true;
  for (const auto& [name, value] : run.overrides) ro.overrides.push_back({name, value});
  for (const char* k : P::tyre_stiffness) ro.overrides.push_back({k, "1e9"});
  for (const char* b : P::outboard_brakes) ro.overrides.push_back({b, run.outboard ? "1" : "0"});
  const scenarios::RunResult r = scenarios::run_scenario(s, ro);
  std::filesystem::remove_all(ro.out_dir);
  for (const auto& sig : r.signals)
    if (sig.name == P::pitch) return std::max(std::abs(sig.min), std::abs(sig.max));
  throw std::runtime_error("geometry --verify: the run reported no " + std::string(P::pitch));
}

}  // namespace vsim::analysis
