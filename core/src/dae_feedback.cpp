// The closed loop of MultibodyDae and a feedback (feedback.hpp): the extended residual, its
// Newton matrix and consistent rates with commands that may depend on accelerations.
#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "vsim/core/dae.hpp"
#include "vsim/core/outputs.hpp"

namespace vsim::core {

void Feedback::jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A,
                         Eigen::MatrixXd& B, Eigen::MatrixXd& C, Eigen::MatrixXd& D) const {
  const int nx = num_states(), nm = static_cast<int>(measured_outputs().size()),
            nu = static_cast<int>(commanded_inputs().size());
  A.resize(nx, nx);
  B.resize(nx, nm);
  C.resize(nu, nx);
  D.resize(nu, nm);
  Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, nx);
  Eigen::VectorXd mv = Eigen::Map<const Eigen::VectorXd>(m, nm);
  Eigen::VectorXd fp(nx), fm(nx), gp(nu), gm(nu);
  auto column = [&](Eigen::VectorXd& z, int j, Eigen::MatrixXd& F, Eigen::MatrixXd& G) {
    const double h = 1e-6 * std::max(1.0, std::fabs(z[j]));
    const double z0 = z[j];
    z[j] = z0 + h;
    evaluate(t, xv.data(), mv.data(), fp.data(), gp.data());
    z[j] = z0 - h;
    evaluate(t, xv.data(), mv.data(), fm.data(), gm.data());
    z[j] = z0;
    F.col(j) = (fp - fm) / (2 * h);
    G.col(j) = (gp - gm) / (2 * h);
  };
  for (int j = 0; j < nx; ++j) column(xv, j, A, C);
  for (int j = 0; j < nm; ++j) column(mv, j, B, D);
}

void Feedback::initial_states(double, const double*, double* x0) const {
  for (int i = 0; i < num_states(); ++i) x0[i] = 0.0;
}

void MultibodyDae::set_feedback(Feedback* fb) {
  fb_ = nullptr;
  nc_ = 0;
  measure_.reset();
  if (!fb) return;
  const int ni = static_cast<int>(model_.inputs.size());
  for (int i : fb->commanded_inputs())
    if (i < 0 || i >= ni) throw Error("feedback: commanded input index out of range");
  measure_ = std::make_unique<OutputEvaluator>(model_, fb->measured_outputs());
  const int n0 = model_.ny();
  ybuf_ = Eigen::VectorXd::Zero(n0);
  ypbuf_ = Eigen::VectorXd::Zero(n0);
  m_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fb->measured_outputs().size()));
  uc_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fb->commanded_inputs().size()));
  xcdot_ = Eigen::VectorXd::Zero(fb->num_states());
  // A measured output that moves with a commanded input at fixed (y, y') closes an algebraic
  // loop through the plant (e.g. measuring the command itself): not supported.
  {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(ni);
    std::vector<double> v0, v1;
    evaluate(ybuf_.data(), u);
    measure_->evaluate(*this, ybuf_, ypbuf_, v0);
    for (std::size_t k = 0; k < fb->commanded_inputs().size(); ++k) {
      const int i = fb->commanded_inputs()[k];
      u.setZero();
      u[i] = 1.0;
      evaluate(ybuf_.data(), u);
      measure_->evaluate(*this, ybuf_, ypbuf_, v1);
      for (std::size_t j = 0; j < v0.size(); ++j)
        if (std::fabs(v1[j] - v0[j]) > 1e-12 * std::max(1.0, std::fabs(v0[j])))
          throw Error("the controller measures output '" +
                      model_.outputs[fb->measured_outputs()[j]].name +
                      "', which depends directly on the input '" + model_.inputs[i].name +
                      "' it commands (an algebraic loop); measure a state-dependent signal "
                      "instead");
    }
  }
  fb_ = fb;
  nc_ = fb->num_states();
}

void MultibodyDae::measure(const double* y, const double* yp) {
  const int n0 = model_.ny();
  ybuf_ = Eigen::Map<const Eigen::VectorXd>(y, n0);
  if (yp)
    ypbuf_ = Eigen::Map<const Eigen::VectorXd>(yp, n0);
  else
    ypbuf_.setZero();
  static thread_local std::vector<double> values;
  measure_->evaluate(*this, ybuf_, ypbuf_, values);
  for (std::size_t k = 0; k < values.size(); ++k) m_[static_cast<Eigen::Index>(k)] = values[k];
}

