// Evaluation of a model's named outputs (sensors) from the DAE state y and its rates y'.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vsim/core/data.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

class MultibodyDae;

class OutputEvaluator {
 public:
  /// `selection`: output indices to evaluate, in order.
  OutputEvaluator(const Model& model, std::vector<int> selection);

  /// Values of the selected outputs into values[0 .. selection().size()). `data` must hold the
  /// kinematics and element values at y (MultibodyDae::evaluate or consistent_rates); yp are
  /// the rates at y (only v' enters, for accelerations). Allocation-free.
  void evaluate(const Data& data, const double* y, const double* yp, double* values) const;

  /// As above, resizing `values` to the selection.
  void evaluate(const Data& data, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                std::vector<double>& values) const;
  /// As above with the data of `dae` (evaluated at y).
  void evaluate(MultibodyDae& dae, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                std::vector<double>& values) const;

  const std::vector<int>& selection() const { return selection_; }

 private:
  // One output's value; acc: the bodies' accelerations when evaluate() computed them.
  double value(const Output& o, const Data& data, const double* y, const double* qdd,
               const Vec6* acc) const;
  const Model& model_;
  std::vector<int> selection_;
  std::vector<Vec3> nominal_points_;
  int acceleration_bodies_ = 0;  ///< 1 + the largest body index of a selected point acceleration
};

}  // namespace vsim::core
