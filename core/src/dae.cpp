#include "vsim/core/dae.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/QR>

#include "vsim/core/algorithms.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/outputs.hpp"

namespace vsim::core {

namespace {

/// a == b bit for bit (and of the same size): the key of the q-only caches.
bool same(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::equal(a.data(), a.data() + a.size(), b.data());
}

}  // namespace

MultibodyDae::~MultibodyDae() = default;

MultibodyDae::MultibodyDae(const Model& model) : model_(model), data_(model), scratch_(model.nv()) {
  if (!model.finalized()) throw Error("model '" + model.name + "' is not finalized");
  q_.resize(model.nv());
  v_.resize(model.nv());
  a_.resize(model.nv());
  xdot_.resize(model.nx());
}

void MultibodyDae::evaluate(const double* y, const Eigen::VectorXd& u) {
  kinematics(y);
  forces(y, u);
}

void MultibodyDae::kinematics(const double* y) {
  const int nv = model_.nv();
  // The kinematics depend on (q, v) only: kept while both are bit for bit the same (an output
  // row after a step, linearisation columns of element states and inputs).
  if (kin_valid_ && std::equal(y, y + nv, q_.data()) && std::equal(y + nv, y + 2 * nv, v_.data()))
    return;
  if (kin_valid_) {  // data_ holds the kinematics of q_: recompute only the joints that moved
    kin_q_ = Eigen::Map<const Eigen::VectorXd>(y, nv);
    kin_v_ = Eigen::Map<const Eigen::VectorXd>(y + nv, nv);
    update_kinematics(model_, data_, kin_q_, q_, kin_v_, v_);
    q_ = kin_q_;
    v_ = kin_v_;
    return;
  }
  q_ = Eigen::Map<const Eigen::VectorXd>(y, nv);
  v_ = Eigen::Map<const Eigen::VectorXd>(y + nv, nv);
  forward_kinematics(model_, data_, q_, v_);
  kin_valid_ = true;
}

void MultibodyDae::forces(const double* y, const Eigen::VectorXd& u) {
  const int nv = model_.nv();
  for (auto& f : data_.f_ext) f.setZero();
  data_.u = u;
  const double* x = y + 2 * nv;
  for (std::size_t e = 0; e < model_.elements.size(); ++e) {
    const int off = model_.state_offset(static_cast<int>(e));
    model_.elements[e]->evaluate(model_, data_, x + off, u, xdot_.data() + off,
                                 data_.element_values[e].data());
  }
}

void MultibodyDae::plant_residual(const double* y, const double* yp, const Eigen::VectorXd& u,
                                  double* res) {
  kinematics(y);
  plant_residual_at_kinematics(y, yp, u, res);
}

void MultibodyDae::force_rows(const double* y, const double* yp, const Eigen::VectorXd& u,
                              double* rows) {
  const int nv = model_.nv(), nx = model_.nx();
  forces(y, u);
  a_ = Eigen::Map<const Eigen::VectorXd>(yp + nv, nv);
  rnea(model_, data_, a_);
  for (int i = 0; i < nv; ++i) rows[i] = data_.tau[i];
  for (int i = 0; i < nx; ++i) rows[nv + i] = yp[2 * nv + i] - xdot_[i];
}

void MultibodyDae::plant_residual_at_kinematics(const double* y, const double* yp,
                                                const Eigen::VectorXd& u, double* res) {
  const int nv = model_.nv(), nx = model_.nx();
  forces(y, u);
  a_ = Eigen::Map<const Eigen::VectorXd>(yp + nv, nv);
  rnea(model_, data_, a_);
  for (int i = 0; i < nv; ++i) {
    res[i] = yp[i] - y[nv + i];
    res[nv + i] = data_.tau[i];
  }
  for (int i = 0; i < nx; ++i) res[2 * nv + i] = yp[2 * nv + i] - xdot_[i];
  if (!model_.constrained()) return;
  if (!constraint_rows_) {
    for (int i = model_.lambda_offset(); i < model_.ny(); ++i) res[i] = 0.0;
    return;
  }
  // g, G v, A v and the multipliers' generalized forces without forming G and A (the Newton
  // matrix forms them, once per matrix).
  update_motion_subspaces(model_, data_);
  const int lo = model_.lambda_offset(), mo = model_.mu_offset(), ao = model_.lambda_a_offset();
  constraint_residual(model_, data_, y + lo, y + mo, y + ao, ct_, res, res + nv, res + lo, res + mo,
                      res + ao);
}

void MultibodyDae::evaluate_constraint_terms(bool with_bias) {
  // g, G, A depend on q; the bias terms Gdot v, Adot v on (q, v) as well.
  if (same(ct_q_, q_) && (!with_bias || (ct_bias_ && same(ct_v_, v_)))) return;
  update_motion_subspaces(model_, data_);
  evaluate_constraints(model_, data_, ct_, with_bias);
  ct_q_ = q_;
  ct_v_ = v_;
  ct_bias_ = with_bias;
}

void MultibodyDae::plant_jacobian(const double* y, const Eigen::VectorXd& u, double cj,
                                  double* Jp) {
  const int nv = model_.nv(), n = model_.ny();
  Eigen::Map<Eigen::MatrixXd> J(Jp, n, n);
  J.setZero();
  evaluate(y, u);
  mass_matrix();
  update_motion_subspaces(model_, data_);
  for (int i = 0; i < nv; ++i) {
    J(i, i) = cj;
    J(i, nv + i) = -1.0;
  }
  J.block(nv, nv, nv, nv) = cj * data_.M;
  for (int i = 2 * nv; i < model_.lambda_offset(); ++i) J(i, i) = cj;
  const double* x = y + 2 * nv;
  for (std::size_t e = 0; e < model_.elements.size(); ++e) {
    const int off = model_.state_offset(static_cast<int>(e));
    JacobianView view{J, nv, 2 * nv + off, scratch_};
    model_.elements[e]->add_jacobian(model_, data_, x + off, u, view);
  }
  if (!model_.constrained()) return;
  // Exact first-derivative blocks of the GGL rows; dropped are the second-derivative terms
  // d(G^T mu)/dq, d(G^T lambda + A^T lambda_A)/dq and d(G v)/dq, d(A v)/dq, which vanish with
  // the multipliers and G v, A v on the solution (the Newton matrix need not be exact).
  const int ng = model_.num_position_constraints(), na = model_.num_speed_constraints();
  evaluate_constraint_terms(false);
  const int lo = model_.lambda_offset(), mo = model_.mu_offset(), ao = model_.lambda_a_offset();
  J.block(0, mo, nv, ng) = ct_.G.transpose();
  J.block(nv, lo, nv, ng) = ct_.G.transpose();
  J.block(nv, ao, nv, na) = ct_.A.transpose();
  J.block(lo, 0, ng, nv) = ct_.G;
  J.block(mo, nv, ng, nv) = ct_.G;
  J.block(ao, nv, na, nv) = ct_.A;
}

void MultibodyDae::difference_columns(const double* y, const double* yp, const Eigen::VectorXd& u,
                                      double cj, double* Jp) {
  const int n = size(), nv = model_.nv();
  Eigen::Map<Eigen::MatrixXd> J(Jp, n, n);
  if (fd_y_.size() != n) {
    fd_y_.resize(n);
    fd_r0_.resize(n);
    fd_r1_.resize(n);
  }
  fd_y_ = Eigen::Map<const Eigen::VectorXd>(y, n);
  residual(fd_y_.data(), yp, u, fd_r0_.data());
  // sqrt(eps) relative steps: truncation and rounding errors both near 1e-8 relative, far below
  // what Newton's convergence needs (Dennis & Schnabel 1996, sec. 5.4).
  const double rel = 1.4901161193847656e-08;
  for (int j = 0; j < 2 * nv; ++j) {
    const double y0 = fd_y_[j];
    const double h = rel * std::max(1.0, std::fabs(y0));
    fd_y_[j] = y0 + h;
    const double hh = fd_y_[j] - y0;  // the step as represented
    residual(fd_y_.data(), yp, u, fd_r1_.data());
    fd_y_[j] = y0;
    J.col(j) = (fd_r1_ - fd_r0_) / hh;
  }
  for (int j = 0; j < nv; ++j) J(j, j) += cj;
  J.block(nv, nv, nv, nv) += cj * data_.M;
  // Leave data_ at y, as residual() does.
  residual(fd_y_.data(), yp, u, fd_r1_.data());
}

void MultibodyDae::mass_matrix() {
  // M depends on q only: kept while q is bit for bit the same (linearisation perturbs the
  // speeds, states and inputs about one configuration many times).
  if (same(m_q_, q_)) return;
  crba(model_, data_);
  m_q_ = q_;
}

void MultibodyDae::plant_consistent_rates(const double* y, const Eigen::VectorXd& u, double* yp) {
  const int nv = model_.nv(), nx = model_.nx();
  evaluate(y, u);
  a_.setZero();
  rnea(model_, data_, a_);  // tau = C - Q
  mass_matrix();
  if (model_.constrained()) {
    solve_kkt(u);
    const int ng = model_.num_position_constraints();
    const Eigen::Map<const Eigen::VectorXd> mu(y + model_.mu_offset(), ng);
    Eigen::Map<Eigen::VectorXd> qd(yp, nv);
    qd = v_ - ct_.G.transpose() * mu;
    for (int i = 0; i < nv; ++i) yp[nv + i] = a_[i];
    for (int i = 0; i < nx; ++i) yp[2 * nv + i] = xdot_[i];
    for (int i = model_.lambda_offset(); i < model_.ny(); ++i) yp[i] = 0.0;
    return;
  }
  if (!(kkt_valid_ && same(kkt_q_, q_))) {  // without constraints llt_ holds M's factor
    kkt_valid_ = false;
    llt_.compute(data_.M);
    if (llt_.info() != Eigen::Success)
      throw Error("the mass matrix of model '" + model_.name + "' is not positive definite here");
    kkt_q_ = q_;
    kkt_valid_ = true;
  }
  a_ = llt_.solve(-data_.tau);
  for (int i = 0; i < nv; ++i) {
    yp[i] = y[nv + i];
    yp[nv + i] = a_[i];
  }
  for (int i = 0; i < nx; ++i) yp[2 * nv + i] = xdot_[i];
}

void MultibodyDae::solve_kkt(const Eigen::VectorXd& /*u*/) {
  // [M  G^T A^T] [v'      ]   [-(C - Q)   ]
  // [G   0   0 ] [lambda  ] = [-Gdot v    ]   (g'' = G v' + Gdot v = 0)
  // [A   0   0 ] [lambda_A]   [-Adot v    ]   ((A v)' = A v' + Adot v = 0)
  // Needs data_.tau = C - Q (rnea with v' = 0) and data_.M.
  const int nv = model_.nv(), ng = model_.num_position_constraints(),
            na = model_.num_speed_constraints(), nc = ng + na;
  evaluate_constraint_terms(true);
  kkt_rhs_.resize(nv + nc);
  kkt_rhs_ << -data_.tau, -ct_.Gdot_v, -ct_.Adot_v;
  kkt_sol_.resize(nv + nc);
  if (solve_kkt_range_space()) {
    a_ = kkt_sol_.head(nv);
    return;
  }
  // A mass matrix that is singular by itself (a massless body held by the constraints) or
  // nearly redundant constraints: the whole KKT matrix by full-pivoting LU, which also tells a
  // singular system apart.
  kkt_.setZero(nv + nc, nv + nc);
  kkt_.topLeftCorner(nv, nv) = data_.M;
  kkt_.block(nv, 0, ng, nv) = ct_.G;
  kkt_.block(nv + ng, 0, na, nv) = ct_.A;
  kkt_.block(0, nv, nv, nc) = kkt_.block(nv, 0, nc, nv).transpose();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt_);
  if (!lu.isInvertible())
    throw Error("the constrained equations of motion of model '" + model_.name +
                "' are singular here: the constraints are redundant or a permitted motion moves "
                "no mass");
  kkt_sol_ = lu.solve(kkt_rhs_);
  a_ = kkt_sol_.head(nv);
}

