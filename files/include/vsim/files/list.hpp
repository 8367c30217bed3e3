// Comma-separated lists of names, as options (--inputs a,b) and file values give them.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace vsim::files {

/// "a,b,c" -> {a, b, c}; empty items are dropped ("a,,b" and "a,b," are {a, b}).
inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace vsim::files
