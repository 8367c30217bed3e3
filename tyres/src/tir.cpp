// The .tir syntax: sections, KEY = value lines, comments, quoted strings.
#include "vsim/tyres/tir.hpp"

#include "vsim/files/error.hpp"
#include "vsim/files/text.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vsim::tyres {
namespace {

std::string upper(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

bool iequal(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) ==
                  std::toupper(static_cast<unsigned char>(y));
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// Sections that hold tables rather than KEY = value lines (others are recognised by their
// first line: a '{...}' header or a number).
bool is_table_section(std::string_view name) {
  return name == "SHAPE" || name == "DEFLECTION_LOAD_CURVE" || name == "BOTTOMING_CURVE";
}

bool looks_like_row(std::string_view line) {
  const char c = line.front();
  return c == '{' || c == '-' || c == '+' || c == '.' ||
         std::isdigit(static_cast<unsigned char>(c));
}

// The numbers of a table row, or nullopt-like false when one is not a number.
bool row_numbers(std::string_view line, std::vector<double>& out) {
  std::string s(line);
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  for (std::string tok; in >> tok;) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size() || errno != 0 || !std::isfinite(v)) return false;
    out.push_back(v);
  }
  return !out.empty();
}

}  // namespace

const TirEntry* TirSection::find(std::string_view key) const {
  for (const auto& e : entries)
    if (iequal(e.key, key)) return &e;
  return nullptr;
}

const TirSection* TirFile::section(std::string_view name) const {
  for (const auto& s : sections)
    if (iequal(s.name, name)) return &s;
  return nullptr;
}

std::string TirFile::where(int line) const {
  return path + ":" + std::to_string(line) + ": ";
}

double TirFile::number(const TirSection& s, const TirEntry& e) const {
  const std::string& t = e.text;
  if (!e.quoted && !t.empty()) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() + t.size() && errno == 0 && std::isfinite(v)) return v;
  }
  throw std::runtime_error(where(e.line) + "key '" + e.key + "' in [" + s.name +
                           "]: expected a number, found '" + t + "'");
}

TirFile parse_tir(std::string_view text, const std::string& path) {
  TirFile f;
  f.path = path;
  TirSection* current = nullptr;
  bool skipping = false, in_block = false;
  int lineno = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view raw =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++lineno;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    bool failed = false;
    const auto fail = [&](const std::string& what) {
      f.errors.push_back(f.where(lineno) + what);
      failed = true;
    };

    // Cut the comment ('$' or '!' outside quotes) and note where a quoted value lies.
    std::string_view line = raw;
    char quote = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '$' || c == '!') {
        line = raw.substr(0, i);
        break;
      }
    }
    line = trim(line);
    if (line.empty()) continue;

    if (line.front() == '[') {
      const std::string_view name =
          line.back() == ']' ? trim(line.substr(1, line.size() - 2)) : std::string_view{};
      if (!is_identifier(name)) {
        fail("malformed section header '" + std::string(line) + "': expected [SECTION_NAME]");
        current = nullptr;
        skipping = true;  // the lines up to the next header belong to no section
        continue;
      }
      skipping = in_block = false;
      bool twice = false;
      for (const auto& s : f.sections)
        if (iequal(s.name, name)) {
          fail("section [" + upper(name) + "] given twice (first at line " +
               std::to_string(s.line) + ")");
          twice = true;
        }
      f.sections.push_back({upper(name), lineno, {}, is_table_section(upper(name)), {}});
      if (twice) f.sections.back().name += "#" + std::to_string(lineno);  // kept apart
      current = &f.sections.back();
      continue;
    }
    if (!current) {
      if (!skipping) fail("'" + std::string(line) + "' before the first [SECTION] header");
      continue;
    }
    // An Adams sub-block "(COMMENTS)" with a '{...}' header and quoted rows: skipped.
    if (line.front() == '(' && line.back() == ')') {
      in_block = true;
      continue;
    }
    if (in_block && (line.front() == '{' || line.front() == '\'' || line.front() == '"')) continue;
    in_block = false;
    // A table: its first line decides (a '{...}' header or a number), or its name.
    if (current->entries.empty() && current->rows.empty() && looks_like_row(line))
      current->table = true;
    if (current->table) {
      TirRow row{lineno, std::string(line), {}};
      if (line.front() != '{' && !row_numbers(line, row.values))
        fail("malformed row '" + std::string(line) + "' in the table [" + current->name +
             "]: expected numbers");
      current->rows.push_back(std::move(row));
      continue;
    }

    const std::size_t eq = line.find('=');
    const std::string_view key = trim(line.substr(0, eq == std::string_view::npos ? 0 : eq));
    if (eq == std::string_view::npos || !is_identifier(key)) {
      fail("malformed line '" + std::string(line) + "' in [" + current->name +
           "]: expected KEY = value");
      continue;
    }
    const std::string k(key);
    std::string_view value = trim(line.substr(eq + 1));
    TirEntry e{k, {}, false, lineno};
    if (value.empty()) {
      fail("key '" + k + "' in [" + current->name + "]: the value is missing");
      continue;
    }
    if (value.front() == '\'' || value.front() == '"') {
      const std::size_t close = value.find(value.front(), 1);
      if (close == std::string_view::npos) {
        fail("key '" + k + "' in [" + current->name + "]: unterminated quoted string");
        continue;
      }
      if (!trim(value.substr(close + 1)).empty())
        fail("key '" + k + "' in [" + current->name + "]: unexpected text after the quoted value");
      e.text = std::string(value.substr(1, close - 1));
      e.quoted = true;
    } else {
      if (std::any_of(value.begin(), value.end(),
                      [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
        fail("key '" + k + "' in [" + current->name + "]: expected one value, found '" +
             std::string(value) + "'");
      e.text = std::string(value);
    }
    if (failed) continue;
    if (const TirEntry* prev = current->find(k)) {
      fail("key '" + k + "' in [" + current->name + "] given twice (first at line " +
           std::to_string(prev->line) + ")");
      continue;
    }
    current->entries.push_back(std::move(e));
  }
  return f;
}

TirFile read_tir(const std::string& path) {
  std::string text;
  try {
    text = files::read_text_file(path, "tyre property file");
  } catch (const files::FileError& e) {
    throw std::runtime_error(e.what());
  }
  return parse_tir(text, path);
}

}  // namespace vsim::tyres
