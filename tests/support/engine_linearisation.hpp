// Test support: the engine's equations about the nominal configuration at rest, linearised by
// central differences of the exact rates y' = f(y, u) and of the outputs. Used only to compare
// the engine with the hand-derived linear models of the spec; the product's linearisation
// command is a separate feature.
#pragma once

#include <string>
#include <vector>

#include "linear_models.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/outputs.hpp"

namespace vsim::testing {

inline reference::LinearModel linearise_engine(const core::Model& m,
                                               const std::vector<std::string>& inputs,
                                               const std::vector<std::string>& outputs,
                                               double h = 1e-6) {
  core::MultibodyDae dae(m);
  const int n = m.ny(), ni = static_cast<int>(inputs.size()), no = static_cast<int>(outputs.size());
  std::vector<int> in_idx, out_idx;
  for (const auto& s : inputs) in_idx.push_back(m.find_input(s));
  for (const auto& s : outputs) out_idx.push_back(m.find_output(s));
  core::OutputEvaluator ev(m, out_idx);
  const Eigen::VectorXd y0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  auto eval = [&](const Eigen::VectorXd& y, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                  Eigen::VectorXd& out) {
    f.resize(n);
    dae.consistent_rates(y.data(), u, f.data());
    std::vector<double> v;
    ev.evaluate(dae, y, f, v);
    out = Eigen::Map<Eigen::VectorXd>(v.data(), no);
  };
  reference::LinearModel L;
  L.inputs = inputs;
  L.outputs = outputs;
  for (int i = 0; i < n; ++i) L.states.push_back("y" + std::to_string(i));
  L.A.resize(n, n);
  L.B.resize(n, ni);
  L.C.resize(no, n);
  L.D.resize(no, ni);
  Eigen::VectorXd fp, fm, op, om;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd yp = y0, ym = y0;
    yp[j] += h;
    ym[j] -= h;
    eval(yp, u0, fp, op);
    eval(ym, u0, fm, om);
    L.A.col(j) = (fp - fm) / (2 * h);
    L.C.col(j) = (op - om) / (2 * h);
  }
  for (int j = 0; j < ni; ++j) {
    Eigen::VectorXd up = u0, um = u0;
    up[in_idx[j]] += h;
    um[in_idx[j]] -= h;
    eval(y0, up, fp, op);
    eval(y0, um, fm, om);
    L.B.col(j) = (fp - fm) / (2 * h);
    L.D.col(j) = (op - om) / (2 * h);
  }
  return L;
}

}  // namespace vsim::testing
