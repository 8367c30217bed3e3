#include "vsim/core/linearise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "minimal_state.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/outputs.hpp"

namespace vsim::core {

using detail::expand;
using detail::minimal_rates;
using detail::minimal_state;

double derivative_step(double x) {
  // eps^(1/5) balances the O(h^4) truncation of the extrapolated central difference against
  // rounding O(eps/h): both near 1e-13 relative for smooth functions of order-one curvature.
  static const double base = std::pow(std::numeric_limits<double>::epsilon(), 0.2);
  return base * std::max(std::fabs(x), 1.0);
}

std::vector<std::string> state_names(const Model& model) {
  std::vector<std::string> n;
  for (int d = 0; d < model.nv(); ++d) n.push_back(model.dof_name(d));
  for (int d = 0; d < model.nv(); ++d) n.push_back(model.dof_name(d) + "_dot");
  for (const auto& e : model.elements)
    for (const auto& s : e->state_names()) n.push_back(s);
  return n;
}

MinimalCoordinates minimal_coordinates(const Model& model, const OperatingPoint& op) {
  MinimalCoordinates mc;
  const int nv = model.nv();
  mc.y0 = op.y;
  Eigen::VectorXd yp(model.ny());
  MultibodyDae dae(model);
  if (model.constrained()) {
    dae.make_consistent(mc.y0.data(), op.u, yp.data());
    mc.partition = dae.partition(mc.y0.data(), op.u);
  }
  auto complement = [nv](const std::vector<int>& dep) {
    std::vector<int> ind;
    for (int d = 0; d < nv; ++d)
      if (std::find(dep.begin(), dep.end(), d) == dep.end()) ind.push_back(d);
    return ind;
  };
  mc.independent_q = complement(mc.partition.dependent_q);
  mc.independent_v = complement(mc.partition.dependent_v);
  return mc;
}

lti::StateSpace linearise(const Model& model, const OperatingPoint& op,
                          const std::vector<int>& inputs, const std::vector<int>& outputs,
                          Feedback* feedback) {
  const int no = static_cast<int>(outputs.size()), ni = static_cast<int>(inputs.size());
  const int n0 = model.ny(), nc = feedback ? feedback->num_states() : 0;
  if ((op.y.size() != n0 && op.y.size() != n0 + nc) ||
      op.u.size() != static_cast<Eigen::Index>(model.inputs.size()))
    throw Error("operating point does not match model '" + model.name + "'");
  if (feedback)
    for (int i : inputs)
      for (int c : feedback->commanded_inputs())
        if (i == c)
          throw Error("input '" + model.inputs.at(static_cast<std::size_t>(i)).name +
                      "' is commanded by the controller; it is not an input of the closed loop");
  OperatingPoint plant_op{op.y.head(n0), op.u};
  const MinimalCoordinates mc = minimal_coordinates(model, plant_op);
  MultibodyDae dae(model);
  dae.set_feedback(feedback);
  OutputEvaluator ev(model, outputs);
  Eigen::VectorXd y, yp;
  std::vector<double> out;
  Eigen::VectorXd z0p = minimal_state(model, mc, mc.y0);
  const auto np = static_cast<int>(z0p.size());
  Eigen::VectorXd z0(np + nc);
  z0.head(np) = z0p;
  if (nc > 0)
    z0.tail(nc) =
        op.y.size() == n0 + nc ? Eigen::VectorXd(op.y.tail(nc)) : Eigen::VectorXd::Zero(nc);
  const auto n = static_cast<int>(z0.size());
  // g(z, u) = [z'; outputs]: one evaluation gives both the dynamics and the outputs. With a
  // controller z = [plant minimal state; controller states] and y' comes from the closed loop.
  // g writes into r; the Richardson columns below reuse their buffers, so that no evaluation
  // allocates.
  auto g = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& u, Eigen::VectorXd& r) {
    expand(dae, mc, z, u, y, yp);
    ev.evaluate(dae, y, yp, out);
    minimal_rates(model, mc, y, yp, r.head(np));
    if (nc > 0) r.segment(np, nc) = yp.tail(nc);
    r.tail(no) = Eigen::Map<const Eigen::VectorXd>(out.data(), no);
  };
  lti::StateSpace L;
  const auto all = state_names(model);
  for (int d : mc.independent_q) L.states.push_back(all[static_cast<std::size_t>(d)]);
  for (int d : mc.independent_v) L.states.push_back(all[static_cast<std::size_t>(model.nv() + d)]);
  for (int k = 0; k < model.nx(); ++k)
    L.states.push_back(all[static_cast<std::size_t>(2 * model.nv() + k)]);
  if (feedback)
    for (const auto& s : feedback->state_names()) L.states.push_back(s);
  for (int i : inputs) L.inputs.push_back(model.inputs.at(static_cast<std::size_t>(i)).name);
  for (int o : outputs) L.outputs.push_back(model.outputs.at(static_cast<std::size_t>(o)).name);
  L.A.resize(n, n);
  L.C.resize(no, n);
  L.B.resize(n, ni);
  L.D.resize(no, ni);
  Eigen::VectorXd gp(n + no), gm(n + no), fine(n + no), d(n + no), z = z0, u = op.u;
  auto eval = [&](Eigen::VectorXd& r) { g(z, u, r); };
  auto column = [&](double& x, double h) { richardson_in_place(eval, x, h, gp, gm, fine, d); };
  for (int j = 0; j < n; ++j) {
    column(z[j], derivative_step(z0[j]));
    L.A.col(j) = d.head(n);
    L.C.col(j) = d.tail(no);
  }
  // Inputs: perturb the full input vector along one model input at a time.
  for (int k = 0; k < ni; ++k) {
    const int i = inputs[static_cast<std::size_t>(k)];
    column(u[i], derivative_step(op.u[i]));
    L.B.col(k) = d.head(n);
    L.D.col(k) = d.tail(no);
  }
  return L;
}

}  // namespace vsim::core
