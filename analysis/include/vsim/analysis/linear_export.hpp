// Linear models as files: MATLAB/Octave .m (AutoSim's MatrixA..MatrixD convention), JSON, and
// CSV (one matrix per file, rows and columns named).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/lti/state_space.hpp"

namespace vsim::analysis {

/// Where a linear model comes from, written into the files.
struct ExportInfo {
  std::string model, model_file, parameter_set, operating_point;
};

/// JSON: states, inputs, outputs, A, B, C, D, then the ExportInfo fields.
std::string to_json(const lti::StateSpace& L, const ExportInfo& info);
/// MATLAB/Octave: MatrixA..MatrixD, StateNames, InputNames, OutputNames.
std::string to_matlab(const lti::StateSpace& L, const ExportInfo& info);
/// CSV of one matrix with a "name" column of row names and a header of column names.
std::string to_csv(const Eigen::MatrixXd& M, const std::vector<std::string>& rows,
                   const std::vector<std::string>& cols);

/// Numbers as written by the exporters: 17 significant digits (round trip), no negative zero.
std::string exact_number(double v);

}  // namespace vsim::analysis
