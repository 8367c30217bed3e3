// Internal to core: the map between the DAE state y and the minimal state z = [q_i, v_i, x]
// (and, with a controller in the loop, its states after them), shared by linearise.cpp and
// equilibrium.cpp.
#pragma once

#include <Eigen/Core>

#include "vsim/core/dae.hpp"
#include "vsim/core/linearise.hpp"

namespace vsim::core::detail {

/// y from the minimal state z = [q_i, v_i, x, (controller states)] about mc.y0: the dependent
/// coordinates and speeds are solved from the constraints, the multipliers and all rates from
/// the KKT system (closed loop when the DAE has a feedback).
void expand(MultibodyDae& dae, const MinimalCoordinates& mc, const Eigen::VectorXd& z,
            const Eigen::VectorXd& u, Eigen::VectorXd& y, Eigen::VectorXd& yp);

/// z from y (plant part).
Eigen::VectorXd minimal_state(const Model& m, const MinimalCoordinates& mc,
                              const Eigen::VectorXd& y);

/// dz/dt (plant part) from y and its rates: the rates of the independent coordinates are
/// components of v (q' = v on the solution, mu = 0), then the independent accelerations and
/// the element rates.
Eigen::VectorXd minimal_rates(const Model& m, const MinimalCoordinates& mc,
                              const Eigen::VectorXd& y, const Eigen::VectorXd& yp);
/// The same into f (of that size), without allocating.
void minimal_rates(const Model& m, const MinimalCoordinates& mc, const Eigen::VectorXd& y,
                   const Eigen::VectorXd& yp, Eigen::Ref<Eigen::VectorXd> f);

}  // namespace vsim::core::detail
