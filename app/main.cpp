// vsim: the command-line program. Thin: parses arguments and calls the libraries. The render
// and plot commands run in the render module, loaded only when used (module.hpp).
#include <CLI/CLI.hpp>

#include <cstring>

#include "cli_main.hpp"
#include "commands.hpp"
#include "module.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && (std::strcmp(argv[1], "render") == 0 || std::strcmp(argv[1], "plot") == 0))
    return vsim::app::run_module_command("render", argc, argv);
  CLI::App app{vsim::app::program_description()};
  app.set_version_flag("--version", std::string("vsim ") + VSIM_VERSION);
  app.require_subcommand(1);
  vsim::app::add_info_command(app);
  vsim::app::add_run_command(app);
  vsim::app::add_linearise_command(app);
  vsim::app::add_modes_command(app);
  vsim::app::add_freqresp_command(app);
  vsim::app::add_passivity_command(app);
  vsim::app::add_equilibrium_command(app);
  // Listed for --help; `vsim render ...` and `vsim plot ...` never get here (see above).
  app.add_subcommand("render", vsim::app::render_command_description())->allow_extras();
  app.add_subcommand("plot", vsim::app::plot_command_description())->allow_extras();
  vsim::app::add_tyre_command(app);
  vsim::app::add_design_command(app);
  vsim::app::add_geometry_command(app);
  vsim::app::add_controllers_command(app);
  return vsim::app::run_cli(app, argc, argv);
}
