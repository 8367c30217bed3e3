// The equations of motion as an implicit DAE F(t, y, y') = 0 for SUNDIALS IDA, with
// y = [q, v, x] (coordinates, their rates, element states):
//   q' - v                 = 0                       (nv rows)
//   ID(q, v, v') - Q(q,v,x,u) = M(q) v' + C(q, v) - Q = 0   (nv rows, evaluated by RNEA)
//   x' - f(q, v, x, u)     = 0                       (nx rows)
// Every component is differential, so consistent initial values follow from one forward
// dynamics solve (consistent_rates) without IDACalcIC.
//
// With constraints (position g(q) = 0 with G = dg/dq, speed A(q) v = 0) y is extended by the
// multipliers to y = [q, v, x, lambda, mu, lambda_A] and the residual is the stabilised index-2
// form of Gear, Leimkuhler and Gupta (J. Comput. Appl. Math. 12, 1985, "GGL"):
//   q' - v + G^T mu                                  = 0   (nv rows)
//   M v' + C - Q + G^T lambda + A^T lambda_A         = 0   (nv rows, RNEA for M v' + C - Q)
//   x' - f                                            = 0   (nx rows)
//   g(q) = 0 (ng rows);  G v = 0 (ng rows);  A v = 0 (na rows).
// lambda, mu, lambda_A are algebraic (no derivative appears); mu is zero on the exact solution.
// -G^T lambda and -A^T lambda_A are the generalised constraint forces.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "vsim/core/constraints.hpp"

#include "vsim/core/data.hpp"
#include "vsim/core/element.hpp"
#include "vsim/core/feedback.hpp"
#include "vsim/core/model.hpp"

namespace vsim::core {

class OutputEvaluator;

/// A choice of dependent coordinates: `dependent_q` (one per position constraint) are solved
/// from g(q) = 0, `dependent_v` (one per position and speed constraint) from [G; A] v = 0.
/// The others are independent: the minimal coordinates of linearisation.
struct CoordinatePartition {
  std::vector<int> dependent_q, dependent_v;
};

/// How the Newton matrix J = dF/dy + cj dF/dy' is formed (docs/performance.md).
enum class NewtonMatrix {
  /// Analytic blocks only: mass matrix, element stiffness and damping, constraint Jacobians;
  /// drops the second-order terms (see jacobian()).
  Analytic,
  /// The q and v columns of dF/dy by forward differences of the whole residual, so every term
  /// is in (dM/dq v', Coriolis, gravity, geometric stiffness, d(G^T lambda)/dq, tyre and
  /// controller couplings); the other columns and the cj dF/dy' terms analytic.
  Difference,
};

class MultibodyDae {
 public:
  explicit MultibodyDae(const Model& model);
  ~MultibodyDae();
  MultibodyDae(const MultibodyDae&) = delete;
  MultibodyDae& operator=(const MultibodyDae&) = delete;

  const Model& model() const { return model_; }
  /// model().ny(), plus the feedback's states when one is attached (they come last in y).
  int size() const { return model_.ny() + nc_; }
  Data& data() { return data_; }

  /// Closes the loop through `feedback` (a controller; not owned, must outlive this DAE), or
  /// opens it again with nullptr. Throws Error when a measured output depends directly on a
  /// commanded input (an algebraic loop through the plant) or an index is out of range.
  /// See feedback.hpp for the extended residual.
  void set_feedback(Feedback* feedback);
  /// How jacobian() forms the Newton matrix (default NewtonMatrix::Analytic).
  void set_newton_matrix(NewtonMatrix kind) { newton_ = kind; }
  NewtonMatrix newton_matrix() const { return newton_; }
  Feedback* feedback() const { return fb_; }
  /// Time passed to the feedback (the residual of an autonomous plant does not need it).
  void set_time(double t) { t_ = t; }
  /// Index of the first feedback state in y (= model().ny()).
  int feedback_offset() const { return model_.ny(); }
  /// The inputs the plant sees at (y, y'): u with the commanded entries replaced by the
  /// feedback's commands (u itself without feedback). Also the measurements and the feedback
  /// state rates x_c' (size num feedback states), if wanted: one feedback evaluation for both.
  void closed_loop_inputs(const double* y, const double* yp, const Eigen::VectorXd& u,
                          Eigen::VectorXd& u_plant, Eigen::VectorXd* measured = nullptr,
                          double* xcdot = nullptr);

