// vsim freqresp MODEL: frequency response and d.c. gain of chosen channels.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/lti/response.hpp"

namespace vsim::app {

void add_freqresp_command(CLI::App& app) {
  struct Options : LinearOptions {
    double from = 0.1, to = 1000.0;
    int points = 200;
    std::string out, plot;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "freqresp",
      "Frequency response (magnitude, dB, phase) of chosen input->output channels "
      "on a log-spaced grid, as CSV, and their d.c. gains");
  add_linear_options(cmd, *opt, true);
  cmd->add_option("--from", opt->from, "lowest frequency, rad/s (default 0.1)");
  cmd->add_option("--to", opt->to, "highest frequency, rad/s (default 1000)");
  cmd->add_option("--points", opt->points, "number of log-spaced frequencies (default 200)");
  cmd->add_option("-o,--out", opt->out, "CSV file (default: standard output)");
  cmd->add_option("--plot", opt->plot,
                  "also write a Bode plot (PNG, through gnuplot): magnitude in dB and phase of "
                  "every channel; needs -o");
  cmd->callback([opt]() {
    if (!(opt->from > 0) || !(opt->to > opt->from))
      throw std::runtime_error("--from and --to: expected 0 < from < to (rad/s)");
    if (opt->points < 2 || opt->points > 100000)
      throw std::runtime_error("--points: expected 2 to 100000 frequencies, found " +
                               std::to_string(opt->points));
    const LinearProblem p = prepare_linear_problem(*opt);
    const lti::StateSpace L = analysis::linearise(p);
    std::ostringstream os;
    os << "omega_rad_s,frequency_hz";
    for (const auto& o : L.outputs)
      for (const auto& i : L.inputs)
        os << "," << o << "/" << i << "_mag," << o << "/" << i << "_db," << o << "/" << i
           << "_phase_deg";
    os << "\n";
    char buf[128];
    // Phases are unwrapped along the frequency grid (continuous, as on a Bode plot).
    Eigen::MatrixXd last_phase;
    for (int k = 0; k < opt->points; ++k) {
      const double w =
          opt->from * std::pow(opt->to / opt->from, static_cast<double>(k) / (opt->points - 1));
      const Eigen::MatrixXcd G = lti::frequency_response(L, w);
      std::snprintf(buf, sizeof buf, "%.10g,%.10g", w, w / (2 * std::numbers::pi));
      os << buf;
      if (k == 0) last_phase = Eigen::MatrixXd::Zero(G.rows(), G.cols());
      for (Eigen::Index r = 0; r < G.rows(); ++r)
        for (Eigen::Index c = 0; c < G.cols(); ++c) {
          const double mag = std::abs(G(r, c));
          double phase = std::arg(G(r, c)) * 180 / std::numbers::pi;
          if (k > 0) phase += 360.0 * std::round((last_phase(r, c) - phase) / 360.0);
          last_phase(r, c) = phase;
          std::snprintf(buf, sizeof buf, ",%.10g,%.10g,%.10g", mag, 20 * std::log10(mag), phase);
          os << buf;
        }
      os << "\n";
    }
    if (!opt->plot.empty() && opt->out.empty())
      throw CLI::ValidationError("--plot needs -o CSV (the plot is drawn from that file)");
    if (opt->out.empty()) {
      std::cout << os.str();
    } else {
      write_atomic(opt->out, os.str());
    }
    if (!opt->plot.empty()) {
      render::PlotOptions po =
          frequency_plot(opt->plot, p.vehicle.model->name + " frequency response");
      for (const auto& o : L.outputs)
        for (const auto& i : L.inputs) {
          po.signals.push_back(o + "/" + i + "_db");
          po.units[o + "/" + i + "_db"] = "dB";
          po.signals.push_back(o + "/" + i + "_phase_deg");
          po.units[o + "/" + i + "_phase_deg"] = "deg";
        }
      render::write_plot({{opt->out, p.vehicle.model->name}}, po);
      std::fprintf(stderr, "written: %s\n", opt->plot.c_str());
    }
    // D.c. gains go to stderr so that the CSV on stdout stays clean.
    try {
      const Eigen::MatrixXd G0 = lti::dc_gain(L);
      std::fprintf(stderr, "d.c. gains of %s:\n", p.vehicle.model->name.c_str());
      for (Eigen::Index r = 0; r < G0.rows(); ++r)
        for (Eigen::Index c = 0; c < G0.cols(); ++c)
          std::fprintf(stderr, "  %s/%s = %.10g\n", L.outputs[static_cast<std::size_t>(r)].c_str(),
                       L.inputs[static_cast<std::size_t>(c)].c_str(), G0(r, c));
    } catch (const lti::Error& e) {
      std::fprintf(stderr, "d.c. gains: %s\n", e.what());
    }
  });
}

}  // namespace vsim::app
