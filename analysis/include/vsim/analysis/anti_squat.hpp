// Anti-squat and anti-dive geometry of the trailing-arm half car (thesis Ch. 3.2-3.5, App. B;
// spec analysis.md §3). Ground-referenced quantities: x1, x2 are the heights of the arm pivots
// A and B above the ground, y1 the horizontal distance from A forward to the front contact
// point P1, y2 the distance from the rear contact point P2 forward to B.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vsim::analysis {

struct TrailingArmData {
  double ms = 0, m1 = 0, m2 = 0;  ///< sprung and wheel masses (kg)
  double I1 = 0, I2 = 0;          ///< wheel spin inertias (kg m^2)
  double r1 = 0, r2 = 0;          ///< wheel radii (m)
  double h = 0, L = 0;            ///< CG height above ground, wheelbase (m)
  /// Throws std::invalid_argument naming a non-physical value.
  void check() const;
  /// Mx = m1 + m2 + ms (3.1) and My = (ms h + m1 r1 + m2 r2 + I1/r1 + I2/r2) / L (3.4).
  double Mx() const { return m1 + m2 + ms; }
  double My() const;
  /// The massless-wheel ("simplified", classical) data: m_i = I_i = 0.
  TrailingArmData massless() const;
};

/// Which equations: anti-squat (3.6)/(3.8) for driving torques and inboard brakes, anti-dive
/// with outboard brakes (3.10)/(3.11).
enum class Reaction { Body, Arm };

/// p (or q) from the torque ratio T1/T2 = rho (analysis.md §3.4): T_i = -a (p_i Mx r_i + I_i/r_i)
/// with p1 = p, p2 = 1 - p, so p = (rho (Mx r2 + I2/r2) - I1/r1) / (Mx (r1 + rho r2)).
double force_ratio_from_torque_ratio(const TrailingArmData& d, double rho);
/// The wheel torques (T1, T2) for a longitudinal acceleration a and force split p (same
/// relation; negative a is braking).
std::pair<double, double> wheel_torques(const TrailingArmData& d, double p, double a);

/// Residual of the front (3.6 or 3.10) and rear (3.8 or 3.11) conditions; zero for a perfect
/// geometry. `p` is the front share of the tractive (or braking) force.
double front_condition(const TrailingArmData& d, double p, Reaction r, double x1, double y1);
double rear_condition(const TrailingArmData& d, double p, Reaction r, double x2, double y2);

/// Given pivot heights, the horizontal distances (Ex. 3.2): the conditions are linear in y.
double front_distance(const TrailingArmData& d, double p, Reaction r, double x1);
double rear_distance(const TrailingArmData& d, double p, Reaction r, double x2);

/// Arm-length parametrisation (Ch. 3.5): x = l cos(phi) + r, y = l sin(phi), phi from the
/// downward vertical; alpha cos(phi) - beta sin(phi) + gamma0 = 0 solved for the root in
/// (0, pi). Throws std::runtime_error if there is none (the arm is too short).
double front_arm_angle(const TrailingArmData& d, double p, Reaction r, double l4);
double rear_arm_angle(const TrailingArmData& d, double p, Reaction r, double l5);

/// Combined design (analysis.md §3.3): (3.6) with (3.10) for A and (3.8) with (3.11) for B,
/// two linear equations in (x, y) per pivot. Throws std::runtime_error when singular (the
/// degenerate inboard case).
struct Pivot {
  double x = 0, y = 0;
};
Pivot combined_front(const TrailingArmData& d, double p, double q);
Pivot combined_rear(const TrailingArmData& d, double p, double q);

/// The trailing-arm model's parameter names (vehicles/models/trailing_arm.urdf), in one place:
/// the data of the equations above, the pivot positions, and what --verify overrides.
struct TrailingArmParameters {
  static constexpr const char* data[] = {"ms", "m1", "m2", "I1", "I2", "r1", "r2", "h"};
  static constexpr const char* front_contact_x = "C1_x";  ///< wheelbase L = C1_x - C2_x
  static constexpr const char* rear_contact_x = "C2_x";
  static constexpr const char* front_pivot_x = "A_x";
  static constexpr const char* front_pivot_z = "A_z";
  static constexpr const char* rear_pivot_x = "B_x";
  static constexpr const char* rear_pivot_z = "B_z";
  static constexpr const char* tyre_stiffness[] = {"kt1", "kt2"};
  static constexpr const char* outboard_brakes[] = {"outboard1", "outboard2"};
  static constexpr const char* torques[] = {"T1", "T2"};  ///< model inputs
  static constexpr const char* pitch = "phi3";            ///< model output
  static constexpr const char* forward_speed_coordinate = "body.t1";
};

/// TrailingArmData from a model's parameters (lookup by name; it throws for an unknown one).
TrailingArmData trailing_arm_data(const std::function<double(const std::string&)>& parameter);

/// A --verify run: the model with the pivots placed, rigid tyres (kt = 1e9, analysis.md §3.1),
/// constant wheel torques T1, T2 and an initial forward speed.
struct PitchRun {
  std::filesystem::path model;
  std::string parameter_set;
  std::vector<std::pair<std::string, std::string>> overrides;  ///< user's, then the pivots
  double T1 = 0, T2 = 0, initial_speed = 0, duration = 1.0;
  bool outboard = false;  ///< brake reactions on the arms
};

/// Simulates the run and returns max |pitch| (rad).
double verify_pitch(const PitchRun& run);

}  // namespace vsim::analysis
