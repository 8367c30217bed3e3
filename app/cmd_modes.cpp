// vsim modes MODEL: eigenvalues of the linearised model as natural frequencies and damping.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/lti/response.hpp"

namespace vsim::app {

void add_modes_command(CLI::App& app) {
  struct Options : LinearOptions {
    std::string format = "text";
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "modes", "Natural frequencies, damping ratios and dominant coordinates of the modes of "
               "the linearised model");
  add_linear_options(cmd, *opt, false);
  cmd->add_option("--format", opt->format, "text (default) or json");
  cmd->callback([opt]() {
    if (opt->format != "text" && opt->format != "json")
      throw std::runtime_error("--format " + opt->format + ": expected text or json");
    const LinearProblem p = prepare_linear_problem(*opt);
    const auto modes = lti::modes(analysis::linearise(p));
    if (opt->format == "json") {
      nlohmann::ordered_json j = nlohmann::json::array();
      for (const auto& m : modes)
        j.push_back({{"eigenvalue_real", m.eigenvalue.real()},
                     {"eigenvalue_imag", m.eigenvalue.imag()},
                     {"natural_frequency_rad_s", m.natural_frequency},
                     {"natural_frequency_hz", m.natural_frequency / (2 * std::numbers::pi)},
                     {"damping_ratio", m.damping_ratio},
                     {"oscillatory", m.eigenvalue.imag() != 0.0},
                     {"dominant_state", m.dominant_state}});
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("modes of %s about the %s operating point\n", p.vehicle.model->name.c_str(),
                p.point_description.c_str());
    std::printf("  %-26s %12s %10s %9s  %s\n", "eigenvalue [1/s]", "wn [rad/s]", "f [Hz]",
                "damping", "dominant");
    for (const auto& m : modes) {
      char ev[64];
      if (m.eigenvalue.imag() != 0.0)
        std::snprintf(ev, sizeof ev, "%.5g +- %.5gi", m.eigenvalue.real(), m.eigenvalue.imag());
      else
        std::snprintf(ev, sizeof ev, "%.5g", m.eigenvalue.real());
      std::printf("  %-26s %12.5g %10.4g %9.4f  %s%s\n", ev, m.natural_frequency,
                  m.natural_frequency / (2 * std::numbers::pi), m.damping_ratio,
                  m.dominant_state.c_str(), m.eigenvalue.imag() != 0.0 ? "" : " (real)");
    }
  });
}

}  // namespace vsim::app
