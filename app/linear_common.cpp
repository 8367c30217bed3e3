#include "linear_common.hpp"

#include <algorithm>

#include "vsim/controllers/controller_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace vsim::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

template <class Seq>
std::string names(const Seq& seq) {
  std::string s;
  for (const auto& x : seq) s += (s.empty() ? "" : ", ") + x.name;
  return s;
}

// Reads an operating point file: {positions: {coord: value}, velocities: {...}, inputs: {...}}.
void read_point_file(const std::string& file, const core::Model& m, core::OperatingPoint& op) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(file + ": cannot open the operating-point file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(file + ":1: expected a mapping with positions, velocities, inputs");
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    if (key != "positions" && key != "velocities" && key != "inputs")
      throw std::runtime_error(file + ":" + std::to_string(line) + ": unknown key '" + key +
                               "'; expected positions, velocities or inputs");
    if (!kv.second.IsMap())
      throw std::runtime_error(file + ":" + std::to_string(line) + ": key '" + key +
                               "': expected a mapping of names to numbers");
    for (const auto& e : kv.second) {
      const std::string n = e.first.Scalar();
      const std::string where = file + ":" + std::to_string(e.first.Mark().line + 1) + ": key '" + key + "." + n + "'";
      double v = 0;
      try {
        v = e.second.as<double>();
      } catch (const YAML::Exception&) {
        throw std::runtime_error(where + ": expected a number");
      }
      if (key == "inputs") {
        const int i = m.find_input(n);
        if (i < 0) throw std::runtime_error(where + ": model '" + m.name + "' has no input '" + n + "'; its inputs are: " + names(m.inputs));
        op.u[i] = v;
      } else {
        const int d = m.find_dof(n);
        if (d < 0) {
          std::string coords;
          for (int k = 0; k < m.nv(); ++k) coords += (k ? ", " : "") + m.dof_name(k);
          throw std::runtime_error(where + ": model '" + m.name + "' has no coordinate '" + n + "'; its coordinates are: " + coords);
        }
        op.y[(key == "positions" ? 0 : m.nv()) + d] = v;
      }
    }
  }
}

}  // namespace

void add_linear_options(CLI::App* cmd, LinearOptions& o, bool channels) {
  cmd->add_option("MODEL", o.model, "model file (.urdf)")->required();
  cmd->add_option("--params", o.params, "parameter set to apply (e.g. soft, hard)");
  cmd->add_option("--set", o.sets, "override a parameter: name=value (repeatable)");
  cmd->add_option("--at", o.at,
                  "operating point: equilibrium (default; static equilibrium for the operating "
                  "inputs), nominal (the nominal configuration at rest) or a YAML/JSON FILE with "
                  "positions, velocities and inputs by name");
  cmd->add_option("--input-value", o.operating_inputs,
                  "operating value of an input: name=value (repeatable; default 0)");
  if (channels) {
    cmd->add_option("--inputs", o.inputs, "comma-separated inputs (default: all the model declares)");
    cmd->add_option("--outputs", o.outputs, "comma-separated outputs (default: all the model declares)");
  }
  cmd->add_option("--controller", o.controller,
                  "controller file (YAML, docs/controller-format.md): the closed loop of model and "
                  "controller, with the controller's states appended and the inputs it commands "
                  "removed");
}

