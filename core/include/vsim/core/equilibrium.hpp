// Operating points: the nominal configuration at rest, static equilibrium, and "preload to
// nominal" (spring preloads chosen so that the nominal configuration is an equilibrium).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vsim/core/model.hpp"

namespace vsim::core {

struct OperatingPoint {
  Eigen::VectorXd y;  ///< DAE state [q, v, x] (size model.ny())
  Eigen::VectorXd u;  ///< values of all model inputs (size model.inputs.size())
};

/// The nominal configuration at rest: q = 0, v = 0, element states at rest for inputs u.
OperatingPoint nominal_point(const Model& model, const Eigen::VectorXd& u);

/// Static equilibrium for constant inputs u: v = 0, element states at rest, and the
/// independent coordinates solving "independent accelerations = 0" by damped Newton from
/// `start` (minimum-norm steps where rolling leaves directions neutral), the dependent ones
/// from the constraints. Throws Error if it does not converge.
OperatingPoint static_equilibrium(const Model& model, const OperatingPoint& start,
                                  double tolerance = 1e-10, int max_iterations = 50);

/// "Preload to nominal": sets the preloads of the given force elements (indices into
/// model.elements of elements with a preload, ForceElement::set_static_preload) so that the
/// nominal configuration at rest with zero inputs is a static equilibrium. The independent
/// accelerations are affine in the preloads, so they follow from one linear least-squares solve
/// (minimum norm where the preloads are not unique). Returns the preloads; throws Error if they
/// cannot hold the nominal configuration.
std::vector<double> preload_to_nominal(Model& model, const std::vector<int>& elements);

/// |y'| at the operating point, to tell whether it is an equilibrium.
double rate_norm(const Model& model, const OperatingPoint& op);

}  // namespace vsim::core
