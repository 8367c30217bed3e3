#include "vsim/analysis/structure_check.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "vsim/analysis/design_file.hpp"
#include "vsim/analysis/linear_problem.hpp"
#include "vsim/files/list.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"

namespace vsim::analysis {

std::vector<int> structure_pivot(const std::vector<std::string>& meas, std::size_t num_road,
                                 const std::vector<std::string>& names) {
  std::vector<int> pivot;
  if (names.empty()) {
    for (std::size_t i = 0; i < meas.size() && pivot.size() < num_road; ++i)
      if (meas[i].size() > 5 && meas[i].compare(meas[i].size() - 5, 5, "_ddot") == 0)
        pivot.push_back(static_cast<int>(i));
    if (pivot.size() != num_road) {
      std::string list;
      for (const auto& m : meas) list += (list.empty() ? "" : ",") + m;
      throw std::runtime_error(
          "--pivot: " + std::to_string(num_road) +
          " road inputs need as many acceleration measurements (*_ddot) for M; found " +
          std::to_string(pivot.size()) + " in --measure " + list + "; name them with --pivot");
    }
    return pivot;
  }
  for (const auto& n : names) {
    const auto it = std::find(meas.begin(), meas.end(), n);
    if (it == meas.end()) {
      std::string list;
      for (const auto& m : meas) list += (list.empty() ? "" : ", ") + m;
      throw std::runtime_error("--pivot " + n + ": not one of the measurements " + list);
    }
    pivot.push_back(static_cast<int>(it - meas.begin()));
  }
  return pivot;
}

CompositionCheck check_composition(const lti::StateSpace& P, const lti::StateSpace& K, int num_road,
                                   int num_loads, int num_responses,
                                   const std::vector<double>& grid) {
  CompositionCheck c;
  const int ny = K.num_inputs(), nu = K.num_outputs();
  const lti::StateSpace cl = lti::lower_lft(P, K, ny, nu);
  c.poles = lti::poles(cl);
  c.max_real_part = -1e300;
  for (auto z : c.poles) c.max_real_part = std::max(c.max_real_part, z.real());
  std::vector<int> rows, road, loads;
  for (int i = 0; i < num_responses; ++i) rows.push_back(i);
  for (int j = 0; j < num_road; ++j) road.push_back(j);
  for (int j = 0; j < num_loads; ++j) loads.push_back(num_road + j);
  const lti::StateSpace open_road = lti::subsystem(P, rows, road),
                        closed_road = lti::subsystem(cl, rows, road);
  for (double w : grid) {
    const Eigen::MatrixXcd a = lti::frequency_response(open_road, w),
                           b = lti::frequency_response(closed_road, w);
    const double r = (b - a).norm() / std::max(a.norm(), 1e-300);
    if (r > c.invariance) c.invariance = r, c.invariance_at = w;
  }
  if (num_loads > 0) {
    auto dc = [](const lti::StateSpace& g) -> std::optional<Eigen::MatrixXd> {
      try {
        return lti::dc_gain(g);
      } catch (const lti::Error&) {
        return std::nullopt;  // a free integrator
      }
    };
    c.passive_dc = dc(lti::subsystem(P, rows, loads));
    c.active_dc = dc(lti::subsystem(cl, rows, loads));
  }
  return c;
}

std::pair<double, double> annihilation_residual(const lti::StateSpace& U, const lti::StateSpace& T,
                                                const std::vector<double>& grid) {
  double worst = 0, at = 0;
  for (double w : grid) {
    const Eigen::MatrixXcd u = lti::frequency_response(U, w), t = lti::frequency_response(T, w);
    const double den = u.norm() * t.norm();
    if (den <= 0) continue;
    const double r = (u * t).norm() / den;
    if (r > worst) worst = r, at = w;
  }
  return {worst, at};
}

lti::StateSpace parse_weight(const std::string& text, int channels,
                             const controllers::ParameterLookup& parameters) {
  if (std::filesystem::exists(text)) return read_design_file(text, parameters).system;
  lti::StateSpace w;
  if (!text.empty() && text.front() == '{') {
    w = parse_block_text(text, "--weight", parameters);
  } else {
    const auto slash = text.find('/');
    if (slash == std::string::npos)
      throw std::runtime_error("--weight " + text +
                               ": expected NUM/DEN coefficient lists (e.g. 10,800/1,8 for "
                               "10(s+80)/(s+8)), a YAML block or a controller file");
    auto coeffs = [&](const std::string& s) {
      std::vector<double> v;
      for (const auto& c : files::split_list(s)) {
        char* end = nullptr;
        const double x = std::strtod(c.c_str(), &end);
        if (end == c.c_str() || *end)
          throw std::runtime_error("--weight " + text + ": '" + c + "' is not a number");
        v.push_back(x);
      }
      if (v.empty()) throw std::runtime_error("--weight " + text + ": empty coefficient list");
      return v;
    };
    try {
      w = lti::realise(
          lti::TransferFunction{coeffs(text.substr(0, slash)), coeffs(text.substr(slash + 1))});
    } catch (const lti::Error& e) {
      throw std::runtime_error("--weight " + text + ": " + e.what());
    }
  }
  if (w.num_inputs() == 1 && w.num_outputs() == 1 && channels > 1)
    w = lti::repeat_diagonal(w, channels);
  if (w.num_inputs() != channels || w.num_outputs() != channels)
    throw std::runtime_error("--weight: W1 is " + std::to_string(w.num_outputs()) + "x" +
                             std::to_string(w.num_inputs()) + ", the shaped plant needs " +
                             std::to_string(channels) + "x" + std::to_string(channels) +
                             " (or a scalar)");
  return w;
}

}  // namespace vsim::analysis
