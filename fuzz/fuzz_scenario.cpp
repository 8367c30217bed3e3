// libFuzzer target: the scenario reader (YAML). A ScenarioError is the expected answer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vsim/scenarios/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    vsim::scenarios::load_scenario_from_string(text, "fuzz.yaml", "/nonexistent");
  } catch (const vsim::files::FileError&) {
  }
  return 0;
}