namespace {

/// True when the Cholesky factor's diagonal is positive and spread by less than 1e6 (the
/// factored matrix's condition number below about 1e12).
bool well_conditioned(const Eigen::LLT<Eigen::MatrixXd>& llt) {
  if (llt.info() != Eigen::Success) return false;
  const auto d = llt.matrixLLT().diagonal();
  if (d.size() == 0) return true;
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  return lo > 0.0 && lo >= 1e-6 * hi;
}

}  // namespace

bool MultibodyDae::solve_kkt_range_space() {
  // The range-space (Schur complement) method (Nocedal & Wright, Numerical Optimization, 2nd
  // ed., sec. 16.2) on the augmented system: with C = [G; A], C v' = b2 gives
  //   (M + rho C^T C) v' + C^T lambda = b1 + rho C^T b2,
  // the same solution for any rho, and Mr = M + rho C^T C is positive definite even where M is
  // singular (massless links closing a loop) as long as M is positive definite on the null
  // space of C, which is what makes the KKT matrix regular. Then with Mr = L L^T,
  //   S = C Mr^-1 C^T = Y^T Y, Y = L^-1 C^T;  S lambda = C Mr^-1 b1r - b2;  v' = Mr^-1 (b1r - C^T
  //   lambda).
  // It factors an nv and an nc matrix instead of the (nv + nc) KKT matrix. Taken only when both
  // factors are well conditioned, so its accuracy is that of the full solve.
  const int nv = model_.nv(), ng = model_.num_position_constraints(),
            na = model_.num_speed_constraints(), nc = ng + na;
  // The factors depend on q only (M, G, A): kept while q is bit for bit the same.
  if (!(kkt_valid_ && same(kkt_q_, q_))) {
    kkt_valid_ = false;
    kkt_ct_.resize(nv, nc);
    kkt_ct_.leftCols(ng) = ct_.G.transpose();
    kkt_ct_.rightCols(na) = ct_.A.transpose();
    const double cmax = kkt_ct_.colwise().squaredNorm().maxCoeff();
    if (!(cmax > 0.0)) return false;
    kkt_rho_ = data_.M.diagonal().cwiseAbs().maxCoeff() / cmax;
    kkt_s_ = data_.M;  // Mr, then the Schur complement
    kkt_s_.selfadjointView<Eigen::Lower>().rankUpdate(kkt_ct_, kkt_rho_);
    llt_.compute(kkt_s_);
    if (!well_conditioned(llt_)) return false;
    kkt_y_ = kkt_ct_;
    llt_.matrixL().solveInPlace(kkt_y_);  // Y = L^-1 C^T
    kkt_s_.resize(nc, nc);
    kkt_s_.setZero();
    kkt_s_.selfadjointView<Eigen::Lower>().rankUpdate(kkt_y_.transpose());
    schur_llt_.compute(kkt_s_);
    if (!well_conditioned(schur_llt_)) return false;
    kkt_q_ = q_;
    kkt_valid_ = true;
  }
  kkt_w_ = kkt_rhs_.head(nv);
  kkt_w_.noalias() += kkt_rho_ * (kkt_ct_ * kkt_rhs_.tail(nc));  // b1r = b1 + rho C^T b2
  llt_.matrixL().solveInPlace(kkt_w_);                           // L^-1 b1r
  auto lambda = kkt_sol_.tail(nc);
  lambda.noalias() = kkt_y_.transpose() * kkt_w_;
  lambda -= kkt_rhs_.tail(nc);
  schur_llt_.solveInPlace(lambda);
  kkt_w_.noalias() -= kkt_y_ * lambda;  // L^-1 (b1r - C^T lambda)
  llt_.matrixU().solveInPlace(kkt_w_);
  kkt_sol_.head(nv) = kkt_w_;
  return true;
}

