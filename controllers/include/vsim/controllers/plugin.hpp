// Shared-library controllers (the C ABI of vsim_controller.h). The controller-file reader calls
// load_plugin() for a block {plugin: {library: PATH, parameters: {...}, rate: HZ}}.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "vsim/controllers/controller.hpp"

namespace vsim::controllers {

/// Loads `library` (already resolved against the controller file's folder) and creates its
/// controller with `parameters`; `rate` > 0 (Hz) makes it a sampled controller (zero-order
/// hold, Controller::sample_period() = 1/rate), 0 continuous. `where` ("FILE:LINE: block
/// 'NAME'") prefixes every error. Throws ControllerError (missing symbol, ABI version, ...).
std::unique_ptr<Controller> load_plugin(const std::filesystem::path& library,
                                        const ControllerParameters& parameters, double rate,
                                        const std::string& where);

}  // namespace vsim::controllers
