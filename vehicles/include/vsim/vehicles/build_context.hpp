// The loader's rooms (docs/extending.md, "A force element"). The model loader reads a file in
// passes; each vsim element is read by the reader its row of the element table names
// (vehicles/src/element_table.cpp, or LoadOptions::elements for a program's own elements).
// A reader turns one element into parts of the core::Model being built, through the
// BuildContext that all readers share: the model, the names declared so far, and where in the
// file each part came from, so that an error found later (core's Model::finalize) still names
// its line.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <tinyxml2.h>

#include "vsim/core/element.hpp"
#include "vsim/files/xml_reader.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::vehicles {

/// Attribute access with errors "FILE:LINE: <vsim:tag name="...">: ...".
using Reader = files::XmlReader<LoadError>;

class BuildContext {
 public:
  BuildContext(std::string file, const LoadOptions& options)
      : file_(std::move(file)), options_(options) {}
  BuildContext(const BuildContext&) = delete;
  BuildContext& operator=(const BuildContext&) = delete;

  const std::string& file() const { return file_; }
  const LoadOptions& options() const { return options_; }
  core::Model& model() { return *vehicle.model; }
  const core::Model& model() const { return *vehicle.model; }
  Reader reader(const tinyxml2::XMLElement* e) const { return Reader(file_, e); }

  // --- references by name; each fails naming what exists ---------------------------------
  /// The body of the link named by `attr` (-1: the ground link).
  int link_body(const Reader& r, const char* attr) const;
  /// The vsim:point named by `attr`.
  int point_ref(const Reader& r, const char* attr) const;
  /// The vsim:input named by `attr`; -1 when the attribute is absent.
  int input_ref(const Reader& r, const char* attr) const;
  std::vector<std::string> link_names() const;

  // --- what an element reader adds --------------------------------------------------------
  /// The element's `name`, checked unique among elements and constraints.
  std::string element_name(const Reader& r);
  /// Claims a name the reader made up (e.g. "tyre.no_slip"); fails if it is taken.
  void claim_name(const Reader& r, const std::string& name);
  /// As element_name, for a constraint; records its line for core's errors.
  std::string constraint_name(const Reader& r);
  /// Records the line of a constraint whose name the reader made up (e.g. "tyre.no_slip").
  void add_constraint_line(const Reader& r, const std::string& name);
  /// Appends a force element to the model and records its line for core's errors.
  void add_element(const Reader& r, std::unique_ptr<core::ForceElement> element);
  /// The `preload` attribute: a number (default 0) or "auto", which lets the loader choose it
  /// after finalize so that the nominal geometry is in equilibrium. Call it before add_element
  /// of the element it belongs to.
  double read_preload(const Reader& r);
  /// `dependent="coord_a coord_b"`: coordinates a constraint prefers to make dependent,
  /// resolved after finalize (when the coordinates have indices). `index` into the model's
  /// position_constraints (position) or speed_constraints.
  void read_dependents(const Reader& r, bool position, int index);
  /// The same for coordinates the reader chose itself (a rolling wheel's own spin).
  void add_dependents(const Reader& r, bool position, int index, std::vector<std::string> coords,
                      const std::string& element);

  // --- used by the loader between passes --------------------------------------------------
  /// ":LINE: <tag name="...">" of the part of the model a core error is about ("" when the
  /// error is about the model as a whole).
  std::string where_of(const core::Error& err) const;
  /// Turns the recorded dependent="..." names into coordinate indices (after finalize).
  void resolve_dependents();
  /// preload="auto": the preloads that put the nominal geometry in equilibrium.
  void choose_auto_preloads();

  // --- what the loader's passes fill in ---------------------------------------------------
  Vehicle vehicle;                                   ///< the result
  std::map<std::string, double> parameter_values;    ///< ${name} -> value
  std::string ground;                                ///< the root link
  std::map<std::string, int> body_of;                ///< link -> body (-1 for the ground)
  std::map<std::string, int> link_line, joint_line;  ///< name -> line in the file

 private:
  struct PendingDependent {
    bool position;
    int index;
    std::vector<std::string> names;
    int line;
    std::string tag, element;
  };
  std::string file_;
  const LoadOptions& options_;
  std::set<std::string> element_names_;
  std::vector<std::pair<int, std::string>> element_line_;               // line, tag
  std::map<std::string, std::pair<int, std::string>> constraint_line_;  // name -> line, tag
  std::vector<int> auto_preload_, auto_preload_line_;                   // element, line
  std::vector<PendingDependent> pending_dependents_;
};

}  // namespace vsim::vehicles
