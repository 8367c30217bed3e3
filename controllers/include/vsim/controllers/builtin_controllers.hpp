// Controllers compiled into vsim and registered by name in ControllerRegistry (controller-file
// block {registered: {name: ..., parameters: {...}}}); the registry adds them when it is first
// used. They also show how to add a C++ controller of your own (docs/plugins.md).
#pragma once

#include "vsim/controllers/controller.hpp"

namespace vsim::controllers {

/// "skyhook": u = -(c_sky / k) x, x' = (y - x) / tau (tau > 0), or u = -(c_sky / k) y
/// (tau = 0): the C++ twin of examples/plugins/skyhook/skyhook.c. Parameters c_sky (N s/m,
/// >= 0), k (N/m, > 0), tau (s, >= 0, default 0). One input (a velocity), one output.
class SkyhookController final : public Controller {
 public:
  explicit SkyhookController(const ControllerParameters& parameters);
  int num_inputs() const override { return 1; }
  int num_outputs() const override { return 1; }
  int num_states() const override { return ss_.num_states(); }
  bool direct_feedthrough() const override { return ss_.D(0, 0) != 0.0; }
  std::vector<std::string> state_names() const override;
  void derivatives(double t, const double* x, const double* y, double* xdot) const override;
  void outputs(double t, const double* x, const double* y, double* u) const override;
  const lti::StateSpace* linear() const override { return &ss_; }
  void initial_states(double t0, const double* y0, double* x0) const override;

 private:
  lti::StateSpace ss_;
};

/// Adds the built-in controllers to `registry` (called once by ControllerRegistry::instance()).
void register_builtin_controllers(ControllerRegistry& registry);

}  // namespace vsim::controllers
