// Reading YAML nodes with errors that say where and what: one message format for every YAML
// file of vsim,
//   FILE:LINE: key 'a.b': expected X, found Y
// (fail/expected take the key; fail_at/expected_at take any description of the place, for
// readers whose places are not keys, e.g. "block 'K1' (tf) row 2"). The line is the node's, or
// 1 when the node has no position (a missing key). E is the error thrown: a FileError.
#pragma once

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "vsim/files/error.hpp"
#include "vsim/files/text.hpp"

namespace vsim::files {

template <class E = FileError>
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  static int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 1; }

  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& where,
                            const std::string& message) const {
    throw E(file_, line_of(n), where, message);
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& message) const {
    fail_at(n, key.empty() ? "" : "key '" + key + "'", message);
  }
  /// "nothing", "\"text\"", "a list" or "a mapping".
  static std::string found(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsScalar()) return "\"" + escape_text(n.Scalar(), 80) + "\"";
    if (n.IsSequence()) return "a list";
    return "a mapping";
  }
  [[noreturn]] void expected_at(const YAML::Node& n, const std::string& where,
                                const std::string& what) const {
    fail_at(n, where, "expected " + what + ", found " + found(n));
  }
  [[noreturn]] void expected(const YAML::Node& n, const std::string& key,
                             const std::string& what) const {
    fail(n, key, "expected " + what + ", found " + found(n));
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) expected(n, key, "a number");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !is_normal_number(v))
      expected(n, key, number_expected(s));
    return v;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0)) expected(n, key, "a positive number");
    return v;
  }
  double nonnegative(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v < 0) expected(n, key, "a non-negative number");
    return v;
  }
  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) expected(n, key, "a string");
    return n.Scalar();
  }
  /// A key given twice would silently keep one of the values. `where(k)` names key k.
  template <class Where>
  void unique_keys_at(const YAML::Node& n, Where where) const {
    std::map<std::string, int> seen;
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      if (auto it = seen.find(k); it != seen.end())
        fail_at(kv.first, where(k),
                "given twice (first on line " + std::to_string(it->second) + ")");
      seen[k] = kv.first.Mark().line + 1;
    }
  }
  void unique_keys(const YAML::Node& n, const std::string& key) const {
    unique_keys_at(n, [&](const std::string& k) { return "key '" + join(key, k) + "'"; });
  }
  /// A mapping whose keys are all in `allowed` (else "unknown key; expected one of: ..."), each
  /// given once, with every `required` key present.
  void mapping(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed,
               const std::set<std::string>& required = {}) const {
    if (!n.IsMap()) expected(n, key, "a mapping");
    unique_keys(n, key);
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      if (!allowed.count(k))
        fail(kv.first, join(key, escape_text(k, 80)),
             "unknown key; expected one of: " + join_names(allowed));
    }
    for (const auto& r : required)
      if (!n[r]) fail(n, key, "missing required key '" + r + "'");
  }

  /// yaml-cpp's message, but for its depth limit, whose message is "bad file".
  static std::string parser_message(const YAML::ParserException& e) {
    if (dynamic_cast<const YAML::DeepRecursion*>(&e)) return "nested more than 2000 levels deep";
    return e.msg;
  }

  /// Loads a file; a file that cannot be read or parsed is an E naming it (and the line).
  static YAML::Node load_file(const std::string& file, const std::string& what) {
    std::string text;
    try {
      text = read_text_file(file, what);
    } catch (const FileError& e) {
      throw E(e.what());
    }
    try {
      return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw E(file, e.mark.line + 1, "", "malformed YAML: " + parser_message(e));
    }
  }
  /// Parses text; malformed YAML is an E naming `display_name` and the line.
  static YAML::Node load_text(const std::string& text, const std::string& display_name) {
    try {
      return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw E(display_name, e.mark.line + 1, "", "malformed YAML: " + parser_message(e));
    }
  }

  static std::string join(const std::string& key, const std::string& k) {
    return key.empty() ? k : key + "." + k;
  }
  template <class Names>
  static std::string join_names(const Names& names) {
    std::string s;
    for (const auto& a : names) s += (s.empty() ? "" : ", ") + std::string(a);
    return s;
  }

 private:
  std::string file_;
};

}  // namespace vsim::files
