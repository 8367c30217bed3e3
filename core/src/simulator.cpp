#include "vsim/core/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "eigen_linear_solver.hpp"

namespace vsim::core {

struct Simulator::Ida {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  ~Ida() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (yp) N_VDestroy(yp);
    if (id) N_VDestroy(id);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

int residual_fn(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  return static_cast<Simulator*>(user)->residual_callback(t, N_VGetArrayPointer(y),
                                                          N_VGetArrayPointer(yp),
                                                          N_VGetArrayPointer(r));
}

int jacobian_fn(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J,
                void* user, N_Vector, N_Vector, N_Vector) {
  return static_cast<Simulator*>(user)->jacobian_callback(t, cj, N_VGetArrayPointer(y),
                                                          N_VGetArrayPointer(yp), SM_DATA_D(J));
}

}  // namespace

void ida_error_handler(int, const char* module, const char* function, char* msg, void* user) {
  auto* sim = static_cast<Simulator*>(user);
  sim->last_error_ = std::string(module) + "/" + function + ": " + msg;
}

Simulator::Simulator(const Model& model, InputSchedule inputs, SolverOptions options,
                     Feedback* feedback)
    : dae_(model), schedule_(std::move(inputs)), options_(options), ida_(std::make_unique<Ida>()) {
  dae_.set_feedback(feedback);
  dae_.set_newton_matrix(options_.newton_matrix);
  if (schedule_.size() != model.inputs.size())
    throw Error("input schedule has " + std::to_string(schedule_.size()) + " signals, model has " +
                std::to_string(model.inputs.size()) + " inputs");
  if (!(options_.rtol > 0) || !(options_.atol > 0))
    throw Error("solver tolerances rtol and atol must be positive");
  const auto n = static_cast<sunindextype>(dae_.size());
  if (n == 0) throw Error("model '" + model.name + "' has no states to integrate");
  check(SUNContext_Create(nullptr, &ida_->ctx), "SUNContext_Create");
  ida_->y = N_VNew_Serial(n, ida_->ctx);
  ida_->yp = N_VNew_Serial(n, ida_->ctx);
  ida_->mem = IDACreate(ida_->ctx);
  if (!ida_->y || !ida_->yp || !ida_->mem) throw Error("IDA: out of memory");
  y_ = Eigen::VectorXd::Zero(n);
  yp_ = Eigen::VectorXd::Zero(n);
  rates_ = Eigen::VectorXd::Zero(n);
}

Simulator::~Simulator() = default;

void Simulator::check(int flag, const char* where) {
  if (pending_) {  // an error inside a callback (e.g. a controller plug-in returning NaN)
    std::exception_ptr e = pending_;
    pending_ = nullptr;
    std::rethrow_exception(e);
  }
  if (flag >= 0) return;
  std::ostringstream os;
  os << "solver failure in " << where << " at t = " << t_ << " s (flag " << flag;
  if (ida_->mem) os << ", " << IDAGetReturnFlagName(flag);
  os << ")";
  if (!last_error_.empty()) os << ": " << last_error_;
  throw Error(os.str());
}

int Simulator::residual_callback(double t, const double* y, const double* yp, double* res) {
  // An exception must not unwind through IDA's C frames: it is kept, IDA is told to stop
  // (negative: unrecoverable) and check() rethrows it after IDASolve returns.
  try {
    schedule_.values(t, u_cb_);
    dae_.set_time(t);
    dae_.residual(y, yp, u_cb_, res);
  } catch (...) {
    pending_ = std::current_exception();
    return -1;
  }
  for (int i = 0; i < dae_.size(); ++i)
    if (!std::isfinite(res[i])) return 1;  // recoverable: IDA cuts the step
  return 0;
}

int Simulator::jacobian_callback(double t, double cj, const double* y, const double* yp,
                                 double* J) {
  try {
    schedule_.values(t, u_cb_);
    dae_.set_time(t);
    dae_.jacobian(y, yp, u_cb_, cj, J);
  } catch (...) {
    pending_ = std::current_exception();
    return -1;
  }
  return 0;
}

void Simulator::start_segment(double t) {
  const auto bps = schedule_.breakpoints(t, std::numeric_limits<double>::infinity());
  segment_end_ = bps.empty() ? std::numeric_limits<double>::infinity() : bps.front();
  // A sampled controller's sample instants end segments too; a coinciding breakpoint and sample
  // are one stop.
  if (next_sample_ < segment_end_ * (1 + 1e-12)) segment_end_ = next_sample_;
  schedule_.begin_segment(t, segment_end_);
  schedule_.values(t, u_);
}

void Simulator::initialize(double t0, const Eigen::VectorXd& y0, const std::vector<bool>& keep_q,
                           const std::vector<bool>& keep_v) {
  Feedback* fb = dae_.feedback();
  const int n0 = dae_.model().ny();
  if (y0.size() != dae_.size() && !(fb && y0.size() == n0))
    throw Error("initial state has " + std::to_string(y0.size()) + " entries, the model needs " +
                std::to_string(dae_.size()));
  t_ = t0;
  y_ = Eigen::VectorXd::Zero(dae_.size());
  y_.head(y0.size()) = y0;
  next_sample_ = std::numeric_limits<double>::infinity();
  sample_t0_ = t0;
  samples_ = 0;
  start_segment(t0);
  dae_.set_time(t0);
  if (fb && y0.size() == n0) {
    // Controller states for the first measurements, taken with the states at zero.
    Eigen::VectorXd m0;
    dae_.make_consistent(y_.data(), u_, yp_.data(), keep_q, keep_v);
    dae_.closed_loop_inputs(y_.data(), yp_.data(), u_, u_plant_, &m0);
    fb->initial_states(t0, m0.data(), y_.data() + n0);
  }
  if (fb && fb->sample_period() > 0) {
    take_sample();
    start_segment(t0);
  }
  dae_.make_consistent(y_.data(), u_, yp_.data(), keep_q, keep_v);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), y_.size()) = y_;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), y_.size()) = yp_;
  void* mem = ida_->mem;
  check(IDASetErrHandlerFn(mem, ida_error_handler, this), "IDASetErrHandlerFn");
  check(IDAInit(mem, residual_fn, t0, ida_->y, ida_->yp), "IDAInit");
  check(IDASStolerances(mem, options_.rtol, options_.atol), "IDASStolerances");
  check(IDASetUserData(mem, this), "IDASetUserData");
  const auto n = static_cast<sunindextype>(y_.size());
  if (ida_->A) SUNMatDestroy(ida_->A);
  ida_->A = SUNDenseMatrix(n, n, ida_->ctx);
  if (ida_->LS) SUNLinSolFree(ida_->LS);
  ida_->LS = options_.linear_solver == LinearSolver::SundialsDense
                 ? SUNLinSol_Dense(ida_->y, ida_->A, ida_->ctx)
                 : detail::make_eigen_dense_solver(static_cast<long>(n), ida_->ctx);
  if (!ida_->A || !ida_->LS) throw Error("IDA: out of memory for the dense linear solver");
  check(IDASetLinearSolver(mem, ida_->LS, ida_->A), "IDASetLinearSolver");
  if (options_.analytic_jacobian) check(IDASetJacFn(mem, jacobian_fn), "IDASetJacFn");
  check(IDASetMaxNumSteps(mem, options_.max_steps), "IDASetMaxNumSteps");
  check(IDASetMaxOrd(mem, options_.max_order), "IDASetMaxOrd");
  if (options_.max_step > 0) check(IDASetMaxStep(mem, options_.max_step), "IDASetMaxStep");
  if (options_.initial_step > 0) check(IDASetInitStep(mem, options_.initial_step), "IDASetInitStep");
  if (std::isfinite(segment_end_)) check(IDASetStopTime(mem, segment_end_), "IDASetStopTime");
  if (dae_.model().constrained()) {
    // The multipliers are algebraic: marked for IDA and left out of its error test (their
    // accuracy follows from that of q and v; Brenan, Campbell & Petzold 1996, sec. 5.4).
    if (!ida_->id) ida_->id = N_VNew_Serial(n, ida_->ctx);
    if (!ida_->id) throw Error("IDA: out of memory");
    double* id = N_VGetArrayPointer(ida_->id);
    for (int i = 0; i < dae_.size(); ++i) id[i] = dae_.is_algebraic(i) ? 0.0 : 1.0;
    check(IDASetId(mem, ida_->id), "IDASetId");
    check(IDASetSuppressAlg(mem, SUNTRUE), "IDASetSuppressAlg");
    N_Vector atol = N_VNew_Serial(n, ida_->ctx);
    double* at = N_VGetArrayPointer(atol);
    for (int i = 0; i < dae_.size(); ++i) at[i] = dae_.is_algebraic(i) ? 1e6 : options_.atol;
    const int flag = IDASVtolerances(mem, options_.rtol, atol);
    N_VDestroy(atol);
    check(flag, "IDASVtolerances");
  }
}