  /// F(y, y') for inputs u. Leaves data() holding the kinematics and element values of y.
  void residual(const double* y, const double* yp, const Eigen::VectorXd& u, double* res);
  /// residual() with kinematics(y) already done.
  void residual_at_kinematics(const double* y, const double* yp, const Eigen::VectorXd& u,
                              double* res);
  /// The constraints at the kinematics of the last kinematics() or evaluate(), with the
  /// velocity-product terms Gdot v, Adot v if with_bias.
  const ConstraintTerms& constraints_at_kinematics(bool with_bias) {
    evaluate_constraint_terms(with_bias);
    return ct_;
  }
  /// The constraints as last evaluated (by constraints_at_kinematics, residual, ...).
  const ConstraintTerms& constraint_terms() const { return ct_; }
  /// false: residual() leaves the constraint rows and the multiplier terms out (they are then
  /// zero), for the minimal-coordinate formulation, which meets the constraints by construction.
  void set_constraint_rows(bool on) { constraint_rows_ = on; }

  /// As jacobian(y, u, cj, J), with the rates y' at which IDA forms the Newton matrix (the
  /// feedback coupling through acceleration measurements depends on them).
  void jacobian(const double* y, const double* yp, const Eigen::VectorXd& u, double cj, double* J);

  /// J = dF/dy + cj dF/dy' (column-major n x n, overwritten). The mass matrix and the element
  /// stiffness/damping terms are exact; dropped are dM/dq v', the derivatives of the
  /// velocity-product and gravity terms with respect to q and v, the strut's f dG/dq and the
  /// lever-arm terms of point springs, line forces and moments (see
  /// docs/decisions.md: IDA needs only a Newton matrix; the accuracy is set by the residual).
  /// With a feedback attached, its coupling is added: the controller's own matrices (exact
  /// for LTI controllers), times the measurement sensitivities dm/dy, dm/dy' and the plant's
  /// dF/du_commanded, which are central differences (of the measurement map and the plant
  /// residual only). Rates y' = 0 are assumed for the acceleration terms of dm/dy here.
  void jacobian(const double* y, const Eigen::VectorXd& u, double cj, double* J);

  /// Consistent y' for y: q' = v, v' = M^-1 (Q - C), x' = f. Leaves data() evaluated at y.
  /// With a feedback whose commands depend directly on measured accelerations, v' and the
  /// commands solve an implicit equation: Newton on the commands (see decisions.md).
  /// With constraints v' comes from the KKT system (see make_consistent), q' = v - G^T mu and
  /// the multipliers' rates are zero.
  void consistent_rates(const double* y, const Eigen::VectorXd& u, double* yp);

  /// Makes y consistent with the constraints and computes y' (vsim's replacement for
  /// IDACalcIC, which does not handle index 2):
  ///  1. Newton on g(q) = 0 in the dependent coordinates (chosen by a column-pivoted QR of G,
  ///     preferring the constraints' preferred_dependent and avoiding coordinates in keep_q);
  ///  2. v projected onto G v = 0, A v = 0 by solving for its dependent components (partition
  ///     of [G; A] the same way, avoiding keep_v);
  ///  3. the KKT system [M C^T; C 0][v'; lambda] = [Q - C; -Cdot v] for v' and the multipliers,
  ///     mu = 0.
  /// keep_q / keep_v: size nv or empty. Throws Error when the constraints cannot be met.
  /// Without constraints this is consistent_rates().
  void make_consistent(double* y, const Eigen::VectorXd& u, double* yp,
                       const std::vector<bool>& keep_q = {}, const std::vector<bool>& keep_v = {});

  /// The dependent coordinates make_consistent() would choose at y (column-pivoted QR of G and
  /// of [G; A], preferring the constraints' preferred_dependent, avoiding keep_q / keep_v).
  CoordinatePartition partition(const double* y, const Eigen::VectorXd& u,
                                const std::vector<bool>& keep_q = {},
                                const std::vector<bool>& keep_v = {});
  /// As make_consistent(), with the dependent coordinates given.
  void complete(double* y, const Eigen::VectorXd& u, double* yp, const CoordinatePartition& p);

  /// Largest |g_k| (m) and largest of |G v|, |A v| (m/s) at y; zeros without constraints.
  std::pair<double, double> constraint_violation(const double* y);
  /// As constraint_violation() at the y of the last kinematics() or evaluate().
  std::pair<double, double> constraint_violation_at_kinematics();

  /// True for the components of y that are algebraic (the multipliers).
  bool is_algebraic(int i) const { return i >= model_.lambda_offset(); }

  /// Evaluates kinematics and elements at y (no dynamics). data().element_values current after.
  /// The two stages: kinematics(y), then forces(y, u).
  void evaluate(const double* y, const Eigen::VectorXd& u);
  /// Position and velocity stage: forward kinematics at (q, v) of y into data().
  void kinematics(const double* y);
  /// Force stage for inputs u with the kinematics of y current: every element's forces,
  /// quantities and state rates.
  void forces(const double* y, const Eigen::VectorXd& u);

  /// Total mechanical energy: kinetic + gravity + element potential.
  double energy(const double* y, const Eigen::VectorXd& u);

