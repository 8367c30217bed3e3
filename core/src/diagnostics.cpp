#include "diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "vsim/core/element.hpp"
#include "vsim/core/feedback.hpp"

namespace vsim::core::diagnostics {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

std::string component_name(MultibodyDae& dae, int i) {
  const Model& m = dae.model();
  const int nv = m.nv(), nx = m.nx(), ng = m.num_position_constraints();
  if (i < 0 || i >= dae.size()) return "component " + std::to_string(i);
  if (i < nv) return "coordinate '" + m.dof_name(i) + "'";
  if (i < 2 * nv) return "speed of '" + m.dof_name(i - nv) + "'";
  if (i < 2 * nv + nx) {
    const int k = i - 2 * nv;
    for (std::size_t e = m.elements.size(); e-- > 0;) {
      const int off = m.state_offset(static_cast<int>(e));
      if (k < off) continue;
      const auto names = m.elements[e]->state_names();
      const auto j = static_cast<std::size_t>(k - off);
      return "state '" + (j < names.size() ? names[j] : std::to_string(j)) + "' of element '" +
             m.elements[e]->name() + "'";
    }
    return "element state " + std::to_string(k);
  }
  if (i < m.ny()) {
    const int k = i - 2 * nv - nx;
    if (k < 2 * ng) {
      const auto& c = m.position_constraints[static_cast<std::size_t>(k % ng)];
      return std::string(k < ng ? "multiplier" : "stabilisation multiplier") + " of loop '" +
             c.name + "'";
    }
    return "multiplier of speed constraint '" +
           m.speed_constraints[static_cast<std::size_t>(k - 2 * ng)].name + "'";
  }
  const int k = i - m.ny();
  if (const Feedback* fb = dae.feedback()) {
    const auto names = fb->state_names();
    if (static_cast<std::size_t>(k) < names.size())
      return "controller state '" + names[static_cast<std::size_t>(k)] + "'";
  }
  return "controller state " + std::to_string(k);
}

std::string first_non_finite(MultibodyDae& dae, double t, const Eigen::VectorXd& y,
                             const Eigen::VectorXd& yp, const Eigen::VectorXd& u, int row) {
  const Model& m = dae.model();
  for (int i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i])) return component_name(dae, i) + " = " + num(y[i]);
  for (int i = 0; i < yp.size(); ++i)
    if (!std::isfinite(yp[i])) return "the rate of " + component_name(dae, i) + " = " + num(yp[i]);
  Eigen::VectorXd up = u;
  if (dae.feedback()) {
    try {
      dae.set_time(t);
      dae.closed_loop_inputs(y.data(), yp.data(), u, up);
    } catch (...) {
      // the controller refuses this state: its inputs are reported below as given
    }
  }
  for (int i = 0; i < up.size(); ++i)
    if (!std::isfinite(up[i]))
      return std::string(i < u.size() && std::isfinite(u[i]) ? "the controller's command "
                                                             : "input ") +
             "'" + m.inputs[static_cast<std::size_t>(i)].name + "' = " + num(up[i]);
  try {
    dae.evaluate(y.data(), up);
  } catch (...) {
    return "the residual row of " + component_name(dae, row);
  }
  const auto& values = dae.data().element_values;
  for (std::size_t e = 0; e < m.elements.size() && e < values.size(); ++e) {
    const auto names = m.elements[e]->quantity_names();
    for (std::size_t q = 0; q < values[e].size(); ++q)
      if (!std::isfinite(values[e][q]))
        return "element '" + m.elements[e]->name() + "' (" + std::string(m.elements[e]->type()) +
               "): " + (q < names.size() ? names[q] : "value " + std::to_string(q)) + " = " +
               num(values[e][q]);
  }
  return "the residual row of " + component_name(dae, row);
}

std::string largest_drivers(MultibodyDae& dae, double t, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& yp, const Eigen::VectorXd& u) {
  const Model& m = dae.model();
  if (!y.allFinite() || !yp.allFinite()) return "";
  Eigen::VectorXd up = u;
  if (dae.feedback()) {
    try {
      dae.set_time(t);
      dae.closed_loop_inputs(y.data(), yp.data(), u, up);
    } catch (...) {
      up = u;
    }
  }
  std::string s;
  Eigen::Index i = 0;
  if (up.size() > 0 && up.size() <= static_cast<Eigen::Index>(m.inputs.size()) &&
      up.cwiseAbs().maxCoeff(&i) > 0.0) {
    const bool command = dae.feedback() && i < u.size() && up[i] != u[i];
    s = std::string(command ? "largest controller command '" : "largest input '") +
        m.inputs[static_cast<std::size_t>(i)].name + "' = " + num(up[i]);
  }
  try {
    dae.evaluate(y.data(), up);
  } catch (...) {
    return s;
  }
  const auto& values = dae.data().element_values;
  double best = 0.0;
  std::string element;
  for (std::size_t e = 0; e < m.elements.size() && e < values.size(); ++e) {
    const auto names = m.elements[e]->quantity_names();
    for (std::size_t q = 0; q < values[e].size(); ++q)
      if (std::fabs(values[e][q]) > best) {  // NaN compares false: skipped
        best = std::fabs(values[e][q]);
        element = "'" + m.elements[e]->name() + "' (" + std::string(m.elements[e]->type()) + ") " +
                  (q < names.size() ? names[q] : "value " + std::to_string(q)) + " = " +
                  num(values[e][q]);
      }
  }
  if (!element.empty()) s += (s.empty() ? "" : "; ") + ("largest element value: " + element);
  return s;
}

std::string largest(const Eigen::VectorXd& weighted, const std::vector<std::string>& names,
                    int count) {
  std::vector<int> idx(static_cast<std::size_t>(weighted.size()));
  std::iota(idx.begin(), idx.end(), 0);
  const auto mag = [&](int i) {
    const double v = std::fabs(weighted[i]);
    return std::isfinite(v) ? v : HUGE_VAL;
  };
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return mag(a) > mag(b); });
  std::string s;
  for (int k = 0; k < count && k < static_cast<int>(idx.size()); ++k) {
    const int i = idx[static_cast<std::size_t>(k)];
    s += (s.empty() ? "" : ", ") + names[static_cast<std::size_t>(i)] + " (" + num(weighted[i]) +
         ")";
  }
  return s;
}

}  // namespace vsim::core::diagnostics
