// Writing the design tools' results as controller files (docs/controller-format.md) and reading
// back the linear blocks they contain. The reader accepts the numeric subset the design
// commands write and a user may hand-write for them: gain, tf, zpk, ss blocks with plain
// numbers, series, parallel, diag, stack and block names. The full reader (parameters,
// ${...} expressions, plug-ins) is the controller runtime's.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "vsim/controllers/lti.hpp"

namespace vsim::controllers {

struct DesignFile {
  std::string name, description, model;
  std::vector<std::string> comments;  ///< header comment lines (without '#')
  std::vector<std::string> inputs, outputs;
  std::vector<std::pair<std::string, LtiSystem>> blocks;  ///< written as ss (or gain) blocks
  std::string controller;  ///< YAML flow text: a block name or e.g. "{series: [U2, K1]}"
};

/// The file text (numbers with 17 significant digits).
std::string format_design_file(const DesignFile& f);

struct LoadedDesign {
  std::string name, model;
  std::vector<std::string> inputs, outputs;
  LtiSystem system;  ///< the `controller` block
};

/// Reads a controller file's linear content. Errors (std::runtime_error) name the file, line,
/// block and what was expected.
LoadedDesign read_design_file(const std::filesystem::path& file);
/// A block given inline as YAML text, e.g. a weight "{tf: [[{num: [10, 800], den: [1, 8]}]]}".
LtiSystem parse_block_text(const std::string& yaml, const std::string& what);

}  // namespace vsim::controllers
