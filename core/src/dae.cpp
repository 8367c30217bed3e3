#include "vsim/core/dae.hpp"

#include "vsim/core/algorithms.hpp"
#include "vsim/core/element.hpp"

namespace vsim::core {

MultibodyDae::MultibodyDae(const Model& model) : model_(model), data_(model) {
  if (!model.finalized()) throw Error("model '" + model.name + "' is not finalized");
  q_.resize(model.nv());
  v_.resize(model.nv());
  a_.resize(model.nv());
  xdot_.resize(model.nx());
}

void MultibodyDae::evaluate(const double* y, const Eigen::VectorXd& u) {
  const int nv = model_.nv();
  q_ = Eigen::Map<const Eigen::VectorXd>(y, nv);
  v_ = Eigen::Map<const Eigen::VectorXd>(y + nv, nv);
  forward_kinematics(model_, data_, q_, v_);
  for (auto& f : data_.f_ext) f.setZero();
  data_.u = u;
  const double* x = y + 2 * nv;
  for (std::size_t e = 0; e < model_.elements.size(); ++e) {
    const int off = model_.state_offset(static_cast<int>(e));
    model_.elements[e]->evaluate(model_, data_, x + off, u, xdot_.data() + off,
                                 data_.element_values[e].data());
  }
}

void MultibodyDae::residual(const double* y, const double* yp, const Eigen::VectorXd& u,
                            double* res) {
  const int nv = model_.nv(), nx = model_.nx();
  evaluate(y, u);
  a_ = Eigen::Map<const Eigen::VectorXd>(yp + nv, nv);
  rnea(model_, data_, a_);
  for (int i = 0; i < nv; ++i) {
    res[i] = yp[i] - y[nv + i];
    res[nv + i] = data_.tau[i];
  }
  for (int i = 0; i < nx; ++i) res[2 * nv + i] = yp[2 * nv + i] - xdot_[i];
}

void MultibodyDae::jacobian(const double* y, const Eigen::VectorXd& u, double cj, double* Jp) {
  const int nv = model_.nv(), n = size();
  Eigen::Map<Eigen::MatrixXd> J(Jp, n, n);
  J.setZero();
  evaluate(y, u);
  crba(model_, data_);
  update_motion_subspaces(model_, data_);
  for (int i = 0; i < nv; ++i) {
    J(i, i) = cj;
    J(i, nv + i) = -1.0;
  }
  J.block(nv, nv, nv, nv) = cj * data_.M;
  for (int i = 2 * nv; i < n; ++i) J(i, i) = cj;
  const double* x = y + 2 * nv;
  for (std::size_t e = 0; e < model_.elements.size(); ++e) {
    const int off = model_.state_offset(static_cast<int>(e));
    JacobianView view{J, nv, 2 * nv + off};
    model_.elements[e]->add_jacobian(model_, data_, x + off, u, view);
  }
}

void MultibodyDae::consistent_rates(const double* y, const Eigen::VectorXd& u, double* yp) {
  const int nv = model_.nv(), nx = model_.nx();
  evaluate(y, u);
  a_.setZero();
  rnea(model_, data_, a_);  // tau = C - Q
  crba(model_, data_);
  llt_.compute(data_.M);
  if (llt_.info() != Eigen::Success)
    throw Error("the mass matrix of model '" + model_.name + "' is not positive definite here");
  a_ = llt_.solve(-data_.tau);
  for (int i = 0; i < nv; ++i) {
    yp[i] = y[nv + i];
    yp[nv + i] = a_[i];
  }
  for (int i = 0; i < nx; ++i) yp[2 * nv + i] = xdot_[i];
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