LinearProblem prepare_linear_problem(const LinearOptions& o) {
  LinearProblem p;
  p.vehicle = vehicles::load_vehicle(o.model, {o.params, parse_sets(o.sets)});
  const core::Model& m = *p.vehicle.model;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  for (const auto& s : o.operating_inputs) {
    const auto [n, v] = vehicles::parse_assignment(s, "--input-value");
    const int i = m.find_input(n);
    if (i < 0) throw std::runtime_error("--input-value " + s + ": model '" + m.name + "' has no input '" + n + "'; its inputs are: " + names(m.inputs));
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end) throw std::runtime_error("--input-value " + s + ": expected a number after '='");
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
    read_point_file(o.at, m, p.point);
    // Element states (actuators) at rest for the file's inputs, keeping its coordinates.
    const core::OperatingPoint rest = core::nominal_point(m, p.point.u);
    p.point.y.segment(2 * m.nv(), m.nx()) = rest.y.segment(2 * m.nv(), m.nx());
  }
  auto select = [&](const std::string& list, bool inputs) {
    std::vector<int> idx;
    if (list.empty()) {
      const std::size_t n = inputs ? m.inputs.size() : m.outputs.size();
      for (std::size_t i = 0; i < n; ++i) idx.push_back(static_cast<int>(i));
      return idx;
    }
    for (const auto& name : split(list)) {
      const int i = inputs ? m.find_input(name) : m.find_output(name);
      if (i < 0)
        throw std::runtime_error(std::string(inputs ? "--inputs" : "--outputs") + ": model '" +
                                 m.name + "' has no " + (inputs ? "input" : "output") + " '" + name +
                                 "'; it has: " + (inputs ? names(m.inputs) : names(m.outputs)));
      idx.push_back(i);
    }
    return idx;
  };
  p.inputs = select(o.inputs, true);
  p.outputs = select(o.outputs, false);
  if (!o.controller.empty()) {
    const std::string intended = controllers::controller_model(o.controller);
    if (!intended.empty() && intended != fs::path(o.model).stem().string())
      throw std::runtime_error("--controller " + o.controller + ": the controller is for model '" +
                               intended + "', not '" + fs::path(o.model).stem().string() + "'");
    const auto spec = controllers::load_controller(o.controller, [&](const std::string& n) {
      const auto* par = p.vehicle.find_parameter(n);
      return par ? std::optional<double>(par->value) : std::nullopt;
    }, controllers::nominal_linearisation(m));
    const std::string stem = fs::path(o.model).stem().string();
    if (!spec.model.empty() && spec.model != stem)
      throw std::runtime_error("--controller " + o.controller + ": the controller '" + spec.name +
                               "' is for model '" + spec.model + "', not '" + stem + "'");
    p.controller = std::make_shared<controllers::LoopController>(m, spec);
    if (p.controller->sample_period() > 0)
      throw std::runtime_error("--controller " + o.controller + ": the controller '" + spec.name +
                               "' is sampled (" + std::to_string(1.0 / p.controller->sample_period()) +
                               " Hz, zero-order hold); a continuous-time linearisation of the "
                               "closed loop is not defined (linearise the open loop instead)");
    const auto& cmd = p.controller->commanded_inputs();
    auto commanded = [&](int i) { return std::find(cmd.begin(), cmd.end(), i) != cmd.end(); };
    if (o.inputs.empty()) {
      p.inputs.erase(std::remove_if(p.inputs.begin(), p.inputs.end(), commanded), p.inputs.end());
    } else {
      for (int i : p.inputs)
        if (commanded(i))
          throw std::runtime_error("--inputs: '" + m.inputs[static_cast<std::size_t>(i)].name +
                                   "' is commanded by the controller '" + spec.name +
                                   "', so it is not an input of the closed loop");
    }
  }
  return p;
}

core::LinearModel linearise(const LinearProblem& p) {
  return core::linearise(*p.vehicle.model, p.point, p.inputs, p.outputs, p.controller.get());
}

LinearFormat linear_format(const std::string& format, const std::string& out) {
  std::string f = format;
  if (f.empty()) {
    const std::string ext = fs::path(out).extension().string();
    f = ext == ".m" ? "matlab" : ext == ".csv" ? "csv" : "json";
  }
  if (f == "json") return LinearFormat::Json;
  if (f == "matlab" || f == "octave" || f == "m") return LinearFormat::Matlab;
  if (f == "csv") return LinearFormat::Csv;
  throw std::runtime_error("--format " + format + ": expected json, matlab or csv");
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v + 0.0);
  return buf;
}

}  // namespace

render::PlotOptions frequency_plot(const std::string& file, const std::string& title) {
  render::PlotOptions po;
  po.file = file;
  po.x_column = "omega_rad_s";
  po.x_label = "omega [rad/s]";
  po.log_x = true;
  po.title = title;
  return po;
}

void write_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f << text;
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed");
    }
  }
  fs::rename(tmp, path);
}

