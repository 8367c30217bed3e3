// Reading attributes of XML elements (model files) with errors of the form
//   FILE:LINE: <vsim:strut name="s">: attribute 'stiffness': expected ..., found "..."
// the XML counterpart of YamlReader (compare Drake's detail_tinyxml2_diagnostic.h). E is the
// error thrown: a FileError.
#pragma once

#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>

#include <tinyxml2.h>
#include <Eigen/Core>

#include "vsim/files/error.hpp"
#include "vsim/files/expression.hpp"
#include "vsim/files/text.hpp"

namespace vsim::files {

template <class E = FileError>
class XmlReader {
 public:
  XmlReader(const std::string& file, const tinyxml2::XMLElement* e) : file_(file), e_(e) {}

  /// "<tag name="...">", how messages name an element.
  static std::string describe(const tinyxml2::XMLElement* e) {
    std::string s = "<" + std::string(e->Name());
    if (const char* n = e->Attribute("name")) s += " name=\"" + escape_text(n, 80) + "\"";
    return s + ">";
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw E(file_, e_->GetLineNum(), describe(e_), message);
  }
  [[noreturn]] void fail_attr(const char* attr, const std::string& expected) const {
    const char* v = e_->Attribute(attr);
    fail("attribute '" + std::string(attr) + "': expected " + expected +
         (v ? ", found \"" + escape_text(v, 80) + "\"" : ", but it is missing"));
  }

  /// Every attribute must be one of `allowed`: a misspelt attribute would otherwise be ignored.
  void allow(std::initializer_list<const char*> allowed) const {
    for (auto* a = e_->FirstAttribute(); a; a = a->Next()) {
      bool ok = false;
      for (const char* x : allowed) ok = ok || std::string(a->Name()) == x;
      if (ok) continue;
      std::string list;
      for (const char* x : allowed) list += (list.empty() ? "" : ", ") + std::string(x);
      fail("unknown attribute '" + std::string(a->Name()) + "'; expected one of: " + list);
    }
  }
  bool has(const char* attr) const { return e_->Attribute(attr) != nullptr; }
  std::string str(const char* attr) const {
    const char* v = e_->Attribute(attr);
    if (!v || !*v) fail_attr(attr, "a value");
    return v;
  }
  std::string str(const char* attr, const std::string& dflt) const {
    const char* v = e_->Attribute(attr);
    return v ? std::string(v) : dflt;
  }
  double number(const char* attr) const {
    if (!has(attr)) fail_attr(attr, "a number");
    auto v = parse_number(e_->Attribute(attr));
    if (!v) fail_attr(attr, number_expected(e_->Attribute(attr)));
    return *v;
  }
  double number(const char* attr, double dflt) const { return has(attr) ? number(attr) : dflt; }
  double nonnegative(const char* attr, std::optional<double> dflt = std::nullopt) const {
    if (!has(attr) && dflt) return *dflt;
    const double v = number(attr);
    if (v < 0) fail_attr(attr, "a non-negative number");
    return v;
  }
  double positive(const char* attr, std::optional<double> dflt = std::nullopt) const {
    if (!has(attr) && dflt) return *dflt;
    const double v = number(attr);
    if (!(v > 0)) fail_attr(attr, "a positive number");
    return v;
  }
  Eigen::Vector3d vec3(const char* attr, std::optional<Eigen::Vector3d> dflt = std::nullopt) const {
    if (!has(attr)) {
      if (dflt) return *dflt;
      fail_attr(attr, "three numbers \"x y z\"");
    }
    std::istringstream is(e_->Attribute(attr));
    std::string a, b, c, extra;
    is >> a >> b >> c;
    if (is >> extra || c.empty()) fail_attr(attr, "three numbers \"x y z\"");
    auto x = parse_number(a), y = parse_number(b), z = parse_number(c);
    if (!x || !y || !z) fail_attr(attr, "three numbers \"x y z\"");
    return {*x, *y, *z};
  }
  Eigen::Vector3d unit_vector(const char* attr,
                              std::optional<Eigen::Vector3d> dflt = std::nullopt) const {
    const Eigen::Vector3d v = vec3(attr, dflt);
    if (v.norm() < 1e-12) fail_attr(attr, "a non-zero direction");
    return v.normalized();
  }
  bool boolean(const char* attr, bool dflt) const {
    if (!has(attr)) return dflt;
    const std::string v = e_->Attribute(attr);
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    fail_attr(attr, "true or false");
  }
  template <class Names>
  [[noreturn]] void fail_name(const char* attr, const std::string& kind, const Names& known) const {
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    fail_attr(attr,
              "the name of a declared " + kind + (list.empty() ? "" : " (one of: " + list + ")"));
  }
  int line() const { return e_->GetLineNum(); }
  std::string tag() const { return e_->Name(); }

 private:
  const std::string& file_;
  const tinyxml2::XMLElement* e_;
};

}  // namespace vsim::files
