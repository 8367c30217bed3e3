// The vsim subcommands. Each adds itself to the CLI11 app and runs from its callback; errors
// are thrown (std::exception) and reported by main() as one line.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "vsim/vehicles/vehicle.hpp"

namespace vsim::app {

/// The commands that use vsim::analysis (SLICOT, LAPACK, gfortran). They are built into the
/// helper program lib/vsim/vsim-analysis, which vsim runs for them (main.cpp).
struct CommandInfo {
  const char* name;
  const char* description;
};
inline const std::vector<CommandInfo>& analysis_commands() {
  static const std::vector<CommandInfo> c = {
      {"passivity",
       "Passivity test (thesis Ch. 2): eigenvalues of Y(jw) + Y(jw)* for the ports of a model, "
       "load ports from its hard parameter set and road ports from its soft one; a negative "
       "eigenvalue means no passive suspension can be both"},
      {"design",
       "Controller design from a model file (thesis Ch. 4, 8.1, 11): structure (U2), loopshape "
       "(K1), compose (K = K1 U2)"},
      {"geometry",
       "Anti-squat / anti-dive pivot positions of the trailing-arm half car (thesis eqs. "
       "3.1-3.11 with wheel masses and inertias, --massless for the classical forms, arm-length "
       "parametrisation of Ch. 3.5); prints them as --set overrides; --verify simulates the "
       "model with them and reports the body pitch"}};
  return c;
}
inline bool is_analysis_command(const std::string& name) {
  for (const auto& c : analysis_commands())
    if (name == c.name) return true;
  return false;
}
inline const char* analysis_description(const std::string& name) {
  for (const auto& c : analysis_commands())
    if (name == c.name) return c.description;
  return "";
}

/// A number for summaries and messages: 6 significant digits.
inline std::string short_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

/// Parses repeated --set name=value options.
std::vector<vehicles::Override> parse_sets(const std::vector<std::string>& sets);

void add_info_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_linearise_command(CLI::App& app);
void add_modes_command(CLI::App& app);
void add_freqresp_command(CLI::App& app);
void add_ride_command(CLI::App& app);
void add_passivity_command(CLI::App& app);
void add_equilibrium_command(CLI::App& app);
/// vsim render and vsim plot live in the render module (module.hpp); the program lists them in
/// --help with these descriptions.
inline const char* render_command_description() {
  return "Render a run as an MP4 video (H.264 through ffmpeg) and/or PNG frames, offscreen with "
         "OSMesa. Two runs are shown side by side (left, right). A scenario file is run first, "
         "with its compare: run, and its render: section gives the defaults.";
}
inline const char* plot_command_description() {
  return "Plot recorded signals over time as a PNG (through gnuplot): one panel per signal, the "
         "runs overlaid (first solid, second dashed, ...)";
}
void add_render_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_tyre_command(CLI::App& app);
void add_design_command(CLI::App& app);
void add_geometry_command(CLI::App& app);
void add_controllers_command(CLI::App& app);

}  // namespace vsim::app
