// The fields of one line of results.csv (RFC 4180 quoting), shared by the sweep's runner and
// its plots.
#pragma once

#include <string>
#include <vector>

namespace vsim::scenarios::detail {

inline std::vector<std::string> csv_split(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"')
        f += '"', ++i;
      else if (ch == '"')
        quoted = false;
      else
        f += ch;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.push_back(f);
      f.clear();
    } else {
      f += ch;
    }
  }
  out.push_back(f);
  return out;
}

}  // namespace vsim::scenarios::detail
