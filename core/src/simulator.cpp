#include "vsim/core/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>

#include <Eigen/LU>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "diagnostics.hpp"
#include "eigen_linear_solver.hpp"
#include "serial_vector_ops.hpp"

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

std::string seconds_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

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

int root_fn(realtype t, N_Vector y, N_Vector yp, realtype* g, void* user) {
  return static_cast<Simulator*>(user)->root_callback(t, N_VGetArrayPointer(y),
                                                      N_VGetArrayPointer(yp), g);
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
  // SUNDIALS' fused vector operations (one pass for IDA's multi-vector predictor and updates;
  // off by default for serial vectors), compiled with optimisation (serial_vector_ops.hpp):
  // the same results bit for bit, fewer passes over y, several times fewer instructions.
  detail::use_compiled_vector_ops(ida_->y);
  detail::use_compiled_vector_ops(ida_->yp);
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
  if (ida_->mem) {
    char* name = IDAGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
    os << ", " << name;
    std::free(name);
  }
  os << ")";
  if (!last_error_.empty()) os << ": " << last_error_;
  if (std::string(where) == "IDASolve") os << failure_report();
  throw Error(os.str());
}

int Simulator::solve(double target, double* tret) {
  // IDA runs in chunks of at most 2000 steps: between them the budget of the run is checked,
  // so a hopeless run stops in time proportional to what it was given.
  for (;;) {
    const long steps = stats().steps;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    std::string limit;
    if (steps >= options_.max_steps)
      limit = "the run took solver.max_steps = " + std::to_string(options_.max_steps) + " steps";
    else if (options_.max_wall_time > 0 && wall > options_.max_wall_time)
      limit =
          "the run took more than solver.max_wall_time = " + seconds_text(options_.max_wall_time) +
          " s of wall time";
    if (!limit.empty()) {
      std::ostringstream os;
      os << "solver failure in IDASolve at t = " << t_ << " s: " << limit << failure_report();
      throw Error(os.str());
    }
    check(IDASetMaxNumSteps(ida_->mem, std::min(options_.max_steps - steps, 2000L)),
          "IDASetMaxNumSteps");
    const int flag = IDASolve(ida_->mem, target, tret, ida_->y, ida_->yp, IDA_NORMAL);
    if (flag != IDA_TOO_MUCH_WORK) return flag;
    t_ = *tret;
    last_error_.clear();
  }
}

int Simulator::residual_callback(double t, const double* y, const double* yp, double* res) {
  // An exception must not unwind through IDA's C frames: it is kept, IDA is told to stop
  // (negative: unrecoverable) and check() rethrows it after IDASolve returns.
  try {
    schedule_.values(t, u_cb_);
    dae_.set_time(t);
    if (minimal_) {
      if (minimal_residual(y, yp, res) != 0) return 1;  // the loops do not close: cut the step
    } else {
      dae_.residual(y, yp, u_cb_, res);
    }
  } catch (...) {
    pending_ = std::current_exception();
    return -1;
  }
  const int n = minimal_ ? static_cast<int>(N_VGetLength(ida_->y)) : dae_.size();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(res[i])) {
      // Recoverable: IDA cuts the step. What went non-finite is kept for the report, should
      // the step fail for good.
      if (nonfinite_.empty()) note_non_finite(t, y, yp, res, n);
      return 1;
    }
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

int Simulator::root_callback(double t, const double* y, const double* yp, double* g) {
  try {
    if (minimal_) {
      schedule_.values(t, u_cb_);
      dae_.set_time(t);
      if (!expand_minimal(y, yp)) return 1;
      root_fn_(t, min_work_y().data(), min_work_yp().data(), g);
    } else {
      root_fn_(t, y, yp, g);
    }
  } catch (...) {
    pending_ = std::current_exception();
    return -1;
  }
  return 0;
}

void Simulator::set_root_function(int n, RootFunction g, std::vector<int> directions) {
  if (n < 0 || (n > 0 && !g)) throw Error("set_root_function: a root function needs n >= 0");
  if (!directions.empty() && directions.size() != static_cast<std::size_t>(n))
    throw Error("set_root_function: one direction per root component");
  n_roots_ = n;
  root_fn_ = std::move(g);
  root_directions_ = std::move(directions);
  roots_found_.assign(static_cast<std::size_t>(n), 0);
}

