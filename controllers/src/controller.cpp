#include "vsim/controllers/controller.hpp"

#include "vsim/controllers/builtin_controllers.hpp"
#include "vsim/lti/difference.hpp"

namespace vsim::controllers {

std::vector<std::string> Controller::state_names() const {
  std::vector<std::string> n;
  for (int i = 0; i < num_states(); ++i) n.push_back("x" + std::to_string(i + 1));
  return n;
}

void Controller::jacobians(double t, const double* x, const double* y, lti::StateSpace& J) const {
  if (const lti::StateSpace* lin = linear()) {
    J = *lin;
    return;
  }
  lti::difference_jacobians(
      [&](const double* xs, const double* ys, double* xdot, double* u) {
        derivatives(t, xs, ys, xdot);
        outputs(t, xs, ys, u);
      },
      num_states(), num_inputs(), num_outputs(), x, y, J.A, J.B, J.C, J.D);
}

void Controller::initial_states(double, const double*, double* x0) const {
  for (int i = 0; i < num_states(); ++i) x0[i] = 0.0;
}

ControllerRegistry& ControllerRegistry::instance() {
  // The built-in controllers are added on first use (a static initialiser in a static library
  // would be dropped by the linker).
  static ControllerRegistry r = [] {
    ControllerRegistry reg;
    register_builtin_controllers(reg);
    return reg;
  }();
  return r;
}

bool ControllerRegistry::add(const std::string& name, ControllerFactory factory) {
  if (name.empty()) throw ControllerError("controller registry: empty controller name");
  if (!factory) throw ControllerError("controller registry: '" + name + "' has no factory");
  if (factories_.count(name))
    throw ControllerError("controller registry: '" + name + "' is registered twice");
  factories_[name] = std::move(factory);
  return true;
}

bool ControllerRegistry::contains(const std::string& name) const {
  return factories_.count(name) > 0;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& [k, v] : factories_) n.push_back(k);
  return n;
}

std::unique_ptr<Controller> ControllerRegistry::create(const std::string& name,
                                                       const ControllerParameters& p) const {
  const auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string list;
    for (const auto& [k, v] : factories_) list += (list.empty() ? "" : ", ") + k;
    throw ControllerError("no registered controller '" + name +
                          "'; registered: " + (list.empty() ? "none" : list));
  }
  auto c = it->second(p);
  if (!c) throw ControllerError("registered controller '" + name + "' returned nothing");
  return c;
}

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

LoopController::LoopController(const core::Model& model, const ControllerSpec& spec)
    : spec_(spec), controller_(spec.controller) {
  const std::string where = spec.file.empty() ? "controller '" + spec.name + "'" : spec.file;
  if (!controller_) throw ControllerError(where + ": no controller");
  auto line = [&](int l) { return l > 0 ? ":" + std::to_string(l) : std::string(); };
  std::vector<std::string> outs, ins;
  for (const auto& o : model.outputs) outs.push_back(o.name);
  for (const auto& i : model.inputs) ins.push_back(i.name);
  for (const auto& n : spec.inputs) {
    const int o = model.find_output(n);
    if (o < 0)
      throw ControllerError(where + line(spec.inputs_line) + ": key 'inputs': model '" +
                            model.name + "' has no output '" + n +
                            "'; its outputs are: " + join(outs));
    measured_.push_back(o);
  }
  for (const auto& n : spec.outputs) {
    const int i = model.find_input(n);
    if (i < 0)
      throw ControllerError(where + line(spec.outputs_line) + ": key 'outputs': model '" +
                            model.name + "' has no input '" + n +
                            "'; its inputs are: " + join(ins));
    if (std::find(commanded_.begin(), commanded_.end(), i) != commanded_.end())
      throw ControllerError(where + line(spec.outputs_line) + ": key 'outputs': input '" + n +
                            "' is commanded twice");
    commanded_.push_back(i);
  }
  if (controller_->num_inputs() != static_cast<int>(measured_.size()) ||
      controller_->num_outputs() != static_cast<int>(commanded_.size()))
    throw ControllerError(where + ": the controller has " +
                          std::to_string(controller_->num_inputs()) + " inputs and " +
                          std::to_string(controller_->num_outputs()) + " outputs, the file names " +
                          std::to_string(measured_.size()) + " inputs and " +
                          std::to_string(commanded_.size()) + " outputs");
}

std::vector<std::string> LoopController::state_names() const {
  std::vector<std::string> n = controller_->state_names();
  for (auto& s : n) s = "ctrl:" + s;
  return n;
}

void LoopController::evaluate(double t, const double* x, const double* m, double* xdot,
                              double* u) const {
  if (xdot) controller_->derivatives(t, x, m, xdot);
  if (u) controller_->outputs(t, x, m, u);
}

void LoopController::jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A,
                               Eigen::MatrixXd& B, Eigen::MatrixXd& C, Eigen::MatrixXd& D) const {
  lti::StateSpace J;
  controller_->jacobians(t, x, m, J);
  A = std::move(J.A);
  B = std::move(J.B);
  C = std::move(J.C);
  D = std::move(J.D);
}

void LoopController::initial_states(double t0, const double* m0, double* x0) const {
  controller_->initial_states(t0, m0, x0);
}

}  // namespace vsim::controllers
