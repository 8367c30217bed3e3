#include "vsim/analysis/passivity.hpp"

#include <filesystem>
#include <stdexcept>

#include "vsim/core/linearise.hpp"
#include "vsim/files/yaml_reader.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/vehicles/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace vsim::analysis {

namespace fs = std::filesystem;

std::vector<std::string> passivity_inputs(const std::vector<LoadPort>& loads,
                                          const std::vector<RoadPort>& roads) {
  std::vector<std::string> v;
  for (const auto& l : loads) v.push_back(l.force_input);
  for (const auto& r : roads) v.push_back(r.road_input);
  return v;
}

std::vector<std::string> passivity_outputs(const std::vector<LoadPort>& loads,
                                           const std::vector<RoadPort>& roads) {
  std::vector<std::string> v;
  for (const auto& l : loads) v.push_back(l.displacement_output);
  for (const auto& r : roads) v.push_back(r.force_output);
  return v;
}

Eigen::MatrixXcd port_admittance(const lti::StateSpace& hard, const lti::StateSpace& soft,
                                 std::size_t n_load, double omega) {
  using C = std::complex<double>;
  const auto nl = static_cast<Eigen::Index>(n_load);
  const Eigen::Index n = hard.B.cols(), nr = n - nl;
  const Eigen::MatrixXcd Hh = lti::frequency_response(hard, omega);
  const Eigen::MatrixXcd Hs = lti::frequency_response(soft, omega);
  const C s(0.0, omega);
  // Mixed immittance [v_load; F_road] = G [F_load; v_road] (analysis.md §2.2 step 2):
  // load columns from the hard model, road columns from the soft one, with v = s z.
  const Eigen::MatrixXcd G11 = s * Hh.topLeftCorner(nl, nl);
  const Eigen::MatrixXcd G12 = Hs.topRightCorner(nl, nr);  // s z / (s zr)
  const Eigen::MatrixXcd G21 = Hh.bottomLeftCorner(nr, nl);
  const Eigen::MatrixXcd G22 = Hs.bottomRightCorner(nr, nr) / s;  // F / (s zr)
  // Admittance (step 3): Y11 = G11^-1, Y12 = -G11^-1 G12, Y21 = G21 G11^-1,
  // Y22 = G22 - G21 G11^-1 G12.
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(G11);
  const Eigen::MatrixXcd G11inv = lu.inverse();
  Eigen::MatrixXcd Y(n, n);
  Y.topLeftCorner(nl, nl) = G11inv;
  Y.topRightCorner(nl, nr) = -G11inv * G12;
  Y.bottomLeftCorner(nr, nl) = G21 * G11inv;
  Y.bottomRightCorner(nr, nr) = G22 - G21 * G11inv * G12;
  return Y;
}

PassivityResult passivity_test(const lti::StateSpace& hard, const lti::StateSpace& soft,
                               const std::vector<LoadPort>& loads,
                               const std::vector<RoadPort>& roads,
                               const std::vector<double>& omega) {
  PassivityResult r;
  for (const auto& l : loads) r.ports.push_back(l.force_input + "/" + l.displacement_output);
  for (const auto& p : roads) r.ports.push_back(p.force_output + "/" + p.road_input);
  const auto n = static_cast<Eigen::Index>(r.ports.size());
  r.omega = omega;
  r.eigenvalues.resize(static_cast<Eigen::Index>(omega.size()), n);
  r.min_eigenvalue = std::numeric_limits<double>::infinity();
  double largest = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const Eigen::MatrixXcd Y = port_admittance(hard, soft, loads.size(), omega[k]);
    const Eigen::MatrixXcd H = Y + Y.adjoint();
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(H).eigenvalues();
    r.eigenvalues.row(static_cast<Eigen::Index>(k)) = ev.transpose();  // ascending
    largest = std::max(largest, ev.cwiseAbs().maxCoeff());
    if (ev[0] < r.min_eigenvalue) {
      r.min_eigenvalue = ev[0];
      r.omega_at_min = omega[k];
    }
  }
  r.positive_real_on_grid = !(r.min_eigenvalue < -1e-9 * largest);
  return r;
}

