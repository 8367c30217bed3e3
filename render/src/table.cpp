#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "vsim/render/image.hpp"
#include "vsim/render/table.hpp"

namespace vsim::render {

int Table::find(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

namespace {
// The pair of rows bracketing t and the weight of the second.
void bracket(const Table& tab, double t, std::size_t& i, double& w) {
  const auto& r = tab.rows;
  if (t <= r.front()[0]) {
    i = 0, w = 0.0;
    return;
  }
  if (t >= r.back()[0]) {
    i = r.size() - 1, w = 0.0;
    return;
  }
  const auto it = std::upper_bound(r.begin(), r.end(), t,
                                   [](double x, const std::vector<double>& row) { return x < row[0]; });
  i = static_cast<std::size_t>(it - r.begin()) - 1;
  const double dt = r[i + 1][0] - r[i][0];
  w = dt > 0 ? (t - r[i][0]) / dt : 1.0;
}
}  // namespace

double Table::at(int c, double t) const {
  std::size_t i;
  double w;
  bracket(*this, t, i, w);
  const auto cc = static_cast<std::size_t>(c);
  return w == 0.0 ? rows[i][cc] : (1 - w) * rows[i][cc] + w * rows[i + 1][cc];
}

std::vector<double> Table::row_at(double t) const {
  std::size_t i;
  double w;
  bracket(*this, t, i, w);
  std::vector<double> out = rows[i];
  if (w != 0.0)
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = (1 - w) * rows[i][c] + w * rows[i + 1][c];
  return out;
}

Table read_table(const std::filesystem::path& file, const std::string& first) {
  std::ifstream in(file);
  if (!in) throw RenderError(file.string() + ": cannot open (expected a CSV file written by vsim run)");
  Table t;
  t.file = file;
  std::string line;
  if (!std::getline(in, line) || line.rfind(first, 0) != 0)
    throw RenderError(file.string() + ":1: expected a header line starting with '" + first + "'");
  std::size_t a = 0;
  while (true) {
    const auto b = line.find(',', a);
    t.columns.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::vector<double> row;
    const char* p = line.c_str();
    while (true) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(p, &end);
      if (end == p || !std::isfinite(v))
        throw RenderError(file.string() + ":" + std::to_string(n) + ": expected a number in column " +
                          std::to_string(row.size() + 1));
      row.push_back(v);
      if (*end == ',') p = end + 1;
      else if (*end == '\0' || *end == '\r') break;
      else
        throw RenderError(file.string() + ":" + std::to_string(n) + ": expected ',' after a number");
    }
    if (row.size() != t.columns.size())
      throw RenderError(file.string() + ":" + std::to_string(n) + ": expected " +
                        std::to_string(t.columns.size()) + " values, found " +
                        std::to_string(row.size()));
    if (!t.rows.empty() && row[0] < t.rows.back()[0])
      throw RenderError(file.string() + ":" + std::to_string(n) + ": time goes backwards");
    t.rows.push_back(std::move(row));
  }
  if (t.rows.empty()) throw RenderError(file.string() + ": no data rows");
  return t;
}

}  // namespace vsim::render
