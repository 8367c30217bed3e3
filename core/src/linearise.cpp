#include "vsim/core/linearise.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>

#include "vsim/core/dae.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/elements.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/core/simulator.hpp"

namespace vsim::core {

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

namespace {

// y from the minimal state z = [q_i, v_i, x] about mc.y0: the dependent coordinates and speeds
// are solved from the constraints, the multipliers and all rates from the KKT system.
void expand(MultibodyDae& dae, const MinimalCoordinates& mc, const Eigen::VectorXd& z,
            const Eigen::VectorXd& u, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const Model& m = dae.model();
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  y = mc.y0;
  for (std::size_t k = 0; k < niq; ++k) y[mc.independent_q[k]] = z[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < niv; ++k)
    y[nv + mc.independent_v[k]] = z[static_cast<Eigen::Index>(niq + k)];
  y.segment(2 * nv, nx) = z.tail(nx);
  yp.resize(m.ny());
  dae.complete(y.data(), u, yp.data(), mc.partition);
}

Eigen::VectorXd minimal_state(const Model& m, const MinimalCoordinates& mc, const Eigen::VectorXd& y) {
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  Eigen::VectorXd z(static_cast<Eigen::Index>(niq + niv) + nx);
  for (std::size_t k = 0; k < niq; ++k) z[static_cast<Eigen::Index>(k)] = y[mc.independent_q[k]];
  for (std::size_t k = 0; k < niv; ++k)
    z[static_cast<Eigen::Index>(niq + k)] = y[nv + mc.independent_v[k]];
  z.tail(nx) = y.segment(2 * nv, nx);
  return z;
}

// dz/dt from y and its rates: the rates of the independent coordinates are components of v
// (q' = v on the solution, mu = 0), then the independent accelerations and the element rates.
Eigen::VectorXd minimal_rates(const Model& m, const MinimalCoordinates& mc,
                              const Eigen::VectorXd& y, const Eigen::VectorXd& yp) {
  const int nv = m.nv(), nx = m.nx();
  const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
  Eigen::VectorXd f(static_cast<Eigen::Index>(niq + niv) + nx);
  for (std::size_t k = 0; k < niq; ++k) f[static_cast<Eigen::Index>(k)] = y[nv + mc.independent_q[k]];
  for (std::size_t k = 0; k < niv; ++k)
    f[static_cast<Eigen::Index>(niq + k)] = yp[nv + mc.independent_v[k]];
  f.tail(nx) = yp.segment(2 * nv, nx);
  return f;
}

}  // namespace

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
  Eigen::VectorXd q = z0.head(niq);
  Eigen::VectorXd r = accel(q);
  for (int it = 0; it < max_iterations && r.norm() > tolerance; ++it) {
    Eigen::MatrixXd J(niv, niq);
    for (Eigen::Index j = 0; j < niq; ++j)
      J.col(j) = richardson_derivative(accel, q, static_cast<int>(j),
                                       1e-6 * std::max(std::fabs(q[j]), 1.0));
    const Eigen::VectorXd step = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).solve(-r);
    double alpha = 1.0;
    Eigen::VectorXd q_new = q + step, r_new = accel(q_new);
    while (r_new.norm() > r.norm() && alpha > 1e-4) {  // backtracking keeps Newton from diverging
      alpha *= 0.5;
      q_new = q + alpha * step;
      r_new = accel(q_new);
    }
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

OperatingPoint static_equilibrium(const Model& model, const OperatingPoint& start,
                                  double tolerance, int max_iterations) {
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
  sim.initialize(0.0, op.y);
  for (double t = 1.0; t <= 200.0; t += 1.0) {
    sim.advance_to(t);
    trial = op;
    trial.y = sim.y();
    trial.y.segment(nv, nv).setZero();
    if (sim.y().segment(nv, nv).norm() < 1e-3 &&
        newton_equilibrium(model, trial, tolerance, max_iterations, residual))
      return trial;
  }
  throw Error("static equilibrium of model '" + model.name + "' not found: the accelerations at "
              "rest stay at " + std::to_string(residual) +
              " (a free coordinate under a load, or an undamped model, has no reachable "
              "equilibrium)");
}



std::vector<double> preload_to_nominal(Model& model, const std::vector<int>& elements) {
  auto set = [&](int e, double f) {
    ForceElement* el = model.elements.at(static_cast<std::size_t>(e)).get();
    if (auto* st = dynamic_cast<Strut*>(el)) st->set_preload(f);
    else if (auto* ps = dynamic_cast<PointSpring*>(el)) ps->set_preload(f);
    else throw Error("element '" + el->name() + "' has no preload");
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
    throw Error("preload to nominal: the preloads of the chosen springs cannot hold the nominal "
                "configuration of model '" + model.name + "' at rest (remaining acceleration " +
                std::to_string(r) + "); give more springs preload=\"auto\"");
  return out;
}

LinearModel linearise(const Model& model, const OperatingPoint& op, const std::vector<int>& inputs,
                      const std::vector<int>& outputs, Feedback* feedback) {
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
  Eigen::VectorXd y, yp, yplant, ypplant;
  std::vector<double> out;
  Eigen::VectorXd z0p = minimal_state(model, mc, mc.y0);
  const auto np = static_cast<int>(z0p.size());
  Eigen::VectorXd z0(np + nc);
  z0.head(np) = z0p;
  if (nc > 0) z0.tail(nc) = op.y.size() == n0 + nc ? Eigen::VectorXd(op.y.tail(nc))
                                                  : Eigen::VectorXd::Zero(nc);
  const auto n = static_cast<int>(z0.size());
  // g(z, u) = [z'; outputs]: one evaluation gives both the dynamics and the outputs. With a
  // controller z = [plant minimal state; controller states] and y' comes from the closed loop.
  auto g = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& u) {
    if (nc == 0) {
      expand(dae, mc, z, u, y, yp);
    } else {
      // The plant part expanded as without a controller, then the closed loop's rates.
      y = mc.y0;
      const int nv = model.nv(), nx = model.nx();
      const auto niq = mc.independent_q.size(), niv = mc.independent_v.size();
      for (std::size_t k = 0; k < niq; ++k) y[mc.independent_q[k]] = z[static_cast<Eigen::Index>(k)];
      for (std::size_t k = 0; k < niv; ++k)
        y[nv + mc.independent_v[k]] = z[static_cast<Eigen::Index>(niq + k)];
      y.segment(2 * nv, nx) = z.segment(static_cast<Eigen::Index>(niq + niv), nx);
      Eigen::VectorXd full(n0 + nc);
      full.head(n0) = y;
      full.tail(nc) = z.tail(nc);
      yp.resize(n0 + nc);
      dae.complete(full.data(), u, yp.data(), mc.partition);
      y = full;
    }
    ev.evaluate(dae, y, yp, out);
    Eigen::VectorXd r(n + no);
    r.head(np) = minimal_rates(model, mc, y, yp);
    if (nc > 0) r.segment(np, nc) = yp.tail(nc);
    r.tail(no) = Eigen::Map<const Eigen::VectorXd>(out.data(), no);
    return r;
  };
  LinearModel L;
  const auto all = state_names(model);
  for (int d : mc.independent_q) L.states.push_back(all[static_cast<std::size_t>(d)]);
  for (int d : mc.independent_v) L.states.push_back(all[static_cast<std::size_t>(model.nv() + d)]);
  for (int k = 0; k < model.nx(); ++k) L.states.push_back(all[static_cast<std::size_t>(2 * model.nv() + k)]);
  if (feedback)
    for (const auto& s : feedback->state_names()) L.states.push_back(s);
  for (int i : inputs) L.inputs.push_back(model.inputs.at(static_cast<std::size_t>(i)).name);
  for (int o : outputs) L.outputs.push_back(model.outputs.at(static_cast<std::size_t>(o)).name);
  L.A.resize(n, n);
  L.C.resize(no, n);
  L.B.resize(n, ni);
  L.D.resize(no, ni);
  auto gz = [&](const Eigen::VectorXd& z) { return g(z, op.u); };
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd d = richardson_derivative(gz, z0, j, derivative_step(z0[j]));
    L.A.col(j) = d.head(n);
    L.C.col(j) = d.tail(no);
  }
  // Inputs: perturb the full input vector along one model input at a time.
  Eigen::VectorXd sel(1);
  for (int k = 0; k < ni; ++k) {
    const int i = inputs[static_cast<std::size_t>(k)];
    auto gu = [&](const Eigen::VectorXd& s) {
      Eigen::VectorXd u = op.u;
      u[i] += s[0];
      return g(z0, u);
    };
    sel[0] = 0.0;
    const Eigen::VectorXd d = richardson_derivative(gu, sel, 0, derivative_step(op.u[i]));
    L.B.col(k) = d.head(n);
    L.D.col(k) = d.tail(no);
  }
  return L;
}

}  // namespace vsim::core

