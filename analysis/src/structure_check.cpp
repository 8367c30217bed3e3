#include "vsim/analysis/structure_check.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "vsim/analysis/design_file.hpp"
#include "vsim/analysis/linear_problem.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"

namespace vsim::analysis {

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
      for (const auto& c : split_list(s)) {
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
