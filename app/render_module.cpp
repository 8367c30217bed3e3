// The render module (lib/vsim-render.so): `vsim render`, `vsim plot` and the plots:/render:
// outputs of `vsim run`, loaded by the program only when one of them is used (module.hpp).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_main.hpp"
#include "commands.hpp"
#include "module_abi.h"
#include "render_common.hpp"

namespace {

int module_main(int argc, char** argv) {
  CLI::App app{vsim::app::program_description()};
  app.require_subcommand(1);
  vsim::app::add_render_command(app);
  vsim::app::add_plot_command(app);
  const int status = vsim::app::run_cli(app, argc, argv);
  std::fflush(stdout);
  return status;
}

int module_scenario_outputs(const char* scenario_file, int n_dirs, const char* const* dirs) {
  try {
    const auto sc = vsim::scenarios::load_scenario(scenario_file);
    std::vector<std::filesystem::path> run_dirs(dirs, dirs + n_dirs);
    for (const auto& f : vsim::app::write_scenario_outputs(sc, run_dirs))
      std::printf("written: %s\n", f.string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsim: error: %s\n", e.what());
    std::fflush(stdout);
    return 1;
  }
  std::fflush(stdout);
  return 0;
}

const vsim_module kModule = {VSIM_MODULE_ABI_VERSION, module_main, module_scenario_outputs};

}  // namespace

extern "C" __attribute__((visibility("default"))) const vsim_module* vsim_module_get(void) {
  return &kModule;
}
