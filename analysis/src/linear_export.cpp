#include "vsim/analysis/linear_export.hpp"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace vsim::analysis {

std::string exact_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v + 0.0);
  return buf;
}

std::string to_json(const lti::StateSpace& L, const ExportInfo& info) {
  auto matrix = [](const Eigen::MatrixXd& M) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      nlohmann::json r = nlohmann::json::array();
      for (Eigen::Index j = 0; j < M.cols(); ++j) r.push_back(M(i, j) + 0.0);
      rows.push_back(r);
    }
    return rows;
  };
  nlohmann::ordered_json j;
  j["states"] = L.states;
  j["inputs"] = L.inputs;
  j["outputs"] = L.outputs;
  j["A"] = matrix(L.A);
  j["B"] = matrix(L.B);
  j["C"] = matrix(L.C);
  j["D"] = matrix(L.D);
  j["model"] = info.model;
  j["model_file"] = info.model_file;
  j["parameter_set"] = info.parameter_set;
  j["operating_point"] = info.operating_point;
  return j.dump(2) + "\n";
}

std::string to_matlab(const lti::StateSpace& L, const ExportInfo& info) {
  std::ostringstream os;
  os << "% Linear model of " << info.model << " (" << info.model_file << ")"
     << (info.parameter_set.empty() ? "" : ", parameter set " + info.parameter_set)
     << ", about the " << info.operating_point << " operating point. Written by vsim "
     << VSIM_VERSION << ".\n"
     << "% dx/dt = MatrixA*x + MatrixB*u,  y = MatrixC*x + MatrixD*u (SI units)\n"
     << "% Names: StateNames, InputNames, OutputNames. Use: sys = ss(MatrixA, MatrixB, MatrixC, "
        "MatrixD);\n";
  auto matrix = [&](const char* name, const Eigen::MatrixXd& M) {
    os << name << " = [";
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      os << (i ? ";\n  " : "");
      for (Eigen::Index j = 0; j < M.cols(); ++j) os << (j ? " " : "") << exact_number(M(i, j));
    }
    os << "];\n";
    if (M.rows() == 0 || M.cols() == 0)
      os << name << " = zeros(" << M.rows() << ", " << M.cols() << ");\n";
  };
  auto list = [&](const char* name, const std::vector<std::string>& v) {
    os << name << " = {";
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? "; " : "") << "'" << v[i] << "'";
    os << "};\n";
  };
  matrix("MatrixA", L.A);
  matrix("MatrixB", L.B);
  matrix("MatrixC", L.C);
  matrix("MatrixD", L.D);
  list("StateNames", L.states);
  list("InputNames", L.inputs);
  list("OutputNames", L.outputs);
  return os.str();
}

std::string to_csv(const Eigen::MatrixXd& M, const std::vector<std::string>& rows,
                   const std::vector<std::string>& cols) {
  std::ostringstream os;
  os << "name";
  for (const auto& c : cols) os << "," << c;
  os << "\n";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    os << rows[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < M.cols(); ++j) os << "," << exact_number(M(i, j));
    os << "\n";
  }
  return os.str();
}

}  // namespace vsim::analysis