std::vector<int> MultibodyDae::dependent_coordinates(const Eigen::MatrixXd& C,
                                                     const std::vector<int>& preferred,
                                                     const std::vector<bool>& keep,
                                                     const char* what) const {
  // Column-pivoted Householder QR (Golub & Van Loan, Matrix Computations, 4th ed., 5.4.2) of C
  // with weighted columns: the pivots are the dependent coordinates. Preferred coordinates
  // are weighted up, coordinates the user gave values for are weighted down.
  const int nv = model_.nv();
  Eigen::MatrixXd W = C;
  for (int d = 0; d < nv; ++d) {
    double w = 1.0;
    if (std::find(preferred.begin(), preferred.end(), d) != preferred.end()) w = 1e3;
    if (!keep.empty() && keep[d]) w = 1e-3;
    W.col(d) *= w;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  qr.setThreshold(1e-10);
  if (qr.rank() < C.rows()) {
    std::ostringstream os;
    os << "the " << what << " constraints of model '" << model_.name
       << "' are not independent at this configuration (" << C.rows() << " constraints, rank "
       << qr.rank() << ")";
    throw Error(os.str());
  }
  std::vector<int> dep;
  for (Eigen::Index k = 0; k < C.rows(); ++k) dep.push_back(qr.colsPermutation().indices()[k]);
  return dep;
}

std::vector<int> MultibodyDae::preferred_dependents(bool with_speed) const {
  std::vector<int> preferred;
  for (const auto& c : model_.position_constraints)
    preferred.insert(preferred.end(), c.preferred_dependent.begin(), c.preferred_dependent.end());
  if (with_speed)
    for (const auto& c : model_.speed_constraints)
      preferred.insert(preferred.end(), c.preferred_dependent.begin(), c.preferred_dependent.end());
  return preferred;
}

void MultibodyDae::close_positions(double* y, const std::vector<int>& dep) {
  // Newton on g(q) = 0 in the dependent coordinates.
  const int ng = model_.num_position_constraints();
  if (ng == 0) return;
  // The constraints depend on the kinematics only: no force stage.
  kinematics(y);
  if (same(closed_q_, q_) && same(ct_q_, q_)) return;  // closed already
  evaluate_constraint_terms(false);
  const double tol = 1e-13;
  double err = ct_.g.cwiseAbs().maxCoeff();
  for (int it = 0; it < 50 && err > tol; ++it) {
    Eigen::MatrixXd Gd(ng, ng);
    for (int k = 0; k < ng; ++k) Gd.col(k) = ct_.G.col(dep[static_cast<std::size_t>(k)]);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(Gd);
    if (!lu.isInvertible()) break;
    const Eigen::VectorXd dq = lu.solve(-ct_.g);
    for (int k = 0; k < ng; ++k) y[dep[static_cast<std::size_t>(k)]] += dq[k];
    kinematics(y);
    evaluate_constraint_terms(false);
    err = ct_.g.cwiseAbs().maxCoeff();
  }
  if (err <= 1e-10) closed_q_ = q_;
  if (!(err <= 1e-10)) {
    std::ostringstream os;
    // Each loop's residual, so the user sees which loop the initial position cannot close.
    os << "cannot assemble the loops from this initial position (model '" << model_.name
       << "', largest |g| = " << err << " m after Newton); residual of each loop:";
    for (int k = 0; k < ng; ++k)
      os << (k ? "," : "") << " '" << model_.position_constraints[static_cast<std::size_t>(k)].name
         << "' " << ct_.g[k] << " m";
    throw Error(os.str());
  }
}

void MultibodyDae::project_velocities(double* y, const std::vector<int>& dep,
                                      bool constraints_current) {
  // Solve [G; A] v = 0 for the dependent components of v. G and A depend on q only.
  const int nv = model_.nv(),
            nc = model_.num_position_constraints() + model_.num_speed_constraints();
  if (!constraints_current) {
    kinematics(y);
    evaluate_constraint_terms(false);
  }
  Eigen::MatrixXd C(nc, nv);
  C << ct_.G, ct_.A;
  Eigen::Map<Eigen::VectorXd> v(y + nv, nv);
  Eigen::MatrixXd Cd(nc, nc);
  for (int k = 0; k < nc; ++k) Cd.col(k) = C.col(dep[static_cast<std::size_t>(k)]);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(Cd);  // Cd is the QR-chosen, invertible block
  const Eigen::VectorXd dv = lu.solve(-(C * v));
  for (int k = 0; k < nc; ++k) v[dep[static_cast<std::size_t>(k)]] += dv[k];
}

void MultibodyDae::finish_consistent(double* y, const Eigen::VectorXd& u, double* yp) {
  // Accelerations and multipliers from the KKT system; mu = 0.
  const int nv = model_.nv(), ng = model_.num_position_constraints(),
            na = model_.num_speed_constraints();
  for (int i = model_.mu_offset(); i < model_.lambda_a_offset(); ++i) y[i] = 0.0;
  consistent_rates(y, u, yp);
  for (int k = 0; k < ng; ++k) y[model_.lambda_offset() + k] = kkt_sol_[nv + k];
  for (int k = 0; k < na; ++k) y[model_.lambda_a_offset() + k] = kkt_sol_[nv + ng + k];
}

CoordinatePartition MultibodyDae::partition(const double* y, const Eigen::VectorXd& u,
                                            const std::vector<bool>& keep_q,
                                            const std::vector<bool>& keep_v) {
  CoordinatePartition p;
  (void)u;  // the constraints depend on the kinematics only
  kinematics(y);
  evaluate_constraint_terms(false);
  if (model_.num_position_constraints() > 0)
    p.dependent_q = dependent_coordinates(ct_.G, preferred_dependents(false), keep_q, "position");
  if (model_.constrained()) {
    Eigen::MatrixXd C(model_.num_position_constraints() + model_.num_speed_constraints(),
                      model_.nv());
    C << ct_.G, ct_.A;
    p.dependent_v =
        dependent_coordinates(C, preferred_dependents(true), keep_v, "position and speed");
  }
  return p;
}

void MultibodyDae::make_consistent(double* y, const Eigen::VectorXd& u, double* yp,
                                   const std::vector<bool>& keep_q,
                                   const std::vector<bool>& keep_v) {
  if (!model_.constrained()) {
    consistent_rates(y, u, yp);
    return;
  }
  // The velocity partition is chosen after the positions are closed, at the new configuration.
  close_positions(y, partition(y, u, keep_q, keep_v).dependent_q);
  // partition() leaves the constraint terms at the closed positions.
  project_velocities(y, partition(y, u, keep_q, keep_v).dependent_v, true);
  finish_consistent(y, u, yp);
}

void MultibodyDae::complete(double* y, const Eigen::VectorXd& u, double* yp,
                            const CoordinatePartition& p) {
  if (!model_.constrained()) {
    consistent_rates(y, u, yp);
    return;
  }
  close_positions(y, p.dependent_q);
  // close_positions() leaves the constraint terms at the closed positions when there are any.
  project_velocities(y, p.dependent_v, model_.num_position_constraints() > 0);
  finish_consistent(y, u, yp);
}

std::pair<double, double> MultibodyDae::constraint_violation(const double* y) {
  if (!model_.constrained()) return {0.0, 0.0};
  kinematics(y);
  return constraint_violation_at_kinematics();
}

std::pair<double, double> MultibodyDae::constraint_violation_at_kinematics() {
  if (!model_.constrained()) return {0.0, 0.0};
  return constraint_drift(model_, data_);  // no Jacobians: an output row's cost
}

double MultibodyDae::energy(const double* y, const Eigen::VectorXd& u) {
  evaluate(y, u);
  double E = kinetic_energy(model_, data_) + gravity_potential_energy(model_, data_);
  const double* x = y + 2 * model_.nv();
  for (std::size_t e = 0; e < model_.elements.size(); ++e)
    E += model_.elements[e]->potential_energy(model_, data_,
                                              x + model_.state_offset(static_cast<int>(e)));
  return E;
}

}  // namespace vsim::core
