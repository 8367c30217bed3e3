// The vsim subcommands. Each adds itself to the CLI11 app and runs from its callback; errors
// are thrown (std::exception) and reported by main() as one line.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "vsim/vehicles/vehicle.hpp"

namespace vsim::app {

/// Parses repeated --set name=value options.
std::vector<vehicles::Override> parse_sets(const std::vector<std::string>& sets);

void add_info_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_linearise_command(CLI::App& app);
void add_modes_command(CLI::App& app);
void add_freqresp_command(CLI::App& app);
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
void add_tyre_command(CLI::App& app);
void add_design_command(CLI::App& app);
void add_geometry_command(CLI::App& app);
void add_controllers_command(CLI::App& app);

}  // namespace vsim::app