 private:
  const Model& model_;
  Data data_;
  Eigen::VectorXd q_, v_, a_, xdot_;
  Eigen::VectorXd kin_q_, kin_v_;  ///< kinematics(): the new (q, v) while (q_, v_) hold the old
  Eigen::LLT<Eigen::MatrixXd> llt_;
  ConstraintTerms ct_;
  JacobianScratch scratch_;
  Eigen::MatrixXd kkt_, kkt_y_, kkt_s_, kkt_ct_;
  Eigen::LLT<Eigen::MatrixXd> schur_llt_;
  Eigen::VectorXd kkt_rhs_, kkt_sol_, kkt_w_;
  double kkt_rho_ = 0.0;
  bool kkt_valid_ = false;
  // The configurations (bit for bit) at which cached q-only quantities hold: the range-space
  // factors of solve_kkt, data_.M, the constraint terms ct_, and the last closed positions.
  Eigen::VectorXd kkt_q_, m_q_, ct_q_, ct_v_, closed_q_;
  bool ct_bias_ = false;    ///< ct_ holds the bias terms of (ct_q_, ct_v_)
  bool kin_valid_ = false;  ///< data_'s kinematics are those of (q_, v_)

  Feedback* fb_ = nullptr;
  int nc_ = 0;
  double t_ = 0.0;
  std::unique_ptr<OutputEvaluator> measure_;
  Eigen::VectorXd ybuf_, ypbuf_, m_, uc_, uf_, xcdot_, jyp_;
  Eigen::MatrixXd jplant_;
  // The feedback's Newton-matrix terms (feedback.hpp), sized once in set_feedback().
  std::vector<int> measured_elements_;  ///< elements whose quantities are measured
  std::vector<int> measure_columns_;    ///< columns of y the measurements can depend on
  bool fb_lti_ = false;                 ///< fb_a_ .. fb_d_ are constant, taken once
  Eigen::MatrixXd fb_a_, fb_b_, fb_c_, fb_d_, dm_, ru_, d_dm_;
  Eigen::VectorXd m0_, uf0_, yv_, mp_, rows_p_, rows_m_;
  NewtonMatrix newton_ = NewtonMatrix::Analytic;
  bool constraint_rows_ = true;
  Eigen::VectorXd fd_y_, fd_r0_, fd_r1_;  ///< work space of the difference columns

  /// Overwrites the q and v columns of J (n x n, column-major) with forward differences of
  /// residual() plus their analytic cj dF/dy' terms: cj on q's own row, cj M in the dynamics
  /// rows of the v columns (data_.M current). Leaves data_ evaluated at y.
  void difference_columns(const double* y, const double* yp, const Eigen::VectorXd& u, double cj,
                          double* J);

  /// The elements' pass of closed_loop_inputs(): only the measured elements (the kinematics
  /// of y current).
  void measured_forces(const double* y, const Eigen::VectorXd& u);
  /// Commands and feedback state rates at (y, y') into uf_ and xcdot_ (kinematics of y current).
  void feedback_commands(const double* y, const double* yp, const Eigen::VectorXd& u,
                         double* xcdot);
  /// The rows of F that the inputs can change, [ID - Q (nv); x' - f (nx)], into rows (size
  /// nv + nx), with the kinematics of y current.
  void force_rows(const double* y, const double* yp, const Eigen::VectorXd& u, double* rows);

  void plant_residual(const double* y, const double* yp, const Eigen::VectorXd& u, double* res);
  /// plant_residual() with the kinematics of y already current.
  void plant_residual_at_kinematics(const double* y, const double* yp, const Eigen::VectorXd& u,
                                    double* res);
  void plant_jacobian(const double* y, const Eigen::VectorXd& u, double cj, double* J);
  void plant_consistent_rates(const double* y, const Eigen::VectorXd& u, double* yp);
  /// data_.M at the current q (crba unless it is already for this q).
  void mass_matrix();
  /// Measurements at (y, y') with data_ evaluated at y; into m_.
  void measure(const double* y, const double* yp);
  void evaluate_constraint_terms(bool with_bias);
  /// Solves the KKT system at the current data_ (evaluated) into a_ and the multipliers.
  void solve_kkt(const Eigen::VectorXd& u);
  /// solve_kkt() by the Schur complement of M; false (nothing solved) when M or the Schur
  /// complement is not clearly positive definite.
  bool solve_kkt_range_space();
  std::vector<int> preferred_dependents(bool with_speed) const;
  void close_positions(double* y, const std::vector<int>& dep);
  /// constraints_current: the constraint terms are those of y's positions already.
  void project_velocities(double* y, const std::vector<int>& dep, bool constraints_current);
  void finish_consistent(double* y, const Eigen::VectorXd& u, double* yp);
  std::vector<int> dependent_coordinates(const Eigen::MatrixXd& C,
                                         const std::vector<int>& preferred,
                                         const std::vector<bool>& keep, const char* what) const;
};

}  // namespace vsim::core