PassivitySpec read_passivity_spec(const std::string& file) {
  const files::YamlReader<> r(file);
  const YAML::Node root = r.load_file(file, "passivity spec");
  r.mapping(
      root, "",
      {"name", "description", "model", "hard", "soft", "load_ports", "road_ports", "frequency"},
      {"model", "hard", "soft", "load_ports", "road_ports"});
  PassivitySpec s;
  s.name = root["name"] ? r.string(root["name"], "name") : fs::path(file).stem().string();
  const fs::path model = r.string(root["model"], "model");
  s.model = (model.is_absolute() ? model : fs::path(file).parent_path() / model).string();
  s.hard = r.string(root["hard"], "hard");
  s.soft = r.string(root["soft"], "soft");
  s.file = file;
  s.model_line = r.line_of(root["model"]);
  s.hard_line = r.line_of(root["hard"]);
  s.soft_line = r.line_of(root["soft"]);
  auto ports = [&](const char* key, const char* a, const char* b, std::vector<int>& lines) {
    const YAML::Node n = root[key];
    if (!n.IsSequence())
      r.expected(n, key, std::string("a list of {") + a + ": NAME, " + b + ": NAME}");
    std::vector<std::pair<std::string, std::string>> v;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string k = std::string(key) + "[" + std::to_string(i) + "]";
      r.mapping(n[i], k, {a, b}, {a, b});
      lines.push_back(r.line_of(n[i]));
      v.emplace_back(r.string(n[i][a], k + "." + a), r.string(n[i][b], k + "." + b));
    }
    return v;
  };
  for (auto& [f, z] : ports("load_ports", "force", "displacement", s.load_lines))
    s.loads.push_back({f, z});
  for (auto& [f, z] : ports("road_ports", "force", "road", s.road_lines)) s.roads.push_back({f, z});
  if (const YAML::Node fq = root["frequency"]) {
    r.mapping(fq, "frequency", {"from", "to", "points"});
    if (fq["from"]) s.from = r.positive(fq["from"], "frequency.from");
    if (fq["to"]) s.to = r.positive(fq["to"], "frequency.to");
    if (fq["points"]) {
      const double pts = r.number(fq["points"], "frequency.points");
      // The test evaluates the port matrices at every point: 10^5 is far beyond any plot.
      if (pts < 2 || pts > 100000 || pts != std::floor(pts))
        r.expected(fq["points"], "frequency.points", "an integer from 2 to 100000");
      s.points = static_cast<int>(pts);
    }
    if (!(s.to > s.from)) r.fail(fq, "frequency", "expected from < to");
  }
  return s;
}

lti::StateSpace passivity_model(const PassivitySpec& s, const std::string& set) {
  // Errors name the spec's key that chose the model, the set or the port (issue 18).
  const auto at = [&](int line, const std::string& key) {
    return files::FileError::format(s.file.empty() ? s.name : s.file, line, "key '" + key + "'",
                                    "");
  };
  const auto spec_error = [&](int line, const std::string& key, const std::string& message) {
    return files::FileError(s.file.empty() ? s.name : s.file, line, "key '" + key + "'", message);
  };
  if (!fs::exists(s.model))
    throw spec_error(
        s.model_line, "model",
        "the file '" + s.model + "' does not exist (paths are relative to the spec file)");
  const bool hard = set == s.hard;
  std::string origin = at(hard ? s.hard_line : s.soft_line, hard ? "hard" : "soft");
  origin.resize(origin.size() - 2);  // without the trailing ": "
  vehicles::LoadOptions lo{set, {}};
  lo.parameter_set_origin = origin;
  const auto v = vehicles::load_vehicle(s.model, lo);
  const core::Model& m = *v.model;
  const auto names = [](const auto& items) {
    std::string list;
    for (const auto& i : items) list += (list.empty() ? "" : ", ") + i.name;
    return list.empty() ? std::string("none") : list;
  };
  const auto line = [](const std::vector<int>& lines, std::size_t i) {
    return i < lines.size() ? lines[i] : 0;
  };
  std::vector<int> in, out;
  const auto input = [&](const std::string& n, int l, const std::string& key) {
    const int i = m.find_input(n);
    if (i < 0)
      throw spec_error(l, key,
                       "model '" + m.name + "' (" + s.model + ") has no input '" + n +
                           "'; it has: " + names(m.inputs));
    in.push_back(i);
  };
  const auto output = [&](const std::string& n, int l, const std::string& key) {
    const int o = m.find_output(n);
    if (o < 0)
      throw spec_error(l, key,
                       "model '" + m.name + "' (" + s.model + ") has no output '" + n +
                           "'; it has: " + names(m.outputs));
    out.push_back(o);
  };
  // The order of passivity_inputs / passivity_outputs: load ports, then road ports.
  for (std::size_t k = 0; k < s.loads.size(); ++k)
    input(s.loads[k].force_input, line(s.load_lines, k),
          "load_ports[" + std::to_string(k) + "].force");
  for (std::size_t k = 0; k < s.roads.size(); ++k)
    input(s.roads[k].road_input, line(s.road_lines, k),
          "road_ports[" + std::to_string(k) + "].road");
  for (std::size_t k = 0; k < s.loads.size(); ++k)
    output(s.loads[k].displacement_output, line(s.load_lines, k),
           "load_ports[" + std::to_string(k) + "].displacement");
  for (std::size_t k = 0; k < s.roads.size(); ++k)
    output(s.roads[k].force_output, line(s.road_lines, k),
           "road_ports[" + std::to_string(k) + "].force");
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  try {
    return core::linearise(m, core::static_equilibrium(m, core::nominal_point(m, u)), in, out);
  } catch (const files::FileError&) {
    throw;
  } catch (const std::exception& e) {
    // Equilibrium or linearisation failed: say for which set of the spec.
    throw std::runtime_error(origin + ": parameter set '" + set + "' of model " + s.model + ": " +
                             e.what());
  }
}

PassivityResult passivity_test(const PassivitySpec& s) {
  return passivity_test(passivity_model(s, s.hard), passivity_model(s, s.soft), s.loads, s.roads,
                        lti::log_grid(s.from, s.to, s.points));
}

}  // namespace vsim::analysis
