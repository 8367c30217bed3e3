// vsim: the command-line program. Thin: parses arguments and calls the libraries.
//
// A command loads only what it uses (docs/performance.md, docs/decisions.md):
//  - the analysis and design commands (those that use vsim::analysis and so SLICOT, LAPACK and
//    gfortran) are built into a helper program, lib/vsim/vsim-analysis, which `vsim` runs in its
//    place (execv: same arguments, same output, same exit code);
//  - the renderer's commands (render, plot) run in the render module lib/vsim-render.so,
//    loaded with dlopen only for them (module.hpp).
// So `vsim run`, `info`, `linearise`, `modes`, `freqresp` and `tyre` neither link nor load
// OSMesa, LLVM, assimp or the Fortran design stack.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "cli_main.hpp"
#include "commands.hpp"
#include "module.hpp"

namespace {

#ifndef VSIM_ANALYSIS_PROGRAM
// The helper beside this program: <bin>/../lib/vsim/vsim-analysis.
std::filesystem::path analysis_program() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return self.parent_path().parent_path() / "lib" / "vsim" / "vsim-analysis";
}

// Runs the helper for an analysis command; returns only if it cannot be started.
int run_analysis_program(char** argv) {
  const auto helper = analysis_program();
  execv(helper.c_str(), argv);
  std::fprintf(stderr,
               "vsim: error: the analysis commands run in %s, which cannot be started (%s); "
               "it is built with vsim\n",
               helper.c_str(), std::strerror(errno));
  return 1;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{vsim::app::program_description()};
  app.set_version_flag("--version", std::string("vsim ") + VSIM_VERSION);
  app.require_subcommand(1);
#ifdef VSIM_ANALYSIS_PROGRAM
  vsim::app::add_passivity_command(app);
  vsim::app::add_design_command(app);
  vsim::app::add_geometry_command(app);
#else
  const char* command = nullptr;  // the first word that is not an option
  bool help = false;
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') {  // --help, --version: the only options before a command
      help = help || std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0;
      continue;
    }
    command = argv[i];
    break;
  }
  if (command != nullptr) {
    if (vsim::app::is_analysis_command(command)) return run_analysis_program(argv);
    if (std::strcmp(command, "render") == 0 || std::strcmp(command, "plot") == 0)
      return vsim::app::run_module_command("render", argc, argv);
  }
  // Only the named command is built (its options, validators and help text are most of
  // start-up's heap); every command for --help, a bare `vsim` or a word that names none, so that
  // the listing and "did you mean" see them all; none for `vsim --version` alone.
  struct Command {
    const char* name;
    const char* alias;  ///< another name CLI11 knows the command by, or null
    void (*add)(CLI::App&);
  };
  // render and plot are listed for --help only: `vsim render ...` and `vsim plot ...` never
  // get here (see above).
  static constexpr Command kCommands[] = {
      {"info", nullptr, vsim::app::add_info_command},
      {"run", nullptr, vsim::app::add_run_command},
      {"sweep", nullptr, vsim::app::add_sweep_command},
      {"linearise", "linearize", vsim::app::add_linearise_command},
      {"modes", nullptr, vsim::app::add_modes_command},
      {"freqresp", nullptr, vsim::app::add_freqresp_command},
      {"ride", nullptr, vsim::app::add_ride_command},
      {"equilibrium", nullptr, vsim::app::add_equilibrium_command},
      {"report", nullptr, vsim::app::add_report_command},
      {"render", nullptr,
       [](CLI::App& a) {
         a.add_subcommand("render", vsim::app::render_command_description())->allow_extras();
       }},
      {"plot", nullptr,
       [](CLI::App& a) {
         a.add_subcommand("plot", vsim::app::plot_command_description())->allow_extras();
       }},
      {"tyre", nullptr, vsim::app::add_tyre_command},
      {"controllers", nullptr, vsim::app::add_controllers_command},
  };
  const auto names = [&](const Command& c) {
    return std::strcmp(command, c.name) == 0 || (c.alias && std::strcmp(command, c.alias) == 0);
  };
  const Command* named = nullptr;
  for (const Command& c : kCommands)
    if (command != nullptr && names(c)) named = &c;
  if (named != nullptr) {
    named->add(app);
  } else if (command != nullptr || help || argc == 1) {
    for (const Command& c : kCommands) c.add(app);
    // Listed in --help here; run by the helper.
    for (const auto& c : vsim::app::analysis_commands()) app.add_subcommand(c.name, c.description);
  }
#endif
  return vsim::app::run_cli(app, argc, argv);
}