void Simulator::advance_to(double t_out) {
  if (t_out < t_) throw Error("cannot integrate backwards");
  // Times closer than this are the same instant (output grids k*dt meet breakpoints only up to
  // rounding; IDA refuses a tout that close to its current time).
  const double eps = 1e-12 * std::max(1.0, std::fabs(t_out));
  void* mem = ida_->mem;
  while (t_out - t_ > eps) {
    const bool hits_breakpoint = segment_end_ <= t_out + eps;
    const double target = hits_breakpoint ? segment_end_ : t_out;
    double tret = t_;
    last_error_.clear();
    const int flag = IDASolve(mem, target, &tret, ida_->y, ida_->yp, IDA_NORMAL);
    t_ = tret;
    check(flag, "IDASolve");
    y_ = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), y_.size());
    if (hits_breakpoint) {
      // Restart on the next input segment with rates consistent with the new inputs.
      t_ = segment_end_;
      dae_.set_time(t_);
      if (next_sample_ <= t_ * (1 + 1e-12) + 1e-15) take_sample();
      start_segment(t_);
      // With constraints this also re-solves the multipliers for the new inputs.
      dae_.make_consistent(y_.data(), u_, yp_.data());
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), y_.size()) = y_;
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), y_.size()) = yp_;
      totals_ = stats();
      check(IDAReInit(mem, t_, ida_->y, ida_->yp), "IDAReInit");
      // SUNDIALS 6.4 has no IDAClearStopTime: a stop time far away releases the old one.
      check(IDASetStopTime(mem, std::isfinite(segment_end_) ? segment_end_ : 1e300),
            "IDASetStopTime");
      ++reinits_;
    } else {
      t_ = target;
      yp_ = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), yp_.size());
    }
  }
  t_ = std::max(t_, t_out);
  schedule_.values(t_, u_);
}

