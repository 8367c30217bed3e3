// vsim passivity SPEC: the thesis's passivity test (Ch. 2) of a port set of a model.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/controllers/passivity.hpp"
#include "vsim/core/linearise.hpp"

namespace vsim::app {
namespace {

namespace fs = std::filesystem;

struct Spec {
  std::string name, model, hard, soft;
  std::vector<controllers::LoadPort> loads;
  std::vector<controllers::RoadPort> roads;
  double from = 1e-2, to = 1e3;
  int points = 100;
};

Spec read_spec(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(file + ": cannot open the passivity spec");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  auto fail = [&](const YAML::Node& n, const std::string& key, const std::string& msg) {
    throw std::runtime_error(file + ":" + std::to_string(n.Mark().line + 1) + ": key '" + key + "': " + msg);
  };
  if (!root.IsMap()) throw std::runtime_error(file + ":1: expected a mapping");
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (k != "name" && k != "description" && k != "model" && k != "hard" && k != "soft" &&
        k != "load_ports" && k != "road_ports" && k != "frequency")
      fail(kv.first, k, "unknown key; expected name, description, model, hard, soft, load_ports, road_ports, frequency");
  }
  auto str = [&](const char* key) {
    const YAML::Node n = root[key];
    if (!n || !n.IsScalar()) fail(root, key, "expected a string");
    return n.Scalar();
  };
  Spec s;
  s.name = root["name"] ? str("name") : fs::path(file).stem().string();
  const fs::path model = str("model");
  s.model = (model.is_absolute() ? model : fs::path(file).parent_path() / model).string();
  s.hard = str("hard");
  s.soft = str("soft");
  auto ports = [&](const char* key, const char* a, const char* b) {
    const YAML::Node n = root[key];
    if (!n || !n.IsSequence()) fail(root, key, std::string("expected a list of {") + a + ": ..., " + b + ": ...}");
    std::vector<std::pair<std::string, std::string>> v;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node p = n[i];
      const std::string k = std::string(key) + "[" + std::to_string(i) + "]";
      if (!p.IsMap() || p.size() != 2 || !p[a] || !p[b]) fail(p, k, std::string("expected {") + a + ": NAME, " + b + ": NAME}");
      v.emplace_back(p[a].Scalar(), p[b].Scalar());
    }
    return v;
  };
  for (auto& [f, z] : ports("load_ports", "force", "displacement")) s.loads.push_back({f, z});
  for (auto& [f, z] : ports("road_ports", "force", "road")) s.roads.push_back({f, z});
  if (auto fq = root["frequency"]) {
    auto num = [&](const char* k, double& dst) {
      if (!fq[k]) return;
      try {
        dst = fq[k].as<double>();
      } catch (const YAML::Exception&) {
        fail(fq[k], std::string("frequency.") + k, "expected a number");
      }
    };
    num("from", s.from);
    num("to", s.to);
    double pts = s.points;
    num("points", pts);
    s.points = static_cast<int>(pts);
    if (!(s.from > 0) || !(s.to > s.from) || s.points < 2)
      fail(fq, "frequency", "expected 0 < from < to and points >= 2");
  }
  return s;
}

core::LinearModel linear_model(const Spec& s, const std::string& set) {
  const auto v = vehicles::load_vehicle(s.model, {set, {}});
  const core::Model& m = *v.model;
  std::vector<int> in, out;
  for (const auto& n : controllers::passivity_inputs(s.loads, s.roads)) {
    const int i = m.find_input(n);
    if (i < 0) throw std::runtime_error("passivity spec " + s.name + ": model '" + m.name + "' has no input '" + n + "'");
    in.push_back(i);
  }
  for (const auto& n : controllers::passivity_outputs(s.loads, s.roads)) {
    const int o = m.find_output(n);
    if (o < 0) throw std::runtime_error("passivity spec " + s.name + ": model '" + m.name + "' has no output '" + n + "'");
    out.push_back(o);
  }
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  return core::linearise(m, core::static_equilibrium(m, core::nominal_point(m, u)), in, out);
}

}  // namespace

void add_passivity_command(CLI::App& app) {
  struct Options {
    std::string spec, out, plot;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "passivity",
      "Passivity test (thesis Ch. 2): eigenvalues of Y(jw) + Y(jw)* for the ports of a model, "
      "load ports from its hard parameter set and road ports from its soft one; a negative "
      "eigenvalue means no passive suspension can be both");
  cmd->add_option("SPEC", opt->spec, "passivity spec (.yaml), e.g. scenarios/passivity/quarter_car.yaml")->required();
  cmd->add_option("-o,--out", opt->out, "CSV of the eigenvalues over frequency");
  cmd->add_option("--plot", opt->plot,
                  "also plot the eigenvalues against frequency (PNG through gnuplot); needs -o");
  cmd->callback([opt]() {
    if (!opt->plot.empty() && opt->out.empty())
      throw CLI::ValidationError("--plot needs -o CSV (the plot is drawn from that file)");
    const Spec s = read_spec(opt->spec);
    const auto r = controllers::passivity_test(linear_model(s, s.hard), linear_model(s, s.soft),
                                               s.loads, s.roads,
                                               controllers::log_grid(s.from, s.to, s.points));
    if (!opt->out.empty()) {
      std::ostringstream os;
      os << "omega_rad_s";
      for (Eigen::Index j = 0; j < r.eigenvalues.cols(); ++j) os << ",eig" << j + 1;
      os << "\n";
      char buf[40];
      for (std::size_t k = 0; k < r.omega.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.10g", r.omega[k]);
        os << buf;
        for (Eigen::Index j = 0; j < r.eigenvalues.cols(); ++j) {
          std::snprintf(buf, sizeof buf, ",%.10g", r.eigenvalues(static_cast<Eigen::Index>(k), j) + 0.0);
          os << buf;
        }
        os << "\n";
      }
      write_atomic(opt->out, os.str());
    }
    if (!opt->plot.empty()) {
      render::PlotOptions po = frequency_plot(
          opt->plot,
          "passivity test " + s.name + ": eigenvalues of Y(jw) + Y(jw)* (negative: not passive)");
      for (Eigen::Index j = 0; j < r.eigenvalues.cols(); ++j) po.signals.push_back("eig" + std::to_string(j + 1));
      po.height = 220 * static_cast<int>(po.signals.size()) + 30;
      render::write_plot({{opt->out, s.name}}, po);
    }
    std::printf("passivity test %s: ports", s.name.c_str());
    for (const auto& p : r.ports) std::printf(" %s", p.c_str());
    std::printf("\n  load ports from parameter set '%s', road ports from '%s', %d frequencies "
                "%.3g..%.3g rad/s\n", s.hard.c_str(), s.soft.c_str(), s.points, s.from, s.to);
    std::printf("  most negative eigenvalue of Y + Y*: %.6g at %.4g rad/s\n", r.min_eigenvalue,
                r.omega_at_min);
    std::printf("  verdict: %s\n",
                r.positive_real_on_grid
                    ? "no negative eigenvalue on the grid (necessary for a passive realisation)"
                    : "NOT positive real: no passive suspension is hard to the loads and soft "
                      "to the road at once; an active suspension is needed");
    if (!opt->out.empty()) std::printf("  eigenvalues written to %s\n", opt->out.c_str());
    if (!opt->plot.empty()) std::printf("  plot written to %s\n", opt->plot.c_str());
  });
}

}  // namespace vsim::app
