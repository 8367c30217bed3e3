// MuJoCo (Debian libmujoco-dev) on the 7-DOF full car, RK4 at a fixed step: the external
// reference point of bench_vsim (issue 12's "vs MuJoCo RK4 1 ms"). The MJCF is built from the
// model's parameters: one sprung body with heave (slide), pitch (hinge +Y) and roll (hinge -X)
// joints, four unsprung masses on vertical slides, the struts as spatial tendons with stiffness
// and damping between the strut points, the tyres as slide-joint stiffness whose spring
// reference is the road height (qpos_spring, set every step), the Sharp actuators as a
// second-order filter integrated beside MuJoCo with the same RK4 step that moves each strut's
// rest length (tendon_lengthspring), and the pitch and roll moments as torques about the world
// axes (xfrc_applied), as the model's moments. Inputs are held over each step (zero-order hold).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "handcoded_full_car.hpp"  // Table, HandcodedInputs

namespace vsim::bench {

struct MujocoResult {
  bool built = false;  ///< false: bench_vsim was built without MuJoCo (the other fields empty)
  long steps = 0;
  std::vector<double> times;                          ///< 0, dt_out, ... <= t_end
  std::vector<std::array<double, 3>> zs_ztheta_zphi;  ///< at `times`
};

/// Runs from rest at t = 0 to t_end with fixed step h; records every dt_out (a multiple of h).
/// `scratch_dir`: where the MJCF file is written. Throws std::runtime_error on a MuJoCo error.
MujocoResult run_mujoco_full_car(const std::map<std::string, double>& params,
                                 const HandcodedInputs& in, double t_end, double dt_out, double h,
                                 const std::string& scratch_dir);

/// "MuJoCo 2.2.2" or "not built".
std::string mujoco_version();

}  // namespace vsim::bench
