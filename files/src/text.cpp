#include "vsim/files/text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vsim::files {

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 when the bytes there are not one
// (overlong forms, surrogates and code points above U+10FFFF are invalid; RFC 3629).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

std::string escape_text(std::string_view text, std::size_t max_length) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (out.size() >= max_length) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else if (c < 0x20 || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (const std::size_t n = utf8_length(text, i); n > 0) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
    ++i;
  }
  return out;
}

bool is_normal_number(double v) {
  return std::isfinite(v) && (v == 0.0 || std::isnormal(v));
}

std::string number_expected(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return "a number";
  if (std::isnan(v)) return "a number";
  if (!std::isfinite(v)) return "a finite number";
  if (!is_normal_number(v)) return "a number that is zero or at least 2.2e-308 in magnitude";
  return "a number";
}

}  // namespace vsim::files

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "vsim/files/error.hpp"

namespace vsim::files {

std::string read_text_file(const std::filesystem::path& path, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string head = path.string() + ": cannot open the " + what + ": ";
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw FileError(head + "it does not exist");
  if (fs::is_directory(st)) throw FileError(head + "it is a directory");
  if (!fs::is_regular_file(st)) throw FileError(head + "it is not a plain file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(head + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FileError(head + "read error");
  return ss.str();
}

}  // namespace vsim::files
