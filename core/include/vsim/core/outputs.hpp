// Evaluation of a model's named outputs (sensors) from the DAE state y and its exact rates y'.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vsim/core/dae.hpp"

namespace vsim::core {

class OutputEvaluator {
 public:
  /// `selection`: output indices to evaluate, in order.
  OutputEvaluator(const Model& model, std::vector<int> selection);

  /// Values of the selected outputs. `dae` must have been evaluated at y (consistent_rates()
  /// or evaluate()); yp must be the exact rates at y.
  void evaluate(MultibodyDae& dae, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                std::vector<double>& values) const;

  const std::vector<int>& selection() const { return selection_; }

 private:
  const Model& model_;
  std::vector<int> selection_;
  std::vector<Vec3> nominal_points_;
};

}  // namespace vsim::core
