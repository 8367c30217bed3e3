#include "vsim/analysis/linear_problem.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/files/yaml_reader.hpp"

namespace vsim::analysis {
namespace {

namespace fs = std::filesystem;

template <class Seq>
std::string names(const Seq& seq) {
  std::string s;
  for (const auto& x : seq) s += (s.empty() ? "" : ", ") + x.name;
  return s;
}

}  // namespace

void read_operating_point(const std::string& file, const core::Model& m, core::OperatingPoint& op) {
  const files::YamlReader<> r(file);
  const YAML::Node root = r.load_file(file, "operating-point file");
  r.mapping(root, "", {"positions", "velocities", "inputs"});
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (!kv.second.IsMap()) r.expected(kv.second, key, "a mapping of names to numbers");
    r.unique_keys(kv.second, key);
    for (const auto& e : kv.second) {
      const std::string n = e.first.Scalar(), k = key + "." + n;
      const double v = r.number(e.second, k);
      if (key == "inputs") {
        const int i = m.find_input(n);
        if (i < 0)
          r.fail(e.first, k,
                 "model '" + m.name + "' has no input '" + n +
                     "'; its inputs are: " + names(m.inputs));
        op.u[i] = v;
      } else {
        const int d = m.find_dof(n);
        if (d < 0) {
          std::string coords;
          for (int c = 0; c < m.nv(); ++c) coords += (c ? ", " : "") + m.dof_name(c);
          r.fail(e.first, k,
                 "model '" + m.name + "' has no coordinate '" + n +
                     "'; its coordinates are: " + coords);
        }
        op.y[(key == "positions" ? 0 : m.nv()) + d] = v;
      }
    }
  }
}

LinearProblem prepare_linear_problem(const LinearProblemSpec& o) {
  LinearProblem p;
  p.vehicle = vehicles::load_vehicle(o.model, {o.parameter_set, o.sets});
  const core::Model& m = *p.vehicle.model;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  for (const auto& s : o.operating_inputs) {
    const auto [n, v] = vehicles::parse_assignment(s, "--input-value");
    const int i = m.find_input(n);
    if (i < 0)
      throw std::runtime_error("--input-value " + s + ": model '" + m.name + "' has no input '" +
                               n + "'; its inputs are: " + names(m.inputs));
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end)
      throw std::runtime_error("--input-value " + s + ": expected a number after '='");
    u[i] = x;
  }
  p.point = core::nominal_point(m, u);
  if (o.at == "nominal") {
    p.point_description = "nominal";
  } else if (o.at == "equilibrium") {
    p.point_description = "equilibrium";
    p.point = core::static_equilibrium(m, p.point);
  } else {
    p.point_description = o.at;
    read_operating_point(o.at, m, p.point);
    // Element states (actuators) at rest for the file's inputs, keeping its coordinates.
    const core::OperatingPoint rest = core::nominal_point(m, p.point.u);
    p.point.y.segment(2 * m.nv(), m.nx()) = rest.y.segment(2 * m.nv(), m.nx());
  }
  auto select = [&](const std::vector<std::string>& list, bool inputs) {
    std::vector<int> idx;
    if (list.empty()) {
      const std::size_t n = inputs ? m.inputs.size() : m.outputs.size();
      for (std::size_t i = 0; i < n; ++i) idx.push_back(static_cast<int>(i));
      return idx;
    }
    for (const auto& name : list) {
      const int i = inputs ? m.find_input(name) : m.find_output(name);
      if (i < 0)
        throw std::runtime_error((inputs ? o.inputs_key : o.outputs_key) + ": model '" + m.name +
                                 "' has no " + (inputs ? "input" : "output") + " '" + name +
                                 "'; it has: " + (inputs ? names(m.inputs) : names(m.outputs)));
      idx.push_back(i);
    }
    return idx;
  };
  p.inputs = select(o.inputs, true);
  p.outputs = select(o.outputs, false);
  if (o.controller.empty()) return p;
  // The `model:` key is checked before the file is read, so that a controller meant for
  // another model is reported as such and not as an unknown parameter in its expressions.
  const std::string stem = fs::path(o.model).stem().string();
  const std::string intended = controllers::controller_model(o.controller);
  if (!intended.empty() && intended != stem)
    throw std::runtime_error("--controller " + o.controller + ": the controller is for model '" +
                             intended + "', not '" + stem + "'");
  const auto spec = controllers::load_controller(
      o.controller,
      [&](const std::string& n) {
        const auto* par = p.vehicle.find_parameter(n);
        return par ? std::optional<double>(par->value) : std::nullopt;
      },
      controllers::nominal_linearisation(m));
  p.controller = std::make_shared<controllers::LoopController>(m, spec);
  if (p.controller->sample_period() > 0)
    throw std::runtime_error("--controller " + o.controller + ": the controller '" + spec.name +
                             "' is sampled (" +
                             std::to_string(1.0 / p.controller->sample_period()) +
                             " Hz, zero-order hold); a continuous-time linearisation of the "
                             "closed loop is not defined (linearise the open loop instead)");
  // By default the closed loop's inputs are the model's minus those the controller commands;
  // inputs named explicitly are checked by core::linearise.
  if (o.inputs.empty()) {
    const auto& cmd = p.controller->commanded_inputs();
    std::erase_if(p.inputs,
                  [&](int i) { return std::find(cmd.begin(), cmd.end(), i) != cmd.end(); });
  }
  return p;
}

lti::StateSpace linearise(const LinearProblem& p) {
  return core::linearise(*p.vehicle.model, p.point, p.inputs, p.outputs, p.controller.get());
}

}  // namespace vsim::analysis
