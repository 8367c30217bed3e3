// The model loader's front end: parse the XML, then the passes in order, each through the
// element table (element_table.cpp) and the readers in their rooms (readers.hpp):
//   1. parameters and parameter sets, then ${...} substituted in every attribute;
//   2. the URDF tree (links, joints, visuals);
//   3. declarations (points, inputs), then the elements in file order;
//   4. Model::finalize (its errors mapped to the element's line), preferred dependents,
//      preload="auto";
//   5. outputs, which name coordinates and element quantities that now exist.
#include <fstream>
#include <sstream>

#include "readers.hpp"
#include "vsim/files/text.hpp"

namespace vsim::vehicles {
namespace {

constexpr std::string_view kPrefix = "vsim:";

bool is_vsim(const XMLElement* e) {
  return std::string_view(e->Name()).starts_with(kPrefix);
}

std::string tag_of(const XMLElement* e) {
  return std::string(std::string_view(e->Name()).substr(kPrefix.size()));
}

// vsim elements belong directly under <robot> (vsim:set under vsim:parameter_set); anywhere
// else they would be silently ignored, so they are errors.
void check_placement(const BuildContext& ctx, const XMLElement* e, bool top) {
  for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string n = c->Name();
    const bool ok = top || (n == "vsim:set" && std::string(e->Name()) == "vsim:parameter_set");
    if (is_vsim(c) && !ok)
      ctx.reader(c).fail(
          "vsim elements must be direct children of <robot>" +
          std::string(n == "vsim:set" ? " (vsim:set belongs in a vsim:parameter_set)" : ""));
    if (top && n == "vsim:set") ctx.reader(c).fail("vsim:set belongs inside a vsim:parameter_set");
    check_placement(ctx, c, false);
  }
}

void check_extra_kinds(const LoadOptions& options) {
  for (std::size_t i = 0; i < options.elements.size(); ++i) {
    const auto& k = options.elements[i];
    if (!k.read || k.pass == ElementKind::Pass::Parameters)
      throw LoadError("LoadOptions::elements: 'vsim:" + k.tag +
                      "' needs a reader in the Declarations, Elements or Outputs pass");
    if (find_element_kind(options, k.tag) != &k)
      throw LoadError("LoadOptions::elements: 'vsim:" + k.tag + "' is already an element");
  }
}

// Runs the readers of one pass over the vsim children of <robot>, in file order.
void read_pass(BuildContext& ctx, const XMLElement* robot, ElementKind::Pass pass) {
  for (auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (!is_vsim(e)) continue;  // URDF, read by urdfdom
    const ElementKind* kind = find_element_kind(ctx.options(), tag_of(e));
    if (!kind && pass == ElementKind::Pass::Elements)
      ctx.reader(e).fail("unknown vsim element; expected one of " +
                         element_kind_list(ctx.options()));
    if (kind && kind->pass == pass) kind->read(ctx, e);
  }
}

Vehicle build(const std::string& file, const LoadOptions& options, const std::string& xml) {
  check_extra_kinds(options);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw LoadError(file + ":" + std::to_string(doc.ErrorLineNum()) +
                    ": malformed XML: " + (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw LoadError(file + ":" + std::to_string(robot ? robot->GetLineNum() : 1) +
                    ": expected the root element <robot>");
  BuildContext ctx(file, options);
  ctx.vehicle.file = file;
  ctx.vehicle.model = std::make_unique<core::Model>();
  ctx.model().name = robot->Attribute("name") ? robot->Attribute("name") : "";

  check_placement(ctx, robot, true);
  for (const char* single : {"vsim:gravity", "vsim:description"}) {
    const XMLElement* first = robot->FirstChildElement(single);
    if (first && first->NextSiblingElement(single))
      ctx.reader(first->NextSiblingElement(single)).fail("may appear only once per model");
  }
  read_parameters(ctx, robot);
  substitute_parameters(ctx, robot);
  read_urdf_tree(ctx, robot, doc);
  read_pass(ctx, robot, ElementKind::Pass::Declarations);
  read_pass(ctx, robot, ElementKind::Pass::Elements);
  try {
    ctx.model().finalize();
  } catch (const core::Error& err) {
    throw LoadError(file + ctx.where_of(err) + ": " + err.what());
  }
  ctx.resolve_dependents();
  ctx.choose_auto_preloads();
  read_pass(ctx, robot, ElementKind::Pass::Outputs);
  return std::move(ctx.vehicle);
}

}  // namespace

const Parameter* Vehicle::find_parameter(const std::string& name) const {
  for (const auto& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

Vehicle load_vehicle_from_string(const std::string& xml, const std::string& display_name,
                                 const LoadOptions& options) {
  return build(display_name, options, xml);
}

Vehicle load_vehicle(const std::filesystem::path& file, const LoadOptions& options) {
  std::string text;
  try {
    text = files::read_text_file(file, "model file");
  } catch (const files::FileError& e) {
    throw LoadError(e.what());
  }
  return load_vehicle_from_string(text, file.string(), options);
}

}  // namespace vsim::vehicles