void MultibodyDae::closed_loop_inputs(const double* y, const double* yp, const Eigen::VectorXd& u,
                                      Eigen::VectorXd& u_plant, Eigen::VectorXd* measured,
                                      double* xcdot) {
  u_plant = u;
  if (!fb_) return;
  // Measured outputs do not depend on the commanded inputs directly (set_feedback), so the
  // kinematics and element values for the given u serve.
  evaluate(y, u);
  measure(y, yp);
  fb_->evaluate(t_, y + model_.ny(), m_.data(), xcdot, uc_.data());
  const auto& cmd = fb_->commanded_inputs();
  for (std::size_t k = 0; k < cmd.size(); ++k) u_plant[cmd[k]] = uc_[static_cast<Eigen::Index>(k)];
  if (measured) *measured = m_;
}

void MultibodyDae::residual(const double* y, const double* yp, const Eigen::VectorXd& u,
                            double* res) {
  if (!fb_) {
    plant_residual(y, yp, u, res);
    return;
  }
  closed_loop_inputs(y, yp, u, uf_, nullptr, xcdot_.data());
  const int n0 = model_.ny();
  plant_residual(y, yp, uf_, res);
  for (int i = 0; i < nc_; ++i) res[n0 + i] = yp[n0 + i] - xcdot_[i];
}

void MultibodyDae::jacobian(const double* y, const Eigen::VectorXd& u, double cj, double* J) {
  if (!fb_) {
    plant_jacobian(y, u, cj, J);
    return;
  }
  jyp_ = Eigen::VectorXd::Zero(size());
  jacobian(y, jyp_.data(), u, cj, J);
}

void MultibodyDae::jacobian(const double* y, const double* yp, const Eigen::VectorXd& u, double cj,
                            double* Jp) {
  if (!fb_) {
    plant_jacobian(y, u, cj, Jp);
    return;
  }
  const int n0 = model_.ny(), n = size(), nv = model_.nv();
  const int nm = static_cast<int>(m_.size()), nu = static_cast<int>(uc_.size());
  Eigen::Map<Eigen::MatrixXd> J(Jp, n, n);
  J.setZero();
  closed_loop_inputs(y, yp, u, uf_);
  const Eigen::VectorXd m0 = m_, uf0 = uf_;
  jplant_.resize(n0, n0);
  plant_jacobian(y, uf0, cj, jplant_.data());
  J.topLeftCorner(n0, n0) = jplant_;

  // dm/dy (positions, speeds, element states; the multipliers do not enter outputs) and
  // dm/dy' (only the accelerations v' enter), by central differences of the measurement map.
  Eigen::MatrixXd dm = Eigen::MatrixXd::Zero(nm, n0);
  Eigen::VectorXd yv = Eigen::Map<const Eigen::VectorXd>(y, n0);
  Eigen::VectorXd ypv = Eigen::Map<const Eigen::VectorXd>(yp, n0);
  for (int j = 0; j < model_.lambda_offset(); ++j) {
    const double h = 1e-7 * std::max(1.0, std::fabs(yv[j])), y0 = yv[j];
    yv[j] = y0 + h;
    evaluate(yv.data(), uf0);
    measure(yv.data(), ypv.data());
    const Eigen::VectorXd mp = m_;
    yv[j] = y0 - h;
    evaluate(yv.data(), uf0);
    measure(yv.data(), ypv.data());
    yv[j] = y0;
    dm.col(j) = (mp - m_) / (2 * h);
  }
  evaluate(yv.data(), uf0);
  for (int j = nv; j < 2 * nv; ++j) {
    const double a0 = ypv[j];
    ypv[j] = a0 + 1.0;  // the outputs are affine in v'
    measure(yv.data(), ypv.data());
    const Eigen::VectorXd mp = m_;
    ypv[j] = a0;
    measure(yv.data(), ypv.data());
    dm.col(j) += cj * (mp - m_);
  }

  // dF_plant/du_c by central differences of the plant residual.
  Eigen::MatrixXd Ru(n0, nu);
  Eigen::VectorXd rp(n0), rm(n0);
  const auto& cmd = fb_->commanded_inputs();
  for (int k = 0; k < nu; ++k) {
    Eigen::VectorXd up = uf0;
    const double h = 1e-6 * std::max(1.0, std::fabs(up[cmd[k]]));
    up[cmd[k]] += h;
    plant_residual(y, yp, up, rp.data());
    up[cmd[k]] -= 2 * h;
    plant_residual(y, yp, up, rm.data());
    Ru.col(k) = (rp - rm) / (2 * h);
  }

  Eigen::MatrixXd A, B, C, D;
  fb_->jacobians(t_, y + n0, m0.data(), A, B, C, D);
  J.topLeftCorner(n0, n0) += Ru * (D * dm);
  J.topRightCorner(n0, nc_) = Ru * C;
  J.bottomLeftCorner(nc_, n0) = -B * dm;
  J.bottomRightCorner(nc_, nc_) = cj * Eigen::MatrixXd::Identity(nc_, nc_) - A;
  // Leave data() evaluated at y for the plant's inputs, as residual() does.
  evaluate(y, uf0);
}

