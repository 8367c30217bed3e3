// libFuzzer target: the model loader (URDF with vsim elements). A LoadError is the expected
// answer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vsim/vehicles/vehicle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    vsim::vehicles::load_vehicle_from_string(text, "fuzz.urdf");
  } catch (const vsim::files::FileError&) {
  }
  return 0;
}
