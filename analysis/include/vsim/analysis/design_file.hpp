// Writing the design tools' results as controller files (docs/controller-format.md) and reading
// back the linear blocks they contain, through the controller runtime's reader
// (controller_file.hpp): any LTI controller file (gain, tf, zpk, ss, series, parallel, diag,
// stack, feedback blocks, parameters and ${...} expressions) is accepted; plug-in and registered
// blocks have no linear model and are refused.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "vsim/controllers/controller_file.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::analysis {

struct DesignFile {
  std::string name, description, model;
  std::vector<std::string> comments;  ///< header comment lines (without '#')
  std::vector<std::string> inputs, outputs;
  std::vector<std::pair<std::string, lti::StateSpace>> blocks;  ///< written as ss (or gain) blocks
  std::string controller;  ///< YAML flow text: a block name or e.g. "{series: [U2, K1]}"
};

/// The file text (numbers with 17 significant digits).
std::string format_design_file(const DesignFile& f);

struct LoadedDesign {
  std::string name, model;
  std::vector<std::string> inputs, outputs;
  lti::StateSpace system;  ///< the `controller` block
};

/// Reads a controller file's linear content with load_controller. Errors (std::runtime_error,
/// ControllerError) name the file, line, block and what was expected; `model_parameters`
/// resolves model parameter names in ${...}.
LoadedDesign read_design_file(const std::filesystem::path& file,
                              const controllers::ParameterLookup& model_parameters = {});
/// A block given inline as YAML text, e.g. a weight "{tf: [[{num: [10, 800], den: [1, 8]}]]}".
lti::StateSpace parse_block_text(const std::string& yaml, const std::string& what,
                           const controllers::ParameterLookup& model_parameters = {});

}  // namespace vsim::analysis
