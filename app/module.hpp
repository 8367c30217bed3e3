// Command modules loaded on demand (module_abi.h): the renderer's commands live in
// lib/vsim-render.so beside the program's bin/ directory, so `vsim run` without a render: or
// plots: section, `vsim info`, `linearise`, `tyre`, ... never load OSMesa, LLVM or assimp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsim::app {

/// Where module NAME is: $VSIM_MODULE_DIR/vsim-NAME.so if that variable is set, else
/// <directory of the vsim program>/../lib/vsim-NAME.so.
std::filesystem::path module_path(const std::string& name);

/// Runs `vsim COMMAND ...` in module NAME; returns its exit status. A module that cannot be
/// loaded is one error line naming its path and exit status 1.
int run_module_command(const std::string& name, int argc, char** argv);

/// The plots: and render: outputs of a scenario through the render module (after vsim run);
/// throws std::runtime_error when the module fails (it has printed the error itself).
void module_scenario_outputs(const std::string& scenario_file,
                             const std::vector<std::filesystem::path>& run_dirs);

}  // namespace vsim::app
