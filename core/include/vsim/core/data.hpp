// The workspace of a Model: everything computed from (q, v, x, u). One Model may have many Data.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vsim/core/model.hpp"

namespace vsim::core {

struct Data {
  explicit Data(const Model& model);

  // Filled by forward_kinematics(): per body, sized model.bodies.size().
  std::vector<Transform> X_up;  ///< T_{parent, body} at the current q
  std::vector<Transform> pose;  ///< T_{W, body}
  std::vector<Vec6> v;          ///< spatial velocity, body coordinates
  std::vector<Vec6> vJ;         ///< joint velocity S qd, body coordinates

  // Filled by rnea().
  std::vector<Vec6> a;          ///< spatial acceleration incl. the -g base offset, body coords
  std::vector<Vec6> f;          ///< net spatial force transmitted by each joint, body coords
  Eigen::VectorXd tau;          ///< generalised forces, size nv

  // Filled by force elements (evaluate_elements): world coordinates, about the world origin.
  std::vector<Vec6> f_ext;
  std::vector<std::vector<double>> element_values;  ///< per element, its quantity_names()

  // Filled by crba(): joint-space mass matrix, nv x nv.
  Eigen::MatrixXd M;
  std::vector<Mat6> Ic;         ///< composite inertias, body coordinates

  // Filled by update_motion_subspaces(): per dof, world coordinates about the world origin.
  std::vector<Vec6> S_world;

  Eigen::VectorXd u;            ///< input values used by the last element evaluation
  /// Scratch of update_kinematics(): per body, 1 where its pose changed, 2 where only its
  /// velocity did.
  std::vector<unsigned char> changed;
};

}  // namespace vsim::core