void MultibodyDae::consistent_rates(const double* y, const Eigen::VectorXd& u, double* yp) {
  if (!fb_) {
    plant_consistent_rates(y, u, yp);
    return;
  }
  const int n0 = model_.ny(), nu = static_cast<int>(uc_.size());
  const auto& cmd = fb_->commanded_inputs();
  const double* xc = y + n0;
  Eigen::VectorXd uf = u, ucmd(nu);
  // phi(u_c) = u_c - g(x_c, m(y, y'(u_c))) = 0. Without direct feedthrough g does not depend
  // on m and one evaluation is exact; otherwise Newton with a difference Jacobian (exact in
  // one step when the plant's rates are affine in the commands, as with linear controllers).
  auto g_of = [&](const Eigen::VectorXd& ucv) {
    for (int k = 0; k < nu; ++k) uf[cmd[k]] = ucv[k];
    plant_consistent_rates(y, uf, yp);
    measure(y, yp);
    Eigen::VectorXd g(nu);
    fb_->evaluate(t_, xc, m_.data(), nullptr, g.data());
    return g;
  };
  for (int k = 0; k < nu; ++k) ucmd[k] = u[cmd[k]];
  ucmd = g_of(ucmd);
  if (fb_->direct_feedthrough() && nu > 0) {
    bool converged = false;
    for (int it = 0; it < 20 && !converged; ++it) {
      const Eigen::VectorXd phi = ucmd - g_of(ucmd);
      const double scale = 1.0 + ucmd.cwiseAbs().maxCoeff();
      if (phi.cwiseAbs().maxCoeff() <= 1e-13 * scale) {
        converged = true;
        break;
      }
      Eigen::MatrixXd Jphi(nu, nu);
      for (int k = 0; k < nu; ++k) {
        Eigen::VectorXd up = ucmd;
        const double h = 1e-6 * std::max(1.0, std::fabs(up[k]));
        up[k] += h;
        Jphi.col(k) = ((up - g_of(up)) - phi) / h;
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(Jphi);
      if (!lu.isInvertible())
        throw Error(
            "the controller's direct feedthrough of accelerations makes the closed loop "
            "singular (I - D dm/du is not invertible): the accelerations are not "
            "determined");
      ucmd -= lu.solve(phi);
    }
    if (!converged)
      throw Error(
          "the consistent accelerations of the closed loop did not converge (Newton on "
          "the controller's commands with direct feedthrough)");
  }
  for (int k = 0; k < nu; ++k) uf[cmd[k]] = ucmd[k];
  plant_consistent_rates(y, uf, yp);
  measure(y, yp);
  uc_ = ucmd;
  fb_->evaluate(t_, xc, m_.data(), xcdot_.data(), nullptr);
  for (int i = 0; i < nc_; ++i) yp[n0 + i] = xcdot_[i];
}

}  // namespace vsim::core
