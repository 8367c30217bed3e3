// The equations of motion as an implicit DAE F(t, y, y') = 0 for SUNDIALS IDA, with
// y = [q, v, x] (coordinates, their rates, element states):
//   q' - v                 = 0                       (nv rows)
//   ID(q, v, v') - Q(q,v,x,u) = M(q) v' + C(q, v) - Q = 0   (nv rows, evaluated by RNEA)
//   x' - f(q, v, x, u)     = 0                       (nx rows)
// Every component is differential, so consistent initial values follow from one forward
// dynamics solve (consistent_rates) without IDACalcIC.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "vsim/core/data.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

class MultibodyDae {
 public:
  explicit MultibodyDae(const Model& model);

  const Model& model() const { return model_; }
  int size() const { return model_.ny(); }
  Data& data() { return data_; }

  /// F(y, y') for inputs u. Leaves data() holding the kinematics and element values of y.
  void residual(const double* y, const double* yp, const Eigen::VectorXd& u, double* res);

  /// J = dF/dy + cj dF/dy' (column-major n x n, overwritten). The mass matrix and the element
  /// stiffness/damping terms are exact; dropped are dM/dq v', the derivatives of the
  /// velocity-product and gravity terms with respect to q and v, the strut's f dG/dq and the
  /// lever-arm terms of point springs, line forces and moments (see
  /// docs/decisions.md: IDA needs only a Newton matrix; the accuracy is set by the residual).
  void jacobian(const double* y, const Eigen::VectorXd& u, double cj, double* J);

  /// Consistent y' for y: q' = v, v' = M^-1 (Q - C), x' = f. Leaves data() evaluated at y.
  void consistent_rates(const double* y, const Eigen::VectorXd& u, double* yp);

  /// Evaluates kinematics and elements at y (no dynamics). data().element_values current after.
  void evaluate(const double* y, const Eigen::VectorXd& u);

  /// Total mechanical energy: kinetic + gravity + element potential.
  double energy(const double* y, const Eigen::VectorXd& u);

 private:
  const Model& model_;
  Data data_;
  Eigen::VectorXd q_, v_, a_, xdot_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace vsim::core
