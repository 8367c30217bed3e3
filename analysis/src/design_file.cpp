#include "vsim/analysis/design_file.hpp"

#include "vsim/controllers/controller_file.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace vsim::analysis {

namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string matrix(const Eigen::MatrixXd& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    s += i ? ", [" : "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += (j ? ", " : "") + num(M(i, j));
    s += "]";
  }
  return s + "]";
}

}  // namespace

std::string format_design_file(const DesignFile& f) {
  std::ostringstream o;
  for (const auto& c : f.comments) o << "# " << c << "\n";
  o << "vsim_controller: 1\n";
  o << "name: " << f.name << "\n";
  if (!f.description.empty()) o << "description: \"" << f.description << "\"\n";
  if (!f.model.empty()) o << "model: " << f.model << "\n";
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s + "]";
  };
  o << "inputs: " << list(f.inputs) << "\n";
  o << "outputs: " << list(f.outputs) << "\n";
  o << "blocks:\n";
  for (const auto& [name, g] : f.blocks) {
    o << "  " << name << ":\n";
    if (g.num_states() == 0) {
      o << "    gain: " << matrix(g.D) << "\n";
    } else {
      o << "    ss:\n";
      o << "      A: " << matrix(g.A) << "\n";
      o << "      B: " << matrix(g.B) << "\n";
      o << "      C: " << matrix(g.C) << "\n";
      o << "      D: " << matrix(g.D) << "\n";
    }
  }
  o << "controller: " << f.controller << "\n";
  return o.str();
}

LoadedDesign read_design_file(const std::filesystem::path& path,
                              const controllers::ParameterLookup& model_parameters) {
  // The controller runtime's reader (docs/controller-format.md): the design tools read exactly
  // what vsim run reads.
  const controllers::ControllerSpec spec = controllers::load_controller(path, model_parameters);
  const lti::StateSpace* ss = spec.controller->linear();
  if (!ss)
    throw std::runtime_error(path.string() + ": the controller '" + spec.name +
                             "' is not linear time-invariant (a plug-in or registered block); "
                             "the design tools need gain, tf, zpk, ss blocks and their "
                             "compositions");
  LoadedDesign d;
  d.name = spec.name;
  d.model = spec.model;
  d.inputs = spec.inputs;
  d.outputs = spec.outputs;
  d.system = *ss;
  return d;
}

lti::StateSpace parse_block_text(const std::string& yaml, const std::string& what,
                           const controllers::ParameterLookup& model_parameters) {
  const auto c =
      controllers::load_block_from_string(yaml, what, std::filesystem::current_path(), model_parameters);
  const lti::StateSpace* ss = c->linear();
  if (!ss)
    throw std::runtime_error(what +
                             ": the block is not linear time-invariant (a plug-in or "
                             "registered block); expected gain, tf, zpk, ss or a composition");
  return *ss;
}

}  // namespace vsim::analysis
