// The worked example of docs/extending.md, run: a puck dropped onto the bump stop of
// bump_stop.hpp. Usage: extending_drop [MODEL] (default examples/extending/drop.urdf).
// Prints the contact time against its closed form and the height the puck bounces back to
// (the stop is conservative, so it climbs back to where it was dropped from).
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

#include "bump_stop.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

// doc: begin program
int run(const std::string& file) {
  vsim::vehicles::LoadOptions options;
  options.elements.push_back(bump_stop::element_kind());  // vsim:bump_stop in this program
  const vsim::vehicles::Vehicle vehicle = vsim::vehicles::load_vehicle(file, options);
  const vsim::core::Model& model = *vehicle.model;

  vsim::core::SolverOptions solver;
  solver.rtol = 1e-10;
  solver.atol = 1e-12;
  vsim::core::Simulator sim(model, vsim::core::InputSchedule(model.inputs.size()), solver);
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));  // at rest, 0.05 m above the stop

  // On the stop while z < -0.05 (the points are 0.15 m apart at z = 0, clearance 0.1 m).
  const int z = model.find_dof("z");
  const double gap = 0.05, dt = 2e-5;
  double on = NAN, off = NAN, apex = -INFINITY, z_prev = 0.0;
  for (double t = dt; t < 0.3; t += dt) {
    sim.advance_to(t);
    const double zt = sim.y()[z];
    const double crossing = t - dt * (zt + gap) / (zt - z_prev);  // linear interpolation
    if (std::isnan(on) && zt < -gap) on = crossing;
    if (!std::isnan(on) && std::isnan(off) && zt > -gap) off = crossing;
    if (!std::isnan(off)) apex = std::max(apex, zt);
    z_prev = zt;
  }

  // Closed form: on the stop the puck oscillates at w = sqrt(k/m) about -gap - delta,
  // delta = m g / k, with amplitude A = sqrt(delta^2 + (v0/w)^2), v0 = sqrt(2 g gap).
  const double m = vehicle.find_parameter("m")->value, k = vehicle.find_parameter("k")->value;
  const double g = -model.gravity.z(), w = std::sqrt(k / m), delta = m * g / k;
  const double A = std::hypot(delta, std::sqrt(2 * g * gap) / w);
  const double contact = (2 * std::numbers::pi - 2 * std::acos(delta / A)) / w;
  std::printf("contact time    %.9f s (closed form %.9f s)\n", off - on, contact);
  std::printf("rebound apex    %.2e m (dropped from 0)\n", apex);
  return 0;
}
// doc: end program

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc > 1 ? argv[1] : VSIM_EXTENDING_DIR "/drop.urdf");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
