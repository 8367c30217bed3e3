// The element table: every vsim element of a model file, the pass that reads it and its
// reader. The loader dispatches through it, and it writes the "unknown vsim element; expected
// one of ..." message that docs/file-formats.md quotes (tests/vehicles keeps the two equal).
#include "readers.hpp"

namespace vsim::vehicles {

const std::vector<ElementKind>& builtin_element_kinds() {
  using Pass = ElementKind::Pass;
  static const std::vector<ElementKind> kinds = {
      {"parameter", nullptr, Pass::Parameters},
      {"parameter_set", nullptr, Pass::Parameters},
      {"point", read_point, Pass::Declarations},
      {"input", read_input, Pass::Declarations},
      {"strut", read_strut, Pass::Elements},
      {"spring", read_spring, Pass::Elements},
      {"line_force", read_line_force, Pass::Elements},
      {"moment", read_moment, Pass::Elements},
      {"loop", read_loop, Pass::Elements},
      {"rolling", read_rolling, Pass::Elements},
      {"speed_constraint", read_speed_constraint, Pass::Elements},
      {"tyre", read_tyre, Pass::Elements},
      {"wheel_torque", read_wheel_torque, Pass::Elements},
      {"gravity", read_gravity, Pass::Elements},
      {"output", read_output, Pass::Outputs},
      {"description", read_description, Pass::Declarations}};
  return kinds;
}

const ElementKind* find_element_kind(const LoadOptions& options, const std::string& tag) {
  for (const auto& k : builtin_element_kinds())
    if (tag == k.tag) return &k;
  for (const auto& k : options.elements)
    if (tag == k.tag) return &k;
  return nullptr;
}

std::string element_kind_list(const LoadOptions& options) {
  std::string list;
  auto add = [&](const ElementKind& k) { list += (list.empty() ? "vsim:" : ", vsim:") + k.tag; };
  for (const auto& k : builtin_element_kinds()) add(k);
  for (const auto& k : options.elements) add(k);
  return list;
}

}  // namespace vsim::vehicles
