#include "vsim/core/equilibrium.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "minimal_state.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/core/simulator.hpp"

namespace vsim::core {

using detail::expand;
using detail::minimal_rates;
using detail::minimal_state;

OperatingPoint nominal_point(const Model& model, const Eigen::VectorXd& u) {
  OperatingPoint op{Eigen::VectorXd::Zero(model.ny()), u};
  for (std::size_t e = 0; e < model.elements.size(); ++e)
    model.elements[e]->rest_states(
        u, op.y.data() + 2 * model.nv() + model.state_offset(static_cast<int>(e)));
  return op;
}

double rate_norm(const Model& model, const OperatingPoint& op) {
  MultibodyDae dae(model);
  Eigen::VectorXd yp(model.ny());
  dae.consistent_rates(op.y.data(), op.u, yp.data());
  return yp.norm();
}

namespace {

// Damped Newton on the independent accelerations; false if it does not reach `tolerance`.
bool newton_equilibrium(const Model& model, OperatingPoint& op, double tolerance,
                        int max_iterations, double& residual) {
  // Unknowns: the independent coordinates q_i; residual: the independent accelerations at rest
  // (v = 0, element states at rest). With rolling constraints there are fewer residuals than
  // unknowns (a car may stand anywhere on the road): Newton steps are then the minimum-norm
  // least-squares solutions (complete orthogonal decomposition), which leave the neutral
  // directions where they were.
  const MinimalCoordinates mc = minimal_coordinates(model, op);
  MultibodyDae dae(model);
  const auto niq = static_cast<Eigen::Index>(mc.independent_q.size());
  const auto niv = static_cast<Eigen::Index>(mc.independent_v.size());
  Eigen::VectorXd y, yp;
  Eigen::VectorXd z0 = minimal_state(model, mc, mc.y0);
  z0.segment(niq, niv).setZero();
  auto accel = [&](const Eigen::VectorXd& qi) {
    Eigen::VectorXd z = z0;
    z.head(niq) = qi;
    expand(dae, mc, z, op.u, y, yp);
    return Eigen::VectorXd(minimal_rates(model, mc, y, yp).segment(niq, niv));
  };
  // A trial configuration whose loops cannot be closed is rejected like one that increases the
  // residual: the soft directions of a car (its stance on the tyres' horizontal stiffness) can
  // make a full Newton step far larger than the loops' reach.
  auto try_accel = [&](const Eigen::VectorXd& qi, Eigen::VectorXd& out) {
    try {
      out = accel(qi);
    } catch (const Error&) {
      return false;
    }
    return std::isfinite(out.norm());
  };
  Eigen::VectorXd q = z0.head(niq);
  Eigen::VectorXd r = accel(q);  // the start itself: its assembly error is the user's
  Eigen::MatrixXd J(niv, niq);
  for (int it = 0; it < max_iterations && r.norm() > tolerance; ++it) {
    try {
      for (Eigen::Index j = 0; j < niq; ++j)
        J.col(j) = richardson_derivative(accel, q, static_cast<int>(j),
                                         1e-6 * std::max(std::fabs(q[j]), 1.0));
    } catch (const Error&) {
      break;  // at the edge of the loops' reach: no Jacobian
    }
    const Eigen::VectorXd step =
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).solve(-r);
    double alpha = 1.0;
    Eigen::VectorXd q_new = q + step, r_new;
    bool ok = try_accel(q_new, r_new);
    while ((!ok || r_new.norm() > r.norm()) && alpha > 1e-4) {  // backtracking
      alpha *= 0.5;
      q_new = q + alpha * step;
      ok = try_accel(q_new, r_new);
    }
    if (!ok) break;
    q = q_new;
    r = r_new;
  }
  residual = r.norm();
  if (!(residual <= tolerance)) return false;
  Eigen::VectorXd z = z0;
  z.head(niq) = q;
  expand(dae, mc, z, op.u, y, yp);
  op.y = y;
  return true;
}

}  // namespace

