// A feedback subsystem in the loop of the DAE (a controller): continuous states x_c integrated
// in the same IDA problem as the vehicle, measurements taken from model outputs (accelerations
// exact from y'), commands written to model inputs. core knows only this interface; the
// controller blocks, files and plug-ins of controllers/ implement it.
//
// With a feedback attached, MultibodyDae's state is y = [q, v, x, lambda, mu, lambda_A, x_c]
// and its residual is extended by
//   x_c' - f(t, x_c, m(y, y'))   (nc rows),
// where m are the measured outputs; the commanded inputs take the values g(t, x_c, m) in the
// plant's residual (whatever the input schedule says for them).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vsim::core {

class Feedback {
 public:
  virtual ~Feedback() = default;

  virtual int num_states() const = 0;
  virtual std::vector<std::string> state_names() const = 0;
  /// Model output indices measured, in the order the controller reads them (m).
  virtual const std::vector<int>& measured_outputs() const = 0;
  /// Model input indices commanded, in the order the controller writes them (u).
  virtual const std::vector<int>& commanded_inputs() const = 0;
  /// True when g depends on m directly (then an acceleration measurement makes the consistent
  /// v' an implicit equation, which MultibodyDae solves).
  virtual bool direct_feedthrough() const = 0;

  /// x_c' = f(t, x_c, m) into xdot (size num_states(); may be null), u = g(t, x_c, m) into u
  /// (size commanded_inputs(); may be null). Must be a pure function of its arguments.
  virtual void evaluate(double t, const double* x, const double* m, double* xdot,
                        double* u) const = 0;

  /// df/dx, df/dm, dg/dx, dg/dm at (t, x, m) (resized by the callee). The default is a central
  /// difference of evaluate(); linear controllers return their exact matrices.
  virtual void jacobians(double t, const double* x, const double* m, Eigen::MatrixXd& A,
                         Eigen::MatrixXd& B, Eigen::MatrixXd& C, Eigen::MatrixXd& D) const;

  /// True when f and g are linear and time-invariant (constant jacobians()): the DAE then
  /// takes the matrices once instead of at every Newton matrix.
  virtual bool linear_time_invariant() const { return false; }

  /// Initial controller states for the measurements m0 at t0 (default: zero).
  virtual void initial_states(double t0, const double* m0, double* x0) const;

  /// Sampled (discrete) controllers: the sample period in s (0: continuous). At every
  /// t0 + k*period the simulator stops, calls sample() with the measurements there and restarts
  /// the integration; between samples g must not depend on m (zero-order hold).
  virtual double sample_period() const { return 0.0; }
  virtual void sample(double /*t*/, const double* /*x*/, const double* /*m*/) {}
};

}  // namespace vsim::core
