#include "vsim/lti/state_space.hpp"

namespace vsim::lti {

std::string dims(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void StateSpace::check() const {
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n || D.rows() != C.rows() ||
      D.cols() != B.cols())
    throw Error("state-space sizes do not agree: A " + dims(A) + ", B " + dims(B) + ", C " +
                dims(C) + ", D " + dims(D));
  auto names = [](const std::vector<std::string>& v, int size, const char* what) {
    if (!v.empty() && static_cast<int>(v.size()) != size)
      throw Error(std::string("state space: ") + std::to_string(v.size()) + " " + what +
                  " names for " + std::to_string(size) + " " + what + "s");
  };
  names(states, num_states(), "state");
  names(inputs, num_inputs(), "input");
  names(outputs, num_outputs(), "output");
}

StateSpace static_gain(const Eigen::MatrixXd& K) {
  return {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, K.cols()), Eigen::MatrixXd(K.rows(), 0), K};
}

}  // namespace vsim::lti
