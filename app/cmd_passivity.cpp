// vsim passivity SPEC: the thesis's passivity test (Ch. 2) of a port set of a model.
#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/analysis/passivity.hpp"
#include "vsim/render/plot.hpp"

namespace vsim::app {

void add_passivity_command(CLI::App& app) {
  struct Options {
    std::string spec, out, plot;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("passivity", analysis_description("passivity"));
  cmd->add_option("SPEC", opt->spec, "passivity spec (.yaml), e.g. scenarios/passivity/quarter_car.yaml")->required();
  cmd->add_option("-o,--out", opt->out, "CSV of the eigenvalues over frequency");
  cmd->add_option("--plot", opt->plot,
                  "also plot the eigenvalues against frequency (PNG through gnuplot); needs -o");
  cmd->callback([opt]() {
    if (!opt->plot.empty() && opt->out.empty())
      throw CLI::ValidationError("--plot needs -o CSV (the plot is drawn from that file)");
    const analysis::PassivitySpec s = analysis::read_passivity_spec(opt->spec);
    const analysis::PassivityResult r = analysis::passivity_test(s);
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