const Eigen::VectorXd& Simulator::rates() {
  schedule_.values(t_, u_);
  dae_.set_time(t_);
  dae_.consistent_rates(y_.data(), u_, rates_.data());
  return rates_;
}

const Eigen::VectorXd& Simulator::plant_inputs() {
  const Eigen::VectorXd& yp = rates();
  dae_.closed_loop_inputs(y_.data(), yp.data(), u_, u_plant_);
  return u_plant_;
}

const Eigen::VectorXd& Simulator::sample_plant_inputs() {
  schedule_.values(t_, u_);
  dae_.set_time(t_);
  if (dae_.feedback()) {
    dae_.closed_loop_inputs(y_.data(), yp_.data(), u_, u_plant_);  // kinematics at y inside
    dae_.forces(y_.data(), u_plant_);
  } else {
    u_plant_ = u_;
    dae_.evaluate(y_.data(), u_plant_);
  }
  return u_plant_;
}

void Simulator::take_sample() {
  // The measurements at the sample instant, with the rates of the held commands.
  Feedback* fb = dae_.feedback();
  schedule_.values(t_, u_);
  dae_.consistent_rates(y_.data(), u_, rates_.data());
  Eigen::VectorXd m;
  dae_.closed_loop_inputs(y_.data(), rates_.data(), u_, u_plant_, &m);
  fb->sample(t_, y_.data() + dae_.model().ny(), m.data());
  // t0 + k T, not an accumulated sum: the instants stay exact over long runs.
  ++samples_;
  next_sample_ = sample_t0_ + static_cast<double>(samples_) * fb->sample_period();
}

SolverStats Simulator::stats() const {
  // IDAReInit zeroes IDA's counters; earlier segments are kept in totals_.
  SolverStats s = current_stats();
  s.steps += totals_.steps;
  s.residual_evals += totals_.residual_evals;
  s.jacobian_evals += totals_.jacobian_evals;
  s.nonlinear_iterations += totals_.nonlinear_iterations;
  s.nonlinear_failures += totals_.nonlinear_failures;
  s.error_test_failures += totals_.error_test_failures;
  s.reinitialisations = reinits_;
  return s;
}

SolverStats Simulator::current_stats() const {
  SolverStats s;
  void* mem = ida_->mem;
  long v = 0;
  IDAGetNumSteps(mem, &v);
  s.steps = v;
  IDAGetNumResEvals(mem, &v);
  s.residual_evals = v;
  IDAGetNumLinResEvals(mem, &v);  // residuals for difference-quotient Jacobians
  s.residual_evals += v;
  IDAGetNumJacEvals(mem, &v);
  s.jacobian_evals = v;
  IDAGetNumNonlinSolvIters(mem, &v);
  s.nonlinear_iterations = v;
  IDAGetNumNonlinSolvConvFails(mem, &v);
  s.nonlinear_failures = v;
  IDAGetNumErrTestFails(mem, &v);
  s.error_test_failures = v;
  IDAGetLastStep(mem, &s.last_step);
  return s;
}

}  // namespace vsim::core
