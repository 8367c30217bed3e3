// Linear time-invariant systems in state space: x' = A x + B u, y = C x + D u, with optional
// names of the states, inputs and outputs (a linearised model has them, a designed block may
// not). The one state-space type of vsim: core::linearise returns it, the controllers run it,
// the design tools transform it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace vsim::lti {

/// A user-facing error of the linear-systems algebra (sizes that do not fit, an improper
/// transfer function, a singular loop). Callers that read files add the file and line.
class Error : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct StateSpace {
  StateSpace() = default;
  StateSpace(Eigen::MatrixXd A_, Eigen::MatrixXd B_, Eigen::MatrixXd C_, Eigen::MatrixXd D_)
      : A(std::move(A_)), B(std::move(B_)), C(std::move(C_)), D(std::move(D_)) {}

  Eigen::MatrixXd A, B, C, D;
  /// Names (may be empty; when given, one per state, input and output).
  std::vector<std::string> states, inputs, outputs;

  int num_states() const { return static_cast<int>(A.rows()); }
  int num_inputs() const { return static_cast<int>(D.cols()); }
  int num_outputs() const { return static_cast<int>(D.rows()); }
  /// Throws Error if the matrix sizes disagree (or a non-empty name list has the wrong size).
  void check() const;
};

/// A static gain (no states).
StateSpace static_gain(const Eigen::MatrixXd& K);

/// "AxB" of a matrix, for messages.
std::string dims(const Eigen::MatrixXd& M);

}  // namespace vsim::lti
