#include "vsim/controllers/builtin_controllers.hpp"

#include <cmath>
#include <set>

namespace vsim::controllers {

namespace {

double parameter(const ControllerParameters& p, const std::string& name, double fallback,
                 bool required) {
  const auto it = p.find(name);
  if (it == p.end()) {
    if (required)
      throw ControllerError("registered controller 'skyhook': parameter '" + name +
                            "' is required");
    return fallback;
  }
  return it->second;
}

}  // namespace

SkyhookController::SkyhookController(const ControllerParameters& p) {
  for (const auto& [name, value] : p)
    if (name != "c_sky" && name != "k" && name != "tau")
      throw ControllerError("registered controller 'skyhook': unknown parameter '" + name +
                            "'; expected c_sky, k, tau");
  const double c = parameter(p, "c_sky", 0.0, true), k = parameter(p, "k", 0.0, true),
               tau = parameter(p, "tau", 0.0, false);
  if (!(c >= 0.0) || !std::isfinite(c))
    throw ControllerError("registered controller 'skyhook': c_sky = " + std::to_string(c) +
                          " N s/m; expected >= 0");
  if (!(k > 0.0) || !std::isfinite(k))
    throw ControllerError("registered controller 'skyhook': k = " + std::to_string(k) +
                          " N/m; expected > 0");
  if (!(tau >= 0.0) || !std::isfinite(tau))
    throw ControllerError("registered controller 'skyhook': tau = " + std::to_string(tau) +
                          " s; expected >= 0");
  const double g = c / k;
  const Eigen::Index n = tau > 0.0 ? 1 : 0;
  ss_.A = Eigen::MatrixXd::Zero(n, n);
  ss_.B = Eigen::MatrixXd::Zero(n, 1);
  ss_.C = Eigen::MatrixXd::Zero(1, n);
  ss_.D = Eigen::MatrixXd::Zero(1, 1);
  if (n) {
    ss_.A(0, 0) = -1.0 / tau;
    ss_.B(0, 0) = 1.0 / tau;
    ss_.C(0, 0) = -g;
  } else {
    ss_.D(0, 0) = -g;
  }
}

std::vector<std::string> SkyhookController::state_names() const {
  if (num_states() == 0) return {};
  return {"zs_dot_filtered"};
}

void SkyhookController::derivatives(double, const double* x, const double* y, double* xdot) const {
  if (num_states()) xdot[0] = ss_.A(0, 0) * x[0] + ss_.B(0, 0) * y[0];
}

void SkyhookController::outputs(double, const double* x, const double* y, double* u) const {
  u[0] = (num_states() ? ss_.C(0, 0) * x[0] : 0.0) + ss_.D(0, 0) * y[0];
}

void SkyhookController::initial_states(double, const double* y0, double* x0) const {
  if (num_states()) x0[0] = y0[0];  // settled on the initial velocity, as the plug-in
}

void register_builtin_controllers(ControllerRegistry& registry) {
  registry.add("skyhook", [](const ControllerParameters& p) {
    return std::make_unique<SkyhookController>(p);
  });
}

}  // namespace vsim::controllers
