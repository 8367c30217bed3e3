// libFuzzer target: the ${...} expression evaluator (model attributes, --set, parameters:).
// An ExpressionError is the expected answer to bad input; anything else (a crash, a sanitizer
// report, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vsim/files/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const vsim::files::NameLookup lookup = [](const std::string& n) -> std::optional<double> {
    if (n == "a") return 2.0;
    if (n == "big") return 1e300;
    return std::nullopt;
  };
  try {
    vsim::files::evaluate_expression(text, lookup);
  } catch (const vsim::files::ExpressionError&) {
  }
  try {
    vsim::files::substitute_expressions(text, lookup);
  } catch (const vsim::files::ExpressionError&) {
  }
  return 0;
}
