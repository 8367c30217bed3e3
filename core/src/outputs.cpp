#include "vsim/core/outputs.hpp"

#include <algorithm>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/dae.hpp"

namespace vsim::core {

OutputEvaluator::OutputEvaluator(const Model& model, std::vector<int> selection)
    : model_(model), selection_(std::move(selection)) {
  for (int s : selection_)
    if (s < 0 || s >= static_cast<int>(model.outputs.size()))
      throw Error("output index " + std::to_string(s) + " out of range");
  nominal_points_ = nominal_point_positions(model);
  // Point accelerations wanted, also as terms of combinations (which refer to earlier outputs
  // only, so the walk ends).
  std::vector<int> todo = selection_;
  while (!todo.empty()) {
    const Output& o = model.outputs[static_cast<std::size_t>(todo.back())];
    todo.pop_back();
    if (o.kind == OutputKind::PointAcceleration)
      acceleration_bodies_ =
          std::max(acceleration_bodies_, model.points[static_cast<std::size_t>(o.index)].body + 1);
    if (o.kind == OutputKind::Combination)
      todo.insert(todo.end(), o.indices.begin(), o.indices.end());
  }
}

double OutputEvaluator::value(const Output& o, const Data& data, const double* y, const double* qdd,
                              const Vec6* acc) const {
  const int nv = model_.nv();
  double v = 0.0;
  switch (o.kind) {
    case OutputKind::JointPosition:
      v = y[o.index];
      break;
    case OutputKind::JointVelocity:
      v = y[nv + o.index];
      break;
    case OutputKind::JointAcceleration:
      v = qdd[o.index];
      break;
    case OutputKind::JointSum:
      for (int d : o.indices) v += y[d];
      break;
    case OutputKind::PointPosition:
      v = o.direction.dot(point_position(model_, data, o.index) - nominal_points_[o.index]);
      break;
    case OutputKind::PointVelocity: {
      const Point& p = model_.points[o.index];
      v = o.direction.dot(body_point_velocity(data, p.body, p.position));
      break;
    }
    case OutputKind::PointAcceleration: {
      const Point& p = model_.points[o.index];
      v = o.direction.dot(acc && p.body >= 0
                              ? body_point_acceleration(data, acc[p.body], p.body, p.position)
                              : body_point_acceleration(model_, data, qdd, p.body, p.position));
      break;
    }
    case OutputKind::ElementQuantity:
      v = data.element_values[o.index][o.quantity];
      break;
    case OutputKind::InputValue:
      v = data.u[o.index];
      break;
    case OutputKind::Combination:
      for (std::size_t k = 0; k < o.indices.size(); ++k)
        v += o.coefficients[k] *
             value(model_.outputs[static_cast<std::size_t>(o.indices[k])], data, y, qdd, acc);
      break;
  }
  return o.gain * v;
}

void OutputEvaluator::evaluate(const Data& data, const double* y, const double* yp,
                               double* values) const {
  const double* qdd = yp + model_.nv();
  // The bodies' accelerations in one pass when several point accelerations are wanted (on the
  // stack: evaluate() is const, allocation-free and may run on several threads).
  constexpr int kStackBodies = 64;
  Vec6 acc[kStackBodies];
  const bool one_pass = acceleration_bodies_ > 0 && acceleration_bodies_ <= kStackBodies;
  if (one_pass) body_accelerations(model_, data, qdd, acceleration_bodies_, acc);
  for (std::size_t k = 0; k < selection_.size(); ++k)
    values[k] = value(model_.outputs[selection_[k]], data, y, qdd, one_pass ? acc : nullptr);
}

void OutputEvaluator::evaluate(const Data& data, const Eigen::VectorXd& y,
                               const Eigen::VectorXd& yp, std::vector<double>& values) const {
  values.resize(selection_.size());
  evaluate(data, y.data(), yp.data(), values.data());
}

void OutputEvaluator::evaluate(MultibodyDae& dae, const Eigen::VectorXd& y,
                               const Eigen::VectorXd& yp, std::vector<double>& values) const {
  evaluate(dae.data(), y, yp, values);
}

}  // namespace vsim::core
