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

namespace vsim::vehicles {

/// A user-facing model-file error; what() names the file, line, element and what was expected.
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

struct LoadOptions {
  std::string parameter_set;  ///< empty: defaults only
  /// name=value overrides applied after the parameter set, in order (a later one wins);
  /// values may be expressions of parameters declared before the one they set.
  std::vector<Override> overrides;
};

struct Vehicle {
  std::string file;  ///< as given, for messages
  std::unique_ptr<core::Model> model;
  std::vector<Parameter> parameters;
  std::vector<ParameterSet> parameter_sets;
  std::string active_set;
  std::string description;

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