void Simulator::set_input_signal(std::size_t i, PiecewiseLinear s) { schedule_.set(i, std::move(s)); }

void Simulator::restart() {
  stopped_at_root_ = false;
  // A root on a breakpoint (to rounding) restarts on the segment after it.
  if (segment_end_ - t_ <= 1e-12 * std::max(1.0, std::fabs(t_))) t_ = std::max(t_, segment_end_);
  reinit_here();
}

const Eigen::VectorXd& Simulator::plant_inputs_at(double t, const double* y, const double* yp) {
  schedule_.values(t, u_ev_);
  dae_.set_time(t);
  if (dae_.feedback()) {
    dae_.closed_loop_inputs(y, yp, u_ev_, u_plant_ev_);
    dae_.forces(y, u_plant_ev_);
  } else {
    u_plant_ev_ = u_ev_;
    dae_.evaluate(y, u_plant_ev_);
  }
  return u_plant_ev_;
}

void Simulator::reinit_here() {
  // Restart on the input segment that begins at t_, with rates consistent with its inputs.
  void* mem = ida_->mem;
  dae_.set_time(t_);
  if (next_sample_ <= t_ * (1 + 1e-12) + 1e-15) take_sample();
  start_segment(t_);
  // With constraints this also re-solves the multipliers for the new inputs.
  dae_.make_consistent(y_.data(), u_, yp_.data());
  if (minimal_) {
    write_minimal_state();
  } else {
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), y_.size()) = y_;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), y_.size()) = yp_;
  }
  totals_ = stats();
  check(IDAReInit(mem, t_, ida_->y, ida_->yp), "IDAReInit");
  // SUNDIALS 6.4 has no IDAClearStopTime: a stop time far away releases the old one.
  check(IDASetStopTime(mem, std::isfinite(segment_end_) ? segment_end_ : 1e300),
        "IDASetStopTime");
  ++reinits_;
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
  minimal_ = options_.formulation == Formulation::Minimal && dae_.model().constrained();
  if (minimal_) {
    setup_minimal();
    write_minimal_state();
  } else {
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), y_.size()) = y_;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), y_.size()) = yp_;
  }
  void* mem = ida_->mem;
  check(IDASetErrHandlerFn(mem, ida_error_handler, this), "IDASetErrHandlerFn");
  check(IDAInit(mem, residual_fn, t0, ida_->y, ida_->yp), "IDAInit");
  check(IDASStolerances(mem, options_.rtol, options_.atol), "IDASStolerances");
  check(IDASetUserData(mem, this), "IDASetUserData");
  const auto n = N_VGetLength(ida_->y);
  if (ida_->A) SUNMatDestroy(ida_->A);
  ida_->A = SUNDenseMatrix(n, n, ida_->ctx);
  if (ida_->A) detail::use_compiled_matrix_zero(ida_->A);
  if (ida_->LS) SUNLinSolFree(ida_->LS);
  if (options_.linear_solver == LinearSolver::SundialsDense) {
    ida_->LS = SUNLinSol_Dense(ida_->y, ida_->A, ida_->ctx);
  } else if (options_.linear_solver == LinearSolver::Structured && !minimal_) {
    const Model& m = dae_.model();
    detail::BlockLayout layout;
    layout.nv = m.nv();
    layout.nx = m.nx();
    layout.ng = m.num_position_constraints();
    layout.na = m.num_speed_constraints();
    layout.nc = dae_.size() - m.ny();
    ida_->LS = detail::make_eigen_block_solver(layout, ida_->ctx);
  } else {
    ida_->LS = detail::make_eigen_dense_solver(static_cast<long>(n), ida_->ctx);
  }
  if (!ida_->A || !ida_->LS) throw Error("IDA: out of memory for the dense linear solver");
  check(IDASetLinearSolver(mem, ida_->LS, ida_->A), "IDASetLinearSolver");
  // Minimal coordinates: IDA's difference-quotient Newton matrix (nz columns).
  if (options_.analytic_jacobian && !minimal_) check(IDASetJacFn(mem, jacobian_fn), "IDASetJacFn");
  if (options_.max_steps < 1) throw Error("solver.max_steps must be at least 1");
  if (options_.min_step > 0) check(IDASetMinStep(mem, options_.min_step), "IDASetMinStep");
  wall_start_ = std::chrono::steady_clock::now();
  check(IDASetMaxOrd(mem, options_.max_order), "IDASetMaxOrd");
  // IDA's default 0.33; 0.1 saves 12-15 % of the steps on the loop and tyre models but fails
  // harder cases (docs/performance.md), so it is a scenario's choice.
  check(IDASetNonlinConvCoef(mem, options_.newton_convergence), "IDASetNonlinConvCoef");
  if (options_.max_step > 0) check(IDASetMaxStep(mem, options_.max_step), "IDASetMaxStep");
  if (options_.initial_step > 0) check(IDASetInitStep(mem, options_.initial_step), "IDASetInitStep");
  if (std::isfinite(segment_end_)) check(IDASetStopTime(mem, segment_end_), "IDASetStopTime");
  stopped_at_root_ = false;
  if (n_roots_ > 0) {
    check(IDARootInit(mem, n_roots_, root_fn), "IDARootInit");
    if (!root_directions_.empty())
      check(IDASetRootDirection(mem, root_directions_.data()), "IDASetRootDirection");
  }
  if (dae_.model().constrained() && !minimal_) {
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
  stopped_at_root_ = false;
  while (t_out - t_ > eps) {
    const bool hits_breakpoint = segment_end_ <= t_out + eps;
    const double target = hits_breakpoint ? segment_end_ : t_out;
    double tret = t_;
    last_error_.clear();
    nonfinite_.clear();
    const int flag = solve(target, &tret);
    t_ = tret;
    check(flag, "IDASolve");
    if (minimal_) {
      schedule_.values(t_, u_cb_);
      dae_.set_time(t_);
      if (!expand_minimal(N_VGetArrayPointer(ida_->y), N_VGetArrayPointer(ida_->yp)))
        throw Error("minimal coordinates: the loops of model '" + dae_.model().name +
                    "' do not close at t = " + std::to_string(t_) +
                    " s with the chosen independent coordinates (use solver: {formulation: ggl})");
      y_ = min_work_y();
    } else {
      y_ = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), y_.size());
    }
    if (flag == IDA_ROOT_RETURN) {
      // An event: stop exactly at the root; the caller acts and calls restart().
      if (minimal_)
        yp_ = min_work_yp();
      else
        yp_ = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), yp_.size());
      check(IDAGetRootInfo(ida_->mem, roots_found_.data()), "IDAGetRootInfo");
      stopped_at_root_ = true;
      schedule_.values(t_, u_);
      return;
    }
    if (hits_breakpoint) {
      t_ = segment_end_;
      reinit_here();
    } else {
      t_ = target;
      if (minimal_)
        yp_ = min_work_yp();
      else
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

// ---------------------------------------------------------------------------------------------
// Minimal coordinates (coordinate partitioning; Wehage & Haug, J. Mech. Des. 104, 1982, and
// AutoSim's dependent-coordinate solve). z = [q_i, v_i, x, x_c] with the independent coordinates
// and speeds of MultibodyDae::partition() at the start. Per residual: Newton on g(q) = 0 for the
// dependent coordinates from the last solution; v_d from C v = 0 and a_d from C a + Cdot v = 0
// (C = [G; A]); then the full residual at (y, y') with zero multipliers, whose dynamics rows
// tau are projected onto the independent speeds: Z^T tau = tau_i - C_i^T C_d^-T tau_d, the
// constraint forces dropping out (Z spans the null space of C).

struct Simulator::Minimal {
  std::vector<int> iq, iv, dq, dv;
  int nz = 0;
  Eigen::VectorXd yw, ypw, fw, rhs, sol;
  Eigen::MatrixXd C, Gd, Cd;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_q, lu_v;
};

const Eigen::VectorXd& Simulator::min_work_y() const { return min_->yw; }
const Eigen::VectorXd& Simulator::min_work_yp() const { return min_->ypw; }

void Simulator::setup_minimal() {
  const Model& m = dae_.model();
  const int nv = m.nv(), nx = m.nx(), n = dae_.size(), nc = n - m.ny();
  min_ = std::make_unique<Minimal>();
  Minimal& w = *min_;
  const CoordinatePartition p = dae_.partition(y_.data(), u_);
  w.dq = p.dependent_q;
  w.dv = p.dependent_v;
  for (int d = 0; d < nv; ++d) {
    if (std::find(w.dq.begin(), w.dq.end(), d) == w.dq.end()) w.iq.push_back(d);
    if (std::find(w.dv.begin(), w.dv.end(), d) == w.dv.end()) w.iv.push_back(d);
  }
  w.nz = static_cast<int>(w.iq.size() + w.iv.size()) + nx + nc;
  w.yw = y_;
  w.ypw = yp_;
  w.fw = Eigen::VectorXd::Zero(n);
  const int ng = m.num_position_constraints(), ncon = ng + m.num_speed_constraints();
  w.C.resize(ncon, nv);
  w.Gd.resize(ng, ng);
  w.Cd.resize(ncon, ncon);
  w.rhs.resize(std::max(ncon, 1));
  w.sol.resize(std::max(ncon, 1));
  w.lu_q = Eigen::PartialPivLU<Eigen::MatrixXd>(ng);
  w.lu_v = Eigen::PartialPivLU<Eigen::MatrixXd>(ncon);
  // IDA's vectors are z and z' now.
  N_VDestroy(ida_->y);
  N_VDestroy(ida_->yp);
  ida_->y = N_VNew_Serial(w.nz, ida_->ctx);
  ida_->yp = N_VNew_Serial(w.nz, ida_->ctx);
  if (!ida_->y || !ida_->yp) throw Error("IDA: out of memory");
  detail::use_compiled_vector_ops(ida_->y);
  detail::use_compiled_vector_ops(ida_->yp);
}

void Simulator::write_minimal_state() {
  const Model& m = dae_.model();
  const Minimal& w = *min_;
  const int nv = m.nv(), nx = m.nx(), nc = dae_.size() - m.ny();
  double* z = N_VGetArrayPointer(ida_->y);
  double* zp = N_VGetArrayPointer(ida_->yp);
  int k = 0;
  for (int d : w.iq) {
    z[k] = y_[d];
    zp[k++] = y_[nv + d];  // q' = v on the consistent state (mu = 0)
  }
  for (int d : w.iv) {
    z[k] = y_[nv + d];
    zp[k++] = yp_[nv + d];
  }
  for (int i = 0; i < nx; ++i, ++k) {
    z[k] = y_[2 * nv + i];
    zp[k] = yp_[2 * nv + i];
  }
  for (int i = 0; i < nc; ++i, ++k) {
    z[k] = y_[m.ny() + i];
    zp[k] = yp_[m.ny() + i];
  }
  min_->yw = y_;
  min_->ypw = yp_;
}

bool Simulator::expand_minimal(const double* z, const double* zp) {
  const Model& m = dae_.model();
  Minimal& w = *min_;
  const int nv = m.nv(), nx = m.nx(), n0 = m.ny(), nc = dae_.size() - n0;
  const int ng = m.num_position_constraints(), ncon = static_cast<int>(w.dv.size());
  const int niq = static_cast<int>(w.iq.size()), niv = static_cast<int>(w.iv.size());
  Eigen::VectorXd& y = w.yw;
  Eigen::VectorXd& yp = w.ypw;
  for (int k = 0; k < niq; ++k) y[w.iq[static_cast<std::size_t>(k)]] = z[k];
  for (int k = 0; k < niv; ++k) y[nv + w.iv[static_cast<std::size_t>(k)]] = z[niq + k];
  for (int i = 0; i < nx; ++i) y[2 * nv + i] = z[niq + niv + i];
  for (int i = n0 - (2 * ng + m.num_speed_constraints()); i < n0; ++i) y[i] = 0.0;
  for (int i = 0; i < nc; ++i) y[n0 + i] = z[niq + niv + nx + i];
  // Dependent coordinates: Newton on g(q) = 0 from the last solution (one or two iterations
  // along a smooth trajectory).
  for (int it = 0;; ++it) {
    dae_.kinematics(y.data());
    const ConstraintTerms& ct = dae_.constraints_at_kinematics(false);
    const double err = ng > 0 ? ct.g.cwiseAbs().maxCoeff() : 0.0;
    if (err <= 1e-13) break;
    if (it == 20 || !std::isfinite(err)) return false;
    for (int k = 0; k < ng; ++k) w.Gd.col(k) = ct.G.col(w.dq[static_cast<std::size_t>(k)]);
    w.lu_q.compute(w.Gd);
    w.rhs.head(ng).noalias() = w.lu_q.solve(-ct.g);
    for (int k = 0; k < ng; ++k) y[w.dq[static_cast<std::size_t>(k)]] += w.rhs[k];
  }
  // Dependent speeds from C v = 0 at the closed configuration (the constraints of the last
  // Newton pass are those of the closed configuration).
  {
    const ConstraintTerms& ct = dae_.constraint_terms();
    w.C.topRows(ng) = ct.G;
    w.C.bottomRows(ncon - ng) = ct.A;
  }
  for (int k = 0; k < ncon; ++k) {
    w.Cd.col(k) = w.C.col(w.dv[static_cast<std::size_t>(k)]);
    y[nv + w.dv[static_cast<std::size_t>(k)]] = 0.0;
  }
  w.lu_v.compute(w.Cd);
  w.rhs.head(ncon).noalias() = -(w.C * y.segment(nv, nv));
  w.sol.head(ncon).noalias() = w.lu_v.solve(w.rhs.head(ncon));
  for (int k = 0; k < ncon; ++k) y[nv + w.dv[static_cast<std::size_t>(k)]] = w.sol[k];
  // Accelerations: a_i from z', a_d from C a + Cdot v = 0.
  dae_.kinematics(y.data());
  const ConstraintTerms& ct = dae_.constraints_at_kinematics(true);
  for (int d = 0; d < nv; ++d) yp[d] = y[nv + d];
  for (int k = 0; k < niv; ++k) yp[nv + w.iv[static_cast<std::size_t>(k)]] = zp[niq + k];
  for (int k = 0; k < ncon; ++k) yp[nv + w.dv[static_cast<std::size_t>(k)]] = 0.0;
  w.rhs.head(ng).noalias() = -(w.C.topRows(ng) * yp.segment(nv, nv));
  w.rhs.head(ng) -= ct.Gdot_v;
  w.rhs.segment(ng, ncon - ng).noalias() = -(w.C.bottomRows(ncon - ng) * yp.segment(nv, nv));
  w.rhs.segment(ng, ncon - ng) -= ct.Adot_v;
  w.sol.head(ncon).noalias() = w.lu_v.solve(w.rhs.head(ncon));
  for (int k = 0; k < ncon; ++k) yp[nv + w.dv[static_cast<std::size_t>(k)]] = w.sol[k];
  for (int i = 0; i < nx; ++i) yp[2 * nv + i] = zp[niq + niv + i];
  for (int i = 2 * nv + nx; i < n0; ++i) yp[i] = 0.0;
  for (int i = 0; i < nc; ++i) yp[n0 + i] = zp[niq + niv + nx + i];
  return true;
}

int Simulator::minimal_residual(const double* z, const double* zp, double* res) {
  if (!expand_minimal(z, zp)) return 1;
  const Model& m = dae_.model();
  Minimal& w = *min_;
  const int nv = m.nv(), nx = m.nx(), n0 = m.ny(), nc = dae_.size() - n0;
  const int ncon = static_cast<int>(w.dv.size());
  const int niq = static_cast<int>(w.iq.size()), niv = static_cast<int>(w.iv.size());
  // Kinematics are current at the expanded (q, v); the constraint rows and multiplier terms of
  // the GGL residual are not needed (zero multipliers, constraints met by construction).
  dae_.set_constraint_rows(false);
  dae_.residual_at_kinematics(w.yw.data(), w.ypw.data(), u_cb_, w.fw.data());
  dae_.set_constraint_rows(true);
  for (int k = 0; k < niq; ++k) res[k] = zp[k] - w.yw[nv + w.iq[static_cast<std::size_t>(k)]];
  // Z^T tau = tau_i - C_i^T C_d^-T tau_d.
  for (int k = 0; k < ncon; ++k) w.rhs[k] = w.fw[nv + w.dv[static_cast<std::size_t>(k)]];
  w.sol.head(ncon).noalias() = w.lu_v.transpose().solve(w.rhs.head(ncon));
  for (int k = 0; k < niv; ++k) {
    const int d = w.iv[static_cast<std::size_t>(k)];
    res[niq + k] = w.fw[nv + d] - w.C.col(d).dot(w.sol.head(ncon));
  }
  for (int i = 0; i < nx; ++i) res[niq + niv + i] = w.fw[2 * nv + i];
  for (int i = 0; i < nc; ++i) res[niq + niv + nx + i] = w.fw[n0 + i];
  return 0;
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

// ---------------------------------------------------------------------------------------------
// Failure reports (diagnostics.hpp).

std::string Simulator::failure_report() {
  std::ostringstream os;
  if (!nonfinite_.empty()) os << "; " << nonfinite_;
  const auto n = N_VGetLength(ida_->y);
  N_Vector w = N_VNew_Serial(n, ida_->ctx), e = N_VNew_Serial(n, ida_->ctx);
  double h = 0.0;
  if (w && e && IDAGetCurrentStep(ida_->mem, &h) == IDA_SUCCESS &&
      IDAGetErrWeights(ida_->mem, w) == IDA_SUCCESS &&
      IDAGetEstLocalErrors(ida_->mem, e) == IDA_SUCCESS) {
    Eigen::VectorXd we = Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(w), n)
                             .cwiseProduct(Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(e), n));
    std::vector<std::string> names;
    for (sunindextype k = 0; k < n; ++k) {
      int i = static_cast<int>(k);
      if (minimal_) {  // z = [q_i, v_i, x, x_c] to y
        const int niq = static_cast<int>(min_->iq.size()), niv = static_cast<int>(min_->iv.size());
        const int nv = dae_.model().nv(), nx = dae_.model().nx();
        i = i < niq              ? min_->iq[static_cast<std::size_t>(i)]
            : i < niq + niv      ? nv + min_->iv[static_cast<std::size_t>(i - niq)]
            : i < niq + niv + nx ? 2 * nv + (i - niq - niv)
                                 : dae_.model().ny() + (i - niq - niv - nx);
      }
      names.push_back(diagnostics::component_name(dae_, i));
    }
    if (!minimal_ && dae_.model().constrained())  // algebraic: outside the error test
      for (int i = 0; i < dae_.size(); ++i)
        if (dae_.is_algebraic(i)) we[i] = 0.0;
    os << "; step size " << h
       << " s; largest weighted local errors: " << diagnostics::largest(we, names);
  }
  // The input and the element value that drove it (the last state IDA reached).
  try {
    double tr = t_;
    IDAGetCurrentTime(ida_->mem, &tr);
    const Eigen::VectorXd yy =
        minimal_ ? min_->yw : Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ida_->y), n);
    const Eigen::VectorXd yyp =
        minimal_ ? min_->ypw : Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ida_->yp), n);
    schedule_.values(tr, u_cb_);
    if (const std::string d = diagnostics::largest_drivers(dae_, tr, yy, yyp, u_cb_); !d.empty())
      os << "; " << d;
  } catch (...) {
    // the report stays without them
  }
  if (w) N_VDestroy(w);
  if (e) N_VDestroy(e);
  return os.str();
}

void Simulator::note_non_finite(double t, const double* y, const double* yp, const double* res,
                                int n) {
  int row = 0;
  while (row < n && std::isfinite(res[row])) ++row;
  // The full y, y' for the names (minimal coordinates: the expanded work vectors).
  const Eigen::VectorXd yy = minimal_ ? min_->yw : Eigen::Map<const Eigen::VectorXd>(y, n);
  const Eigen::VectorXd yyp = minimal_ ? min_->ypw : Eigen::Map<const Eigen::VectorXd>(yp, n);
  try {
    nonfinite_ = "the residual is not finite at t = " + std::to_string(t) + " s: " +
                 diagnostics::first_non_finite(dae_, t, yy, yyp, u_cb_, minimal_ ? 0 : row);
  } catch (...) {
    nonfinite_ = "the residual is not finite at t = " + std::to_string(t) + " s";
  }
}

}  // namespace vsim::core
