// Reads a vsim timeseries.csv (header row of names, then numeric rows).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vsim::testing {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw std::out_of_range("no column " + name);
  }
};

inline Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Csv c;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream hs(line);
  while (std::getline(hs, cell, ',')) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> row;
    while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() != c.header.size()) throw std::runtime_error("ragged row in " + path);
    c.rows.push_back(std::move(row));
  }
  return c;
}

}  // namespace vsim::testing

namespace vsim::testing {

/// A CSV matrix with a header row of column names and a first column of row names.
struct NamedCsv {
  std::vector<std::string> col_names, row_names;
  Eigen::MatrixXd values;
};

inline NamedCsv read_csv_named(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  NamedCsv c;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream hs(line);
  std::getline(hs, cell, ',');  // corner
  while (std::getline(hs, cell, ',')) c.col_names.push_back(cell);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::getline(ls, cell, ',');
    c.row_names.push_back(cell);
    rows.emplace_back();
    while (std::getline(ls, cell, ',')) rows.back().push_back(std::stod(cell));
  }
  c.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(c.col_names.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < rows[i].size(); ++k)
      c.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rows[i][k];
  return c;
}

}  // namespace vsim::testing
