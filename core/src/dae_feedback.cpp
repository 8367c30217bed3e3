// The closed loop of MultibodyDae and a feedback (feedback.hpp): the extended residual, its
// Newton matrix and consistent rates with commands that may depend on accelerations.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "vsim/core/dae.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/lti/difference.hpp"

namespace vsim::core {

void Feedback::jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A,
                         Eigen::MatrixXd& B, Eigen::MatrixXd& C, Eigen::MatrixXd& D) const {
  lti::difference_jacobians([&](const double* xs, const double* ms, double* xdot,
                                double* u) { evaluate(t, xs, ms, xdot, u); },
                            num_states(), static_cast<int>(measured_outputs().size()),
                            static_cast<int>(commanded_inputs().size()), x, m, A, B, C, D);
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
  const int n0 = model_.ny(), nv = model_.nv(), nx = model_.nx();
  const auto nm = static_cast<Eigen::Index>(fb->measured_outputs().size());
  const auto nu = static_cast<Eigen::Index>(fb->commanded_inputs().size());
  ybuf_ = Eigen::VectorXd::Zero(n0);
  ypbuf_ = Eigen::VectorXd::Zero(n0);
  m_ = Eigen::VectorXd::Zero(nm);
  uc_ = Eigen::VectorXd::Zero(nu);
  uf_ = Eigen::VectorXd::Zero(ni);
  xcdot_ = Eigen::VectorXd::Zero(fb->num_states());
  // What the measurements can depend on: q and v always; element states only of the elements
  // whose quantities are measured (and only those elements need evaluating to measure).
  measured_elements_.clear();
  // (A combination's terms are earlier outputs, so the walk ends.)
  for (std::vector<int> todo = fb->measured_outputs(); !todo.empty();) {
    const Output& out = model_.outputs[todo.back()];
    todo.pop_back();
    if (out.kind == OutputKind::Combination)
      todo.insert(todo.end(), out.indices.begin(), out.indices.end());
    if (out.kind == OutputKind::ElementQuantity &&
        std::find(measured_elements_.begin(), measured_elements_.end(), out.index) ==
            measured_elements_.end())
      measured_elements_.push_back(out.index);
  }
  measure_columns_.clear();
  for (int j = 0; j < 2 * nv; ++j) measure_columns_.push_back(j);
  for (int e : measured_elements_)
    for (int k = 0; k < model_.elements[e]->num_states(); ++k)
      measure_columns_.push_back(2 * nv + model_.state_offset(e) + k);
  // A measured output that moves with a commanded input at fixed (y, y') closes an algebraic
  // loop through the plant (e.g. measuring the command itself): not supported.
  {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(ni);
    std::vector<double> v0, v1;
    evaluate(ybuf_.data(), u);
    measure_->evaluate(data_, ybuf_, ypbuf_, v0);
    for (std::size_t k = 0; k < fb->commanded_inputs().size(); ++k) {
      const int i = fb->commanded_inputs()[k];
      u.setZero();
      u[i] = 1.0;
      evaluate(ybuf_.data(), u);
      measure_->evaluate(data_, ybuf_, ypbuf_, v1);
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
  // Work space of the closed-loop Newton matrix, so that assembling it does not allocate.
  jplant_.resize(n0, n0);
  dm_.resize(nm, n0);
  ru_.resize(nv + nx, nu);
  d_dm_.resize(nu, n0);
  m0_.resize(nm);
  mp_.resize(nm);
  uf0_.resize(ni);
  yv_.resize(n0);
  rows_p_.resize(nv + nx);
  rows_m_.resize(nv + nx);
  jyp_ = Eigen::VectorXd::Zero(size());
  fb_lti_ = fb->linear_time_invariant();
  if (fb_lti_) {
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nc_), z = Eigen::VectorXd::Zero(nm);
    fb->jacobians(0.0, x0.data(), z.data(), fb_a_, fb_b_, fb_c_, fb_d_);
  }
}

void MultibodyDae::measure(const double* y, const double* yp) {
  const int n0 = model_.ny();
  ybuf_ = Eigen::Map<const Eigen::VectorXd>(y, n0);
  if (yp)
    ypbuf_ = Eigen::Map<const Eigen::VectorXd>(yp, n0);
  else
    ypbuf_.setZero();
  measure_->evaluate(data_, ybuf_.data(), ypbuf_.data(), m_.data());
}

void MultibodyDae::measured_forces(const double* y, const Eigen::VectorXd& u) {
  if (measured_elements_.empty()) return;
  const int nv = model_.nv();
  data_.u = u;
  const double* x = y + 2 * nv;
  for (int e : measured_elements_) {
    const int off = model_.state_offset(e);
    model_.elements[static_cast<std::size_t>(e)]->evaluate(
        model_, data_, x + off, u, xdot_.data() + off,
        data_.element_values[static_cast<std::size_t>(e)].data());
  }
}

void MultibodyDae::feedback_commands(const double* y, const double* yp, const Eigen::VectorXd& u,
                                     double* xcdot) {
  // Measured outputs do not depend on the commanded inputs directly (set_feedback), so the
  // kinematics and element values for the given u serve.
  measured_forces(y, u);
  measure(y, yp);
  fb_->evaluate(t_, y + model_.ny(), m_.data(), xcdot, uc_.data());
  uf_ = u;
  const auto& cmd = fb_->commanded_inputs();
  for (std::size_t k = 0; k < cmd.size(); ++k) uf_[cmd[k]] = uc_[static_cast<Eigen::Index>(k)];
}

void MultibodyDae::closed_loop_inputs(const double* y, const double* yp, const Eigen::VectorXd& u,
                                      Eigen::VectorXd& u_plant, Eigen::VectorXd* measured,
                                      double* xcdot) {
  if (!fb_) {
    u_plant = u;
    return;
  }
  kinematics(y);
  feedback_commands(y, yp, u, xcdot);
  u_plant = uf_;
  if (measured) *measured = m_;
}

void MultibodyDae::residual(const double* y, const double* yp, const Eigen::VectorXd& u,
                            double* res) {
  // One position/velocity stage for both the measurements and the plant (MuJoCo's
  // mj_fwdPosition / mj_fwdVelocity before mj_fwdActuation): the commands change only the forces.
  kinematics(y);
  residual_at_kinematics(y, yp, u, res);
}

void MultibodyDae::residual_at_kinematics(const double* y, const double* yp,
                                          const Eigen::VectorXd& u, double* res) {
  if (!fb_) {
    plant_residual_at_kinematics(y, yp, u, res);
    return;
  }
  feedback_commands(y, yp, u, xcdot_.data());
  const int n0 = model_.ny();
  plant_residual_at_kinematics(y, yp, uf_, res);
  for (int i = 0; i < nc_; ++i) res[n0 + i] = yp[n0 + i] - xcdot_[i];
}

void MultibodyDae::jacobian(const double* y, const Eigen::VectorXd& u, double cj, double* J) {
  if (jyp_.size() != size()) jyp_ = Eigen::VectorXd::Zero(size());
  jyp_.setZero();
  jacobian(y, jyp_.data(), u, cj, J);
}

void MultibodyDae::jacobian(const double* y, const double* yp, const Eigen::VectorXd& u, double cj,
                            double* Jp) {
  const bool by_difference = newton_ == NewtonMatrix::Difference;
  if (!fb_) {
    plant_jacobian(y, u, cj, Jp);
    if (by_difference) difference_columns(y, yp, u, cj, Jp);
    return;
  }
  const int n0 = model_.ny(), n = size(), nv = model_.nv(), nx = model_.nx();
  const int nu = static_cast<int>(uc_.size());
  Eigen::Map<Eigen::MatrixXd> J(Jp, n, n);
  J.setZero();
  kinematics(y);
  feedback_commands(y, yp, u, nullptr);
  m0_ = m_;
  uf0_ = uf_;
  plant_jacobian(y, uf0_, cj, jplant_.data());
  J.topLeftCorner(n0, n0) = jplant_;
  // Difference mode: the q and v columns of the whole closed loop at once (plant, measurements,
  // commands and controller rows); what follows then adds only the other columns' couplings.
  if (by_difference) difference_columns(y, yp, u, cj, Jp);  // leaves the kinematics at y

  // dm/dy and dm/dy' by forward differences of the measurement map, over the columns it can
  // depend on (q, v and the measured elements' states; the multipliers never enter outputs).
  // The matrix only drives Newton (linearisation differences the loop itself, by Richardson),
  // so sqrt(eps) forward steps suffice: errors near 1e-8 relative (Dennis & Schnabel 1996,
  // sec. 5.4), at half the evaluations of central ones.
  const double rel = 1.4901161193847656e-08;
  dm_.setZero();
  yv_ = Eigen::Map<const Eigen::VectorXd>(y, n0);
  kinematics(y);  // m at y, from the same stages as the perturbed evaluations
  measured_forces(y, uf0_);
  measure(y, yp);
  mp_ = m_;
  for (int j : measure_columns_) {
    if (by_difference && j < 2 * nv) continue;  // in the differenced columns already
    const double y0 = yv_[j];
    yv_[j] = y0 + rel * std::max(1.0, std::fabs(y0));
    const double h = yv_[j] - y0;  // the step as represented
    kinematics(yv_.data());
    measured_forces(yv_.data(), uf0_);
    measure(yv_.data(), yp);
    yv_[j] = y0;
    dm_.col(j) = (m_ - mp_) / h;
  }
  kinematics(y);
  measured_forces(y, uf0_);
  for (int j = nv; j < 2 * nv; ++j) {
    ypbuf_ = Eigen::Map<const Eigen::VectorXd>(yp, n0);
    ypbuf_[j] += 1.0;  // the outputs are affine in v'
    measure_->evaluate(data_, y, ypbuf_.data(), mp_.data());
    ypbuf_[j] -= 1.0;
    measure_->evaluate(data_, y, ypbuf_.data(), m_.data());
    dm_.col(j) += cj * (mp_ - m_);
  }

  // dF/du_c: the commands enter only the force rows [ID - Q; x' - f], by forward differences
  // of the force stage at the current kinematics (sqrt(eps) steps, as above).
  const auto& cmd = fb_->commanded_inputs();
  if (nu > 0) force_rows(y, yp, uf0_, rows_m_.data());
  for (int k = 0; k < nu; ++k) {
    const int i = cmd[static_cast<std::size_t>(k)];
    uf_ = uf0_;
    uf_[i] += rel * std::max(1.0, std::fabs(uf0_[i]));
    const double h = uf_[i] - uf0_[i];
    force_rows(y, yp, uf_, rows_p_.data());
    ru_.col(k) = (rows_p_ - rows_m_) / h;
  }

  if (!fb_lti_) fb_->jacobians(t_, y + n0, m0_.data(), fb_a_, fb_b_, fb_c_, fb_d_);
  d_dm_.noalias() = fb_d_ * dm_;
  J.block(nv, 0, nv + nx, n0).noalias() += ru_ * d_dm_;
  J.block(nv, n0, nv + nx, nc_).noalias() = ru_ * fb_c_;
  J.bottomLeftCorner(nc_, n0).noalias() -= fb_b_ * dm_;
  J.bottomRightCorner(nc_, nc_) = -fb_a_;
  J.bottomRightCorner(nc_, nc_).diagonal().array() += cj;
  // Leave data() evaluated at y for the plant's inputs, as residual() does.
  uf_ = uf0_;
  forces(y, uf0_);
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
