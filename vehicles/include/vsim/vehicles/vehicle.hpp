// Vehicle descriptions: URDF (links, joints, inertials, visuals; parsed with urdfdom) plus vsim
// extension elements in the same file (parameters and parameter sets, points, inputs, struts,
// springs, loads, gravity, outputs). See docs/file-formats.md.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vsim/core/model.hpp"
#include "vsim/files/error.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace vsim::vehicles {

/// A user-facing model-file error; what() names the file, line, element and what was expected.
class LoadError : public files::FileError {
 public:
  using files::FileError::FileError;
};

struct Parameter {
  std::string name, unit, doc;
  double value = 0.0;
  std::string source;  ///< "default", "set <name>", or the override's origin (e.g. "--set ks=1")
  int line = 0;
};

struct ParameterSet {
  std::string name, doc;
  std::vector<std::pair<std::string, std::string>> values;  ///< name, expression
};

/// A parameter override; `origin` says where it came from for messages (empty: "--set").
struct Override {
  std::string name, value;
  std::string origin{};
};

class BuildContext;  // vsim/vehicles/build_context.hpp

/// Reads one vsim element of a model file into the model being built.
using ElementReader = void (*)(BuildContext&, const tinyxml2::XMLElement*);

/// A row of the element table: a vsim element (tag without the "vsim:" prefix), the pass that
/// reads it and its reader. The table also writes the "unknown vsim element; expected one of"
/// message (vehicles/src/element_table.cpp).
struct ElementKind {
  enum class Pass {
    Parameters,    ///< read as a whole by the loader before anything else (no reader)
    Declarations,  ///< points, inputs: before the elements that use them
    Elements,      ///< force elements, constraints, gravity: in file order
    Outputs,       ///< after Model::finalize (outputs name coordinates and quantities)
  };
  std::string tag;
  ElementReader read = nullptr;
  Pass pass = Pass::Elements;
};

struct LoadOptions {
  std::string parameter_set;  ///< empty: defaults only
  /// name=value overrides applied after the parameter set, in order (a later one wins);
  /// values may be expressions of parameters declared before the one they set.
  std::vector<Override> overrides;
  /// A program's own elements, after the built-in ones (docs/extending.md); a tag must be new.
  std::vector<ElementKind> elements{};
  /// Where parameter_set was chosen ("sc.yaml:4: key 'parameter_set'"): an unknown set is
  /// reported there, naming the model file; empty: reported against the model file.
  std::string parameter_set_origin{};
};

/// A URDF <visual> of a link: what the renderer draws for it (not used by the dynamics).
struct Visual {
  enum class Shape { Box, Cylinder, Sphere, Mesh };
  int body = -1;                    ///< body index in the model, -1 for the ground link
  std::string link;                 ///< the URDF link name
  Shape shape = Shape::Box;
  core::Vec3 size = core::Vec3::Zero();  ///< box edge lengths (m)
  double radius = 0.0, length = 0.0;     ///< cylinder (axis along z of `origin`) and sphere
  std::filesystem::path mesh;       ///< resolved mesh file (relative to the model file)
  core::Vec3 scale = core::Vec3::Ones();  ///< mesh scale
  core::Transform origin;           ///< pose of the visual in the link frame
  bool has_color = false;
  double rgba[4] = {0.6, 0.6, 0.6, 1.0};
};

struct Vehicle {
  std::string file;  ///< as given, for messages
  std::unique_ptr<core::Model> model;
  std::vector<Parameter> parameters;
  std::vector<ParameterSet> parameter_sets;
  std::string active_set;
  std::string description;
  std::vector<double> auto_preloads;  ///< preloads chosen for preload="auto" elements, in order
  std::vector<Visual> visuals;  ///< URDF <visual> elements, in file order

  const Parameter* find_parameter(const std::string& name) const;
};

Vehicle load_vehicle(const std::filesystem::path& file, const LoadOptions& options = {});
/// As load_vehicle, from text; `display_name` is used in messages in place of a file name.
Vehicle load_vehicle_from_string(const std::string& xml, const std::string& display_name,
                                 const LoadOptions& options = {});

/// Splits "name=value"; throws LoadError naming `what` (e.g. "--set") when malformed.
std::pair<std::string, std::string> parse_assignment(const std::string& text,
                                                     const std::string& what);

}  // namespace vsim::vehicles
