// make_tyre: a built-in characteristic by name, or a .tir property file by path.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "vsim/tyres/magic_formula.hpp"
#include "vsim/tyres/mf1987.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::tyres {

std::unique_ptr<TyreModel> make_tyre(const std::string& name_or_path, const TyreOptions& options) {
  if (name_or_path == "mf1987") {
    const TyreOptions d;
    if (options.equations != d.equations || !options.alpha_star.empty() ||
        options.limits != d.limits || options.pressure != 0.0 || options.turn_slip)
      throw std::runtime_error(
          "tyre 'mf1987': the options equations, alpha_star, limits, pressure and turn_slip "
          "apply to .tir Magic Formula tyres only");
    return std::make_unique<MagicFormula1987>();
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_path, ec))
    throw std::runtime_error("unknown tyre '" + name_or_path +
                             "': expected the built-in 'mf1987' or the path of a .tir file "
                             "(no such file)");
  return load_tir_tyre(name_or_path, options);
}

}  // namespace vsim::tyres
