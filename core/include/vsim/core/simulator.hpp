// Time integration of a MultibodyDae with SUNDIALS IDA (variable-order BDF, dense direct
// linear solver, analytic Newton matrix). Input breakpoints (steps, table corners) are hit
// exactly with IDASetStopTime, after which IDA is re-initialised with consistent rates.
#pragma once

#include <chrono>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "vsim/core/dae.hpp"
#include "vsim/core/signal.hpp"

namespace vsim::core {

/// How the Newton systems are solved (docs/performance.md):
///  - Structured: block elimination of the GGL Newton matrix's coordinate, constraint and
///    state rows down to a system in (v, lambda, lambda_A), checked at every setup, with the
///    dense LU as fallback (for the difference Newton matrix or the minimal formulation);
///  - EigenDense: Eigen's blocked partial-pivoting LU on the dense matrix;
///  - SundialsDense: SUNDIALS' own dense LU (SUNLinSol_Dense), kept for comparison.
enum class LinearSolver { Structured, EigenDense, SundialsDense };

/// How constrained models are integrated (docs/performance.md):
///  - Ggl: y = [q, v, x, lambda, mu, lambda_A] in the stabilised index-2 form (dae.hpp);
///  - Minimal: coordinate partitioning as AutoSim does: IDA integrates the independent
///    coordinates and speeds (and the element and controller states); the dependent ones are
///    solved from g(q) = 0 by Newton and from [G; A] v = 0 at every residual, so |g| and |G v|
///    stay at round-off. Models without constraints are ODEs either way.
enum class Formulation { Ggl, Minimal };

struct SolverOptions {
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step = 0.0;      ///< 0: no limit
  double initial_step = 0.0;  ///< 0: IDA's choice
  int max_order = 5;
  /// Bounds of a run (docs/reliability.md): IDA steps over the whole run, wall time in s over
  /// the whole run (0: none), and the smallest step IDA may take in s (0: IDA's own limit). A
  /// run that reaches one stops with an Error naming it, the time, the step size and the
  /// components with the largest weighted local errors.
  long max_steps = 1000000;
  double max_wall_time = 3600.0;
  double min_step = 0.0;
  bool analytic_jacobian = true;  ///< false: IDA's difference-quotient Jacobian
  LinearSolver linear_solver = LinearSolver::Structured;
  NewtonMatrix newton_matrix =
      NewtonMatrix::Analytic;  ///< with analytic_jacobian (measured: docs/performance.md)
  Formulation formulation = Formulation::Ggl;
  /// IDA's nonlinear convergence coefficient (IDASetNonlinConvCoef; IDA's default 0.33).
  double newton_convergence = 0.33;
};

struct SolverStats {
  long steps = 0, residual_evals = 0, jacobian_evals = 0, nonlinear_iterations = 0;
  long nonlinear_failures = 0, error_test_failures = 0, reinitialisations = 0;
  double last_step = 0.0;
};

class Simulator {
 public:
  /// `feedback`: a controller in the loop (not owned; may be null). Its states are the last
  /// entries of y; the inputs it commands ignore the schedule.
  Simulator(const Model& model, InputSchedule inputs, SolverOptions options,
            Feedback* feedback = nullptr);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Starts at t0 from y0 = [q, v, x] (and multipliers, ignored; and, with a feedback, its
  /// states: when y0 has only model().ny() entries they come from Feedback::initial_states);
  /// the rates are computed, not guessed. With constraints y0 is first made consistent
  /// (MultibodyDae::make_consistent), changing preferably coordinates not marked in keep_q / keep_v
  /// (size nv or empty).
  void initialize(double t0, const Eigen::VectorXd& y0, const std::vector<bool>& keep_q = {},
                  const std::vector<bool>& keep_v = {});
  /// Integrates to t_out >= time(), through any breakpoints in between. With a root function
  /// (set_root_function) it stops earlier, exactly at the first root: stopped_at_root() then
  /// says so and time() is the root's time.
  void advance_to(double t_out);

  // Events (docs/file-formats.md#events). The root function writes n values g(t, y, y'); IDA
  // locates their sign changes (IDARootInit) to its root tolerance and advance_to() stops there.
  // y and y' are the full state, also with minimal coordinates.
  using RootFunction =
      std::function<void(double t, const double* y, const double* yp, double* g)>;
  /// Before initialize(). directions: +1 only rising, -1 only falling, 0 either (size n).
  void set_root_function(int n, RootFunction g, std::vector<int> directions = {});
  /// True when the last advance_to() stopped at a root.
  bool stopped_at_root() const { return stopped_at_root_; }
  /// After a stop at a root: +1 (rising) or -1 (falling) for each component that has a root
  /// there, 0 for the others (IDAGetRootInfo).
  const std::vector<int>& roots_found() const { return roots_found_; }
  /// Replaces input i's signal from the current time on (effective after restart()).
  void set_input_signal(std::size_t i, PiecewiseLinear s);
  /// Restarts IDA at the current time and state with consistent rates (IDAReInit), after the
  /// inputs, the feedback or the root function's definition changed there.
  void restart();
  /// The inputs the plant sees at (t, y, y') (full state) with dae().data() evaluated there,
  /// for an OutputEvaluator: what a root function needs to compute an output.
  const Eigen::VectorXd& plant_inputs_at(double t, const double* y, const double* yp);

  double time() const { return t_; }
  const Eigen::VectorXd& y() const { return y_; }
  /// Exact y' at the current (t, y) from the equations of motion (not IDA's interpolant).
  const Eigen::VectorXd& rates();
  /// y' at the current time without re-solving: IDA's interpolant at an output time (accurate
  /// to the integration tolerance), the consistent rates at the start and after a breakpoint.
  const Eigen::VectorXd& yp() const { return yp_; }
  /// The inputs the plant sees at the current time with the rates yp() (for acceleration
  /// measurements), and dae().data() left evaluated at (y, those inputs) for an
  /// OutputEvaluator: O(n), no factorisation. What an output row needs.
  const Eigen::VectorXd& sample_plant_inputs();
  /// Input values at the current time (the schedule's; see plant_inputs() for the commanded).
  const Eigen::VectorXd& inputs() const { return u_; }
  /// The inputs the plant sees at the current time: the schedule's, with the feedback's
  /// commands in place of the commanded inputs.
  const Eigen::VectorXd& plant_inputs();
  MultibodyDae& dae() { return dae_; }
  /// Largest |g| (m) and largest |G v|, |A v| (m/s) at the current state.
  std::pair<double, double> constraint_violation() { return dae_.constraint_violation(y_.data()); }
  const Model& model() const { return dae_.model(); }
  SolverStats stats() const;

  /// True when this run integrates minimal coordinates (Formulation::Minimal on a model with
  /// constraints).
  bool minimal() const { return minimal_; }

  // Used by the IDA callbacks.
  int residual_callback(double t, const double* y, const double* yp, double* res);
  int jacobian_callback(double t, double cj, const double* y, const double* yp, double* J);
  int root_callback(double t, const double* y, const double* yp, double* g);

 private:
  void start_segment(double t);
  void check(int flag, const char* where);
  SolverStats current_stats() const;

  MultibodyDae dae_;
  InputSchedule schedule_;
  SolverOptions options_;
  struct Ida;
  std::unique_ptr<Ida> ida_;
  double t_ = 0.0, segment_end_ = 0.0;
  Eigen::VectorXd y_, yp_, u_, u_cb_, rates_, u_plant_;
  double next_sample_ = std::numeric_limits<double>::infinity();
  double sample_t0_ = 0.0;  ///< sample k is at sample_t0_ + k * period
  long samples_ = 0;        ///< samples taken
  void take_sample();
  // Formulation::Minimal (simulator.cpp, "minimal coordinates").
  struct Minimal;
  std::unique_ptr<Minimal> min_;
  bool minimal_ = false;
  void setup_minimal();
  /// z, z' (IDA's vectors) to the full y, y' in min_'s work vectors; false when the loops do
  /// not close there (IDA then cuts the step).
  bool expand_minimal(const double* z, const double* zp);
  int minimal_residual(const double* z, const double* zp, double* res);
  void write_minimal_state();
  const Eigen::VectorXd& min_work_y() const;
  const Eigen::VectorXd& min_work_yp() const;  ///< y_, yp_ to IDA's z, z'
  long reinits_ = 0;
  // Events.
  int n_roots_ = 0;
  RootFunction root_fn_;
  std::vector<int> root_directions_, roots_found_;
  bool stopped_at_root_ = false;
  Eigen::VectorXd u_ev_, u_plant_ev_;
  void reinit_here();
  SolverStats totals_;
  std::string last_error_;
  // Failure reports (diagnostics.hpp): the first non-finite residual of the current solve, and
  // the budget of the run.
  std::string nonfinite_;
  std::chrono::steady_clock::time_point wall_start_{};
  std::string failure_report();
  void note_non_finite(double t, const double* y, const double* yp, const double* res, int n);
  int solve(double target, double* tret);
  std::exception_ptr pending_;  ///< thrown inside an IDA callback, rethrown by check()
  friend void ida_error_handler(int, const char*, const char*, char*, void*);
};

}  // namespace vsim::core