namespace {

std::string json_text(const core::LinearModel& L, const LinearProblem& p) {
  auto matrix = [](const Eigen::MatrixXd& M) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      nlohmann::json r = nlohmann::json::array();
      for (Eigen::Index j = 0; j < M.cols(); ++j) r.push_back(M(i, j) + 0.0);
      rows.push_back(r);
    }
    return rows;
  };
  nlohmann::ordered_json j;
  j["states"] = L.states;
  j["inputs"] = L.inputs;
  j["outputs"] = L.outputs;
  j["A"] = matrix(L.A);
  j["B"] = matrix(L.B);
  j["C"] = matrix(L.C);
  j["D"] = matrix(L.D);
  j["model"] = p.vehicle.model->name;
  j["model_file"] = p.vehicle.file;
  j["parameter_set"] = p.vehicle.active_set;
  j["operating_point"] = p.point_description;
  return j.dump(2) + "\n";
}

std::string matlab_text(const core::LinearModel& L, const LinearProblem& p) {
  std::ostringstream os;
  os << "% Linear model of " << p.vehicle.model->name << " (" << p.vehicle.file << ")"
     << (p.vehicle.active_set.empty() ? "" : ", parameter set " + p.vehicle.active_set)
     << ", about the " << p.point_description << " operating point. Written by vsim "
     << VSIM_VERSION << ".\n"
     << "% dx/dt = MatrixA*x + MatrixB*u,  y = MatrixC*x + MatrixD*u (SI units)\n"
     << "% Names: StateNames, InputNames, OutputNames. Use: sys = ss(MatrixA, MatrixB, MatrixC, "
        "MatrixD);\n";
  auto matrix = [&](const char* name, const Eigen::MatrixXd& M) {
    os << name << " = [";
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      os << (i ? ";\n  " : "");
      for (Eigen::Index j = 0; j < M.cols(); ++j) os << (j ? " " : "") << number(M(i, j));
    }
    os << "];\n";
    if (M.rows() == 0 || M.cols() == 0) os << name << " = zeros(" << M.rows() << ", " << M.cols() << ");\n";
  };
  auto list = [&](const char* name, const std::vector<std::string>& v) {
    os << name << " = {";
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? "; " : "") << "'" << v[i] << "'";
    os << "};\n";
  };
  matrix("MatrixA", L.A);
  matrix("MatrixB", L.B);
  matrix("MatrixC", L.C);
  matrix("MatrixD", L.D);
  list("StateNames", L.states);
  list("InputNames", L.inputs);
  list("OutputNames", L.outputs);
  return os.str();
}

std::string csv_text(const Eigen::MatrixXd& M, const std::vector<std::string>& rows,
                     const std::vector<std::string>& cols) {
  std::ostringstream os;
  os << "name";
  for (const auto& c : cols) os << "," << c;
  os << "\n";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    os << rows[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < M.cols(); ++j) os << "," << number(M(i, j));
    os << "\n";
  }
  return os.str();
}

}  // namespace

void write_linear_model(const core::LinearModel& L, const LinearProblem& p, LinearFormat format,
                        const std::string& out) {
  switch (format) {
    case LinearFormat::Json:
    case LinearFormat::Matlab: {
      const std::string text = format == LinearFormat::Json ? json_text(L, p) : matlab_text(L, p);
      if (out.empty()) std::cout << text;
      else write_atomic(out, text);
      return;
    }
    case LinearFormat::Csv: {
      if (out.empty()) throw std::runtime_error("--format csv writes four files: give -o PREFIX");
      std::string prefix = out;
      if (fs::path(prefix).extension() == ".csv") prefix = (fs::path(prefix).parent_path() / fs::path(prefix).stem()).string();
      write_atomic(prefix + "_A.csv", csv_text(L.A, L.states, L.states));
      write_atomic(prefix + "_B.csv", csv_text(L.B, L.states, L.inputs));
      write_atomic(prefix + "_C.csv", csv_text(L.C, L.outputs, L.states));
      write_atomic(prefix + "_D.csv", csv_text(L.D, L.outputs, L.inputs));
      return;
    }
  }
}

}  // namespace vsim::app
