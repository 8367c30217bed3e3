// vsim: the command-line program. Thin: parses arguments and calls the libraries.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "vsim: multibody vehicle simulation with active-suspension controllers in the loop.\n"
      "Models are URDF files with vsim elements; scenarios are YAML files. See docs/."};
  app.set_version_flag("--version", std::string("vsim ") + VSIM_VERSION);
  app.require_subcommand(1);
  vsim::app::add_info_command(app);
  vsim::app::add_run_command(app);
  vsim::app::add_linearise_command(app);
  vsim::app::add_modes_command(app);
  vsim::app::add_freqresp_command(app);
  vsim::app::add_passivity_command(app);
  vsim::app::add_equilibrium_command(app);
  vsim::app::add_render_command(app);
  vsim::app::add_plot_command(app);
  vsim::app::add_tyre_command(app);
  vsim::app::add_design_command(app);
  vsim::app::add_geometry_command(app);
  vsim::app::add_controllers_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line; the exit code 2 says "usage error" as in most Unix tools.
    std::fprintf(stderr, "vsim: error: %s (see 'vsim --help')\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
