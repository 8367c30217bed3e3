// Placeholder until the plug-in loader (branch `plugins`) lands: this build has no plug-in
// support, and says so.
#include "vsim/controllers/plugin.hpp"

namespace vsim::controllers {

std::unique_ptr<Controller> load_plugin(const std::filesystem::path& library,
                                        const ControllerParameters&, double,
                                        const std::string& where) {
  throw ControllerError(where + ": cannot load the plug-in '" + library.string() +
                        "': this build of vsim has no shared-library plug-in support");
}

}  // namespace vsim::controllers
