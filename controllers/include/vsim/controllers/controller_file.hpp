// Controller files (YAML, docs/controller-format.md): signals, parameters, blocks.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "vsim/controllers/controller.hpp"

namespace vsim::controllers {

/// Looks up a model parameter by name (nullopt: unknown); used by ${...} in controller files.
using ParameterLookup = std::function<std::optional<double>(const std::string&)>;

/// The model's linearisation from named inputs to named outputs (a `linearised:` block, e.g. the
/// plant's P22 for a Youla composition). Throws ControllerError for unknown names.
using PlantLinearisation = std::function<lti::StateSpace(const std::vector<std::string>& inputs,
                                                    const std::vector<std::string>& outputs)>;

/// Reads a controller file. Errors (ControllerError) name the file, the line, the key or block
/// and what was expected: unknown or missing keys, malformed numbers and expressions, sizes
/// that do not fit, improper transfer functions, unknown block names, cycles.
ControllerSpec load_controller(const std::filesystem::path& file,
                               const ParameterLookup& model_parameters = {},
                               const PlantLinearisation& plant = {});
/// The `model:` key of a controller file ("" when absent or unreadable), read without
/// evaluating anything: to report a controller meant for another model before its expressions
/// fail on that model's parameters.
std::string controller_model(const std::filesystem::path& file);

/// As load_controller, from text; relative plug-in paths resolve against `base_dir`.
ControllerSpec load_controller_from_string(const std::string& yaml, const std::string& display_name,
                                           const std::filesystem::path& base_dir,
                                           const ParameterLookup& model_parameters = {},
                                           const PlantLinearisation& plant = {});

/// One block given as YAML text (e.g. `{tf: [[{num: [10, 800], den: [1, 8]}]]}`), read as a
/// block of a controller file is (names of other blocks are unknown here). Errors as
/// load_controller, naming `display_name`.
std::shared_ptr<Controller> load_block_from_string(const std::string& yaml,
                                                   const std::string& display_name,
                                                   const std::filesystem::path& base_dir,
                                                   const ParameterLookup& model_parameters = {});

/// The model's linearisation about its nominal configuration at rest (zero inputs), for
/// `linearised:` blocks: what vsim run and vsim linearise pass to load_controller.
PlantLinearisation nominal_linearisation(const core::Model& model);

}  // namespace vsim::controllers
