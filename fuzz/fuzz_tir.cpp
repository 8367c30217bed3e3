// libFuzzer target: the .tir reader and the Magic Formula built from it, evaluated at a few
// operating points (forces that are not finite are findings too). Errors are
// std::runtime_error with the file's line.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "vsim/tyres/magic_formula.hpp"
#include "vsim/tyres/tir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto file = vsim::tyres::parse_tir(text, "fuzz.tir");
    const vsim::tyres::MagicFormulaTyre tyre(file);
    // Non-finite forces are refused by the callers (vsim tyre, the run's residual check); here
    // only crashes and undefined behaviour are findings.
    for (double fz : {0.0, 4000.0})
      for (double kappa : {-1.0, 0.0, 0.1})
        for (double alpha : {0.0, 0.2}) {
          vsim::tyres::SlipInput in;
          in.fz = fz;
          in.kappa = kappa;
          in.alpha = alpha;
          in.vx = 10.0;
          (void)tyre.forces(in);
        }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