namespace vsim::core {

std::vector<Mode> modes(const LinearModel& L) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(L.A);
  if (es.info() != Eigen::Success) throw Error("eigenvalue computation failed");
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  std::vector<Mode> out;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const std::complex<double> l = lambda[k];
    if (l.imag() < 0) continue;  // its conjugate is listed
    Mode m;
    m.eigenvalue = l;
    m.natural_frequency = std::abs(l);
    m.damping_ratio = m.natural_frequency > 0 ? -l.real() / m.natural_frequency : 1.0;
    // Dominant state: the largest |component| of the eigenvector; a rate "<q>_dot" names its
    // coordinate q (for an oscillation the rate component is omega times the position's).
    Eigen::Index best = 0;
    V.col(k).cwiseAbs().maxCoeff(&best);
    m.dominant_state = L.states.at(static_cast<std::size_t>(best));
    const auto dot = m.dominant_state.rfind("_dot");
    if (dot != std::string::npos && dot + 4 == m.dominant_state.size())
      m.dominant_state.erase(dot);
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(),
            [](const Mode& a, const Mode& b) { return a.natural_frequency < b.natural_frequency; });
  return out;
}

Eigen::MatrixXcd frequency_response(const LinearModel& L, double omega) {
  const Eigen::Index n = L.A.rows();
  const Eigen::MatrixXcd jwI =
      std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(n, n);
  const Eigen::MatrixXcd X = (jwI - L.A.cast<std::complex<double>>())
                                 .partialPivLu()
                                 .solve(L.B.cast<std::complex<double>>());
  return L.C.cast<std::complex<double>>() * X + L.D.cast<std::complex<double>>();
}

Eigen::MatrixXd dc_gain(const LinearModel& L) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(L.A);
  if (lu.rank() < L.A.rows())
    throw Error("the d.c. gain is undefined: A is singular (the model has a free integrator, "
                "e.g. a coordinate without a restoring force)");
  return L.D - L.C * lu.solve(L.B);
}

}  // namespace vsim::core
