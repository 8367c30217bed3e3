// The rooms of the model loader: one reader per element family, each in its own source file,
// registered in the element table (element_table.cpp). loader.cpp orders the passes.
#pragma once

#include <string>
#include <vector>

#include <tinyxml2.h>

#include "vsim/vehicles/build_context.hpp"

namespace vsim::vehicles {

using tinyxml2::XMLElement;

/// The child elements of `parent` (named `name`, or all), in file order.
inline std::vector<const XMLElement*> children(const XMLElement* parent,
                                               const char* name = nullptr) {
  std::vector<const XMLElement*> out;
  for (auto* c = parent->FirstChildElement(name); c; c = c->NextSiblingElement(name))
    out.push_back(c);
  return out;
}

// element_table.cpp: every vsim element of a model file, in the order the "expected one of"
// message lists them; the program's own (LoadOptions::elements) after the built-in ones.
const std::vector<ElementKind>& builtin_element_kinds();
const ElementKind* find_element_kind(const LoadOptions& options, const std::string& tag);
/// "vsim:parameter, vsim:parameter_set, ...": the list the unknown-element error gives.
std::string element_kind_list(const LoadOptions& options);

// parameters.cpp: vsim:parameter and vsim:parameter_set, then ${...} in every attribute.
void read_parameters(BuildContext& ctx, const XMLElement* robot);
void substitute_parameters(BuildContext& ctx, XMLElement* robot);

// urdf_tree.cpp: the URDF links and joints (checked, then parsed by urdfdom) as the body tree,
// and the links' visuals.
void read_urdf_tree(BuildContext& ctx, const XMLElement* robot, const tinyxml2::XMLDocument& doc);

// element_readers.cpp
void read_point(BuildContext& ctx, const XMLElement* e);
void read_input(BuildContext& ctx, const XMLElement* e);
void read_description(BuildContext& ctx, const XMLElement* e);
void read_strut(BuildContext& ctx, const XMLElement* e);
void read_spring(BuildContext& ctx, const XMLElement* e);
void read_line_force(BuildContext& ctx, const XMLElement* e);
void read_moment(BuildContext& ctx, const XMLElement* e);
void read_gravity(BuildContext& ctx, const XMLElement* e);

// tyre_readers.cpp
void read_tyre(BuildContext& ctx, const XMLElement* e);
void read_wheel_torque(BuildContext& ctx, const XMLElement* e);

// constraint_readers.cpp
void read_loop(BuildContext& ctx, const XMLElement* e);
void read_rolling(BuildContext& ctx, const XMLElement* e);
void read_speed_constraint(BuildContext& ctx, const XMLElement* e);

// output_readers.cpp
void read_output(BuildContext& ctx, const XMLElement* e);

}  // namespace vsim::vehicles
