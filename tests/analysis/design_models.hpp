// Linear models of the shipped vehicles for the design tests.
#pragma once

#include <string>
#include <vector>

#include "vsim/core/linearise.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::test {

inline lti::StateSpace linear_vehicle(const std::string& model, const std::string& params,
                                        const std::vector<std::string>& inputs,
                                        const std::vector<std::string>& outputs) {
  const vehicles::Vehicle v = vehicles::load_vehicle(
      std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + model + ".urdf", {params, {}});
  const core::Model& m = *v.model;
  core::OperatingPoint op =
      core::nominal_point(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size())));
  op = core::static_equilibrium(m, op);
  std::vector<int> in, out;
  for (const auto& n : inputs) in.push_back(m.find_input(n));
  for (const auto& n : outputs) out.push_back(m.find_output(n));
  return core::linearise(m, op, in, out);
}

}  // namespace vsim::test
