// Numeric CSV tables as vsim run writes them (timeseries.csv, states.csv), and linear
// interpolation of their rows in time for frames between output rows.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsim::render {

struct Table {
  std::filesystem::path file;
  std::vector<std::string> columns;         ///< header names; column 0 is "time"
  std::vector<std::vector<double>> rows;    ///< each of columns.size() values

  /// Index of a column, or -1.
  int find(const std::string& name) const;
  /// Column `c` linearly interpolated at time t (clamped to the first and last rows).
  double at(int c, double t) const;
  /// Every column at time t.
  std::vector<double> row_at(double t) const;
  double duration() const { return rows.empty() ? 0.0 : rows.back()[0]; }
};

/// Reads a CSV with a header line and numeric rows; errors name the file and line.
/// `first`: the expected name of the first column (the x axis).
Table read_table(const std::filesystem::path& file, const std::string& first = "time");

}  // namespace vsim::render
