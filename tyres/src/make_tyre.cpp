// make_tyre: a built-in characteristic by name, or a .tir property file by path.
#include <memory>
#include <stdexcept>
#include <string>

#include "vsim/tyres/mf1987.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::tyres {

std::unique_ptr<TyreModel> make_tyre(const std::string& name_or_path) {
  if (name_or_path == "mf1987") return std::make_unique<MagicFormula1987>();
  throw std::runtime_error("unknown tyre '" + name_or_path +
                           "': expected the built-in 'mf1987' (tyre property files are not "
                           "supported yet)");
}

}  // namespace vsim::tyres
