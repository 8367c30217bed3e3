// libFuzzer target: the controller-file reader (blocks, parameters, expressions). A
// ControllerError is the expected answer. Plug-in paths resolve against a directory that does
// not exist, so no library is loaded.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vsim/controllers/controller_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("plugin") != std::string::npos) return 0;  // would dlopen what it names
  try {
    vsim::controllers::load_controller_from_string(text, "fuzz.yaml", "/nonexistent");
  } catch (const vsim::files::FileError&) {
  }
  return 0;
}
