#include "linear_common.hpp"

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "vsim/analysis/linear_export.hpp"
#include "vsim/analysis/linear_problem.hpp"
#include "vsim/files/atomic_file.hpp"
#include "vsim/files/list.hpp"

namespace vsim::app {

namespace fs = std::filesystem;

std::vector<vehicles::Override> parse_sets(const std::vector<std::string>& sets) {
  std::vector<vehicles::Override> out;
  for (const auto& s : sets) {
    try {
      auto [name, value] = vehicles::parse_assignment(s, "--set");
      out.push_back({name, value});
    } catch (const vehicles::LoadError& e) {
      throw CLI::ValidationError(e.what());  // a usage error: exit code 2
    }
  }
  return out;
}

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

analysis::LinearProblemSpec linear_spec(const LinearOptions& o) {
  analysis::LinearProblemSpec s;
  s.model = o.model;
  s.parameter_set = o.params;
  s.sets = parse_sets(o.sets);
  s.at = o.at;
  s.operating_inputs = o.operating_inputs;
  s.inputs = files::split_list(o.inputs);
  s.outputs = files::split_list(o.outputs);
  s.controller = o.controller;
  return s;
}

LinearProblem prepare_linear_problem(const LinearOptions& o) {
  return analysis::prepare_linear_problem(linear_spec(o));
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
  files::AtomicFile::write(path, text);
}

void write_linear_model(const lti::StateSpace& L, const LinearProblem& p, LinearFormat format,
                        const std::string& out) {
  switch (format) {
    case LinearFormat::Json:
    case LinearFormat::Matlab: {
      const analysis::ExportInfo info{p.vehicle.model->name, p.vehicle.file, p.vehicle.active_set,
                                      p.point_description};
      const std::string text =
          format == LinearFormat::Json ? analysis::to_json(L, info) : analysis::to_matlab(L, info);
      if (out.empty()) std::cout << text;
      else write_atomic(out, text);
      return;
    }
    case LinearFormat::Csv: {
      if (out.empty()) throw std::runtime_error("--format csv writes four files: give -o PREFIX");
      std::string prefix = out;
      if (fs::path(prefix).extension() == ".csv") prefix = (fs::path(prefix).parent_path() / fs::path(prefix).stem()).string();
      write_atomic(prefix + "_A.csv", analysis::to_csv(L.A, L.states, L.states));
      write_atomic(prefix + "_B.csv", analysis::to_csv(L.B, L.states, L.inputs));
      write_atomic(prefix + "_C.csv", analysis::to_csv(L.C, L.outputs, L.states));
      write_atomic(prefix + "_D.csv", analysis::to_csv(L.D, L.outputs, L.inputs));
      return;
    }
  }
}

}  // namespace vsim::app
