// The TNO/TYDEX tyre property file (.tir) as text: [SECTION] headers and KEY = value lines.
// This layer knows the syntax only; which keys a Magic Formula tyre uses is magic_formula.hpp.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vsim::tyres {

/// One KEY = value line. A quoted value ('...' or "...") is a string; anything else is kept as
/// its text and read as a number when a number is asked for.
struct TirEntry {
  std::string key;   // as written (keys compare case-insensitively)
  std::string text;  // the value without quotes
  bool quoted = false;
  int line = 0;
};

/// A row of a table section ([SHAPE], [DEFLECTION_LOAD_CURVE] ...): its numbers, or for a
/// '{...}' header row none (the text is kept).
struct TirRow {
  int line = 0;
  std::string text;
  std::vector<double> values;
};

struct TirSection {
  std::string name;  // upper case, without brackets
  int line = 0;      // of the header
  std::vector<TirEntry> entries;
  /// A table section: rows of numbers (after an optional '{col col}' header) instead of
  /// KEY = value lines.
  bool table = false;
  std::vector<TirRow> rows;
  /// The entry with this key (case-insensitive), or nullptr.
  const TirEntry* find(std::string_view key) const;
};

/// A parsed file. Syntax rules (docs/file-formats.md): '$' and '!' start a comment outside
/// quotes; blank lines are ignored; nothing but comments before the first section; a key is
/// a letter or '_' followed by letters, digits and '_'; a key may appear once per section and
/// a section once per file. A section whose first line is a '{...}' header or a row of
/// numbers ([SHAPE], [DEFLECTION_LOAD_CURVE], [BOTTOMING_CURVE] ...) is a table.
struct TirFile {
  std::string path;
  std::vector<TirSection> sections;
  /// Syntax problems, each "path:line: what" (parsing goes on past them, so that all of a
  /// file's problems are reported in one run).
  std::vector<std::string> errors;
  const TirSection* section(std::string_view name) const;

  /// "path:line: " for messages.
  std::string where(int line) const;
  /// The number of an entry; throws "path:line: key 'K' in [S]: expected a number, found 'x'".
  double number(const TirSection& s, const TirEntry& e) const;
};

/// Parses .tir text; `path` is only used in messages. Malformed lines are recorded in
/// TirFile::errors (the Magic Formula reader reports them with its own findings).
TirFile parse_tir(std::string_view text, const std::string& path);
/// Reads and parses a file; a file that cannot be opened is an error naming it.
TirFile read_tir(const std::string& path);

}  // namespace vsim::tyres
