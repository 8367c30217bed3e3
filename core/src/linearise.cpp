#include "vsim/core/linearise.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>

#include "vsim/core/dae.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/outputs.hpp"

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

OperatingPoint static_equilibrium(const Model& model, const OperatingPoint& start,
                                  double tolerance, int max_iterations) {
  const int nv = model.nv();
  MultibodyDae dae(model);
  OperatingPoint op = nominal_point(model, start.u);
  op.y.head(nv) = start.y.head(nv);
  Eigen::VectorXd yp(model.ny());
  // Residual: generalised accelerations at rest, M^-1 (Q - C): zero exactly at equilibrium,
  // and scaled like the dynamics (a stiff and a soft coordinate weigh alike).
  auto accel = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd y = op.y;
    y.head(nv) = q;
    dae.consistent_rates(y.data(), op.u, yp.data());
    return Eigen::VectorXd(yp.segment(nv, nv));
  };
  Eigen::VectorXd q = op.y.head(nv);
  Eigen::VectorXd r = accel(q);
  for (int it = 0; it < max_iterations && r.norm() > tolerance; ++it) {
    Eigen::MatrixXd J(nv, nv);
    for (int j = 0; j < nv; ++j) J.col(j) = richardson_derivative(accel, q, j, 1e-6 * std::max(std::fabs(q[j]), 1.0));
    Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    if (lu.rank() < nv)
      throw Error("static equilibrium of model '" + model.name +
                  "': the static stiffness is singular (a coordinate has no restoring force; "
                  "free rigid-body motion has no equilibrium)");
    const Eigen::VectorXd step = lu.solve(-r);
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
  if (!(r.norm() <= tolerance))
    throw Error("static equilibrium of model '" + model.name + "' not found: residual " +
                std::to_string(r.norm()) + " after " + std::to_string(max_iterations) +
                " Newton iterations");
  op.y.head(nv) = q;
  return op;
}

LinearModel linearise(const Model& model, const OperatingPoint& op, const std::vector<int>& inputs,
                      const std::vector<int>& outputs) {
  const int n = model.ny();
  const int ni = static_cast<int>(inputs.size()), no = static_cast<int>(outputs.size());
  if (op.y.size() != n || op.u.size() != static_cast<Eigen::Index>(model.inputs.size()))
    throw Error("operating point does not match model '" + model.name + "'");
  MultibodyDae dae(model);
  OutputEvaluator ev(model, outputs);
  Eigen::VectorXd yp(n);
  std::vector<double> out;
  // g(y, u) = [y'; outputs]: one evaluation gives both the dynamics and the outputs.
  auto g = [&](const Eigen::VectorXd& y, const Eigen::VectorXd& u) {
    dae.consistent_rates(y.data(), u, yp.data());
    ev.evaluate(dae, y, yp, out);
    Eigen::VectorXd r(n + no);
    r.head(n) = yp;
    r.tail(no) = Eigen::Map<const Eigen::VectorXd>(out.data(), no);
    return r;
  };
  LinearModel L;
  L.states = state_names(model);
  for (int i : inputs) L.inputs.push_back(model.inputs.at(static_cast<std::size_t>(i)).name);
  for (int o : outputs) L.outputs.push_back(model.outputs.at(static_cast<std::size_t>(o)).name);
  L.A.resize(n, n);
  L.C.resize(no, n);
  L.B.resize(n, ni);
  L.D.resize(no, ni);
  auto gy = [&](const Eigen::VectorXd& y) { return g(y, op.u); };
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd d = richardson_derivative(gy, op.y, j, derivative_step(op.y[j]));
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
      return g(op.y, u);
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