OperatingPoint static_equilibrium(const Model& model, const OperatingPoint& start, double tolerance,
                                  int max_iterations) {
  const int nv = model.nv();
  OperatingPoint op = nominal_point(model, start.u);
  op.y.head(nv) = start.y.head(nv);
  double residual = 0.0;
  OperatingPoint trial = op;
  if (newton_equilibrium(model, trial, tolerance, max_iterations, residual)) return trial;
  // Newton from the start did not converge (large, geometrically nonlinear deflections of soft
  // suspensions). Let the model's own damping bring it to rest under the constant inputs, then
  // polish with Newton from there (dynamic relaxation).
  InputSchedule inputs(model.inputs.size());
  for (std::size_t i = 0; i < model.inputs.size(); ++i)
    inputs.set(i, PiecewiseLinear(op.u[static_cast<Eigen::Index>(i)]));
  SolverOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  Simulator sim(model, inputs, opt);
  const auto relaxation_failed = [&](const std::exception& e) {
    return Error("static equilibrium of model '" + model.name +
                 "' not found: Newton from the start did not converge (accelerations at rest " +
                 std::to_string(residual) +
                 "), and letting the model come to rest failed: " + e.what());
  };
  try {
    sim.initialize(0.0, op.y);
  } catch (const std::exception& e) {
    throw relaxation_failed(e);
  }
  for (double t = 1.0; t <= 200.0; t += 1.0) {
    try {
      sim.advance_to(t);
    } catch (const std::exception& e) {
      throw relaxation_failed(e);
    }
    trial = op;
    trial.y = sim.y();
    trial.y.segment(nv, nv).setZero();
    if (sim.y().segment(nv, nv).norm() >= 1e-3) continue;
    try {
      if (newton_equilibrium(model, trial, tolerance, max_iterations, residual)) return trial;
    } catch (const Error&) {
      // the relaxed state cannot be assembled by the minimal coordinates: go on relaxing
    }
  }
  throw Error("static equilibrium of model '" + model.name +
              "' not found: the accelerations at "
              "rest stay at " +
              std::to_string(residual) +
              " (a free coordinate under a load, or an undamped model, has no reachable "
              "equilibrium)");
}

std::vector<double> preload_to_nominal(Model& model, const std::vector<int>& elements) {
  auto set = [&](int e, double f) {
    ForceElement* el = model.elements.at(static_cast<std::size_t>(e)).get();
    if (!el->set_static_preload(f)) throw Error("element '" + el->name() + "' has no preload");
  };
  const int nv = model.nv();
  const OperatingPoint op =
      nominal_point(model, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.inputs.size())));
  const MinimalCoordinates mc = minimal_coordinates(model, op);
  auto accel = [&]() {
    MultibodyDae dae(model);
    Eigen::VectorXd y = op.y, yp(model.ny());
    dae.complete(y.data(), op.u, yp.data(), mc.partition);
    Eigen::VectorXd a(static_cast<Eigen::Index>(mc.independent_v.size()));
    for (std::size_t k = 0; k < mc.independent_v.size(); ++k)
      a[static_cast<Eigen::Index>(k)] = yp[nv + mc.independent_v[k]];
    return a;
  };
  for (int e : elements) set(e, 0.0);
  const Eigen::VectorXd a0 = accel();
  Eigen::MatrixXd A(a0.size(), static_cast<Eigen::Index>(elements.size()));
  for (std::size_t k = 0; k < elements.size(); ++k) {
    set(elements[k], 1.0);
    A.col(static_cast<Eigen::Index>(k)) = accel() - a0;
    set(elements[k], 0.0);
  }
  const Eigen::VectorXd p = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(A).solve(-a0);
  std::vector<double> out;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    set(elements[k], p[static_cast<Eigen::Index>(k)]);
    out.push_back(p[static_cast<Eigen::Index>(k)]);
  }
  const double r = accel().norm();
  if (!(r <= 1e-8 * std::max(1.0, a0.norm())))
    throw Error(
        "preload to nominal: the preloads of the chosen springs cannot hold the nominal "
        "configuration of model '" +
        model.name + "' at rest (remaining acceleration " + std::to_string(r) +
        "); give more springs preload=\"auto\"");
  return out;
}

}  // namespace vsim::core
