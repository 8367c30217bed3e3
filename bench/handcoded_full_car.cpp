#include "handcoded_full_car.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vsim::bench {

double Table::at(double t) const {
  if (rows.empty()) return 0.0;
  if (t < rows.front().first) return rows.front().second;
  // First row strictly after t: the row before it is the last one at or before t.
  auto hi =
      std::upper_bound(rows.begin(), rows.end(), t,
                       [](double x, const std::pair<double, double>& r) { return x < r.first; });
  if (hi == rows.end()) return rows.back().second;
  auto lo = hi - 1;
  return lo->second + (hi->second - lo->second) * (t - lo->first) / (hi->first - lo->first);
}

double Table::left_limit(double t) const {
  if (rows.empty()) return 0.0;
  if (t <= rows.front().first) return rows.front().second;
  // First row at or after t: the row before it is the last one strictly before t.
  auto hi =
      std::lower_bound(rows.begin(), rows.end(), t,
                       [](const std::pair<double, double>& r, double x) { return r.first < x; });
  if (hi == rows.end()) return rows.back().second;
  auto lo = hi - 1;
  return lo->second + (hi->second - lo->second) * (t - lo->first) / (hi->first - lo->first);
}

namespace {

// y = [q (7), v = q' (7), e (4), e' (4)], q = [zs, ztheta, zphi, zu1..zu4].
constexpr int kNq = 7, kNc = 4, kN = 2 * kNq + 2 * kNc, kNw = 11;
constexpr int kV = kNq, kE = 2 * kNq, kEd = 2 * kNq + kNc;
// Input slots w: Fs, Ttheta, Tphi, zr1..zr4, u1..u4.
const std::array<const char*, kNw> kInputNames = {"Fs",  "Ttheta", "Tphi", "zr1", "zr2", "zr3",
                                                  "zr4", "u1",     "u2",   "u3",  "u4"};

void check(int flag, const char* fn) {
  if (flag < 0)
    throw std::runtime_error(std::string(fn) + " failed with flag " + std::to_string(flag));
}

template <class T>
T* check_ptr(T* p, const char* fn) {
  if (p == nullptr) throw std::runtime_error(std::string(fn) + " returned NULL");
  return p;
}

double get(const std::map<std::string, double>& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end())
    throw std::invalid_argument("run_handcoded_full_car: missing parameter " + key);
  return it->second;
}

// Linear full car: M q'' = Q(w) - K q - Cd q' + Ke e, e'' = wn^2 (u - e) - 2 delta wn e'.
// With strut rows G_i = dD_i/dq (D_i of M5: body part [1, -lf, +tf], [1, -lf, -tf], [1, lr, tr],
// [1, lr, -tr], -1 on zu_i) and up_i = c_i G_i.q' + k_i (G_i.q - e_i), the spec body equations
// are -sum G_i^T up_i and the wheel equations +up_i + kt_i (zr_i - zu_i) (spec M5). So
// K = sum k_i G_i G_i^T + diag(0, 0, 0, kt), Cd = sum c_i G_i G_i^T, Ke(:, i) = k_i G_i.
struct Model {
  double M[kNq];
  double K[kNq][kNq] = {}, Cd[kNq][kNq] = {}, Ke[kNq][kNc] = {};
  double kt[kNc];
  double wn2, two_dwn;
  // Current segment [ta, tb]: w(t) = w0 + slope (t - ta), exact since every row time is a break.
  double ta = 0.0, w0[kNw] = {}, slope[kNw] = {};

  void inputs(double t, double* w) const {
    for (int j = 0; j < kNw; ++j) w[j] = w0[j] + slope[j] * (t - ta);
  }
  // Generalised external force Q(w) on q.
  void load(const double* w, double* Q) const {
    Q[0] = w[0], Q[1] = w[1], Q[2] = w[2];
    for (int i = 0; i < kNc; ++i) Q[3 + i] = kt[i] * w[3 + i];
  }
  // f = Q - K q - Cd v + Ke e (the right-hand side of M v' = f).
  void force(const double* y, const double* w, double* f) const {
    load(w, f);
    for (int r = 0; r < kNq; ++r) {
      double s = 0.0;
      for (int c = 0; c < kNq; ++c) s += K[r][c] * y[c] + Cd[r][c] * y[kV + c];
      for (int i = 0; i < kNc; ++i) s -= Ke[r][i] * y[kE + i];
      f[r] -= s;
    }
  }
  // Consistent y' at (t, y): explicit for this model.
  void derivative(double t, const double* y, double* yp) const {
    double w[kNw], f[kNq];
    inputs(t, w);
    force(y, w, f);
    for (int r = 0; r < kNq; ++r) yp[r] = y[kV + r], yp[kV + r] = f[r] / M[r];
    for (int i = 0; i < kNc; ++i) {
      yp[kE + i] = y[kEd + i];
      yp[kEd + i] = wn2 * (w[7 + i] - y[kE + i]) - two_dwn * y[kEd + i];
    }
  }
};

Model make_model(const std::map<std::string, double>& p) {
  const double lf = get(p, "lf"), lr = get(p, "lr"), tf = get(p, "tf"), tr = get(p, "tr");
  const double a[kNc][3] = {{1, -lf, tf}, {1, -lf, -tf}, {1, lr, tr}, {1, lr, -tr}};
  const double mc[kNc] = {get(p, "mf"), get(p, "mf"), get(p, "mr"), get(p, "mr")};
  const double kc[kNc] = {get(p, "kf"), get(p, "kf"), get(p, "kr"), get(p, "kr")};
  const double cc[kNc] = {get(p, "cf"), get(p, "cf"), get(p, "cr"), get(p, "cr")};
  const double ktc[kNc] = {get(p, "ktf"), get(p, "ktf"), get(p, "ktr"), get(p, "ktr")};
  Model m;
  m.M[0] = get(p, "ms"), m.M[1] = get(p, "Itheta"), m.M[2] = get(p, "Iphi");
  for (int i = 0; i < kNc; ++i) {
    m.M[3 + i] = mc[i];
    m.kt[i] = ktc[i];
    double G[kNq] = {a[i][0], a[i][1], a[i][2], 0, 0, 0, 0};
    G[3 + i] = -1.0;
    for (int r = 0; r < kNq; ++r) {
      for (int c = 0; c < kNq; ++c) {
        m.K[r][c] += kc[i] * G[r] * G[c];
        m.Cd[r][c] += cc[i] * G[r] * G[c];
      }
      m.Ke[r][i] = kc[i] * G[r];
    }
    m.K[3 + i][3 + i] += ktc[i];
  }
  const double wn = get(p, "wn");
  m.wn2 = wn * wn;
  m.two_dwn = 2.0 * get(p, "delta") * wn;
  return m;
}

// F(t, y, y') = [q' - v; M v' - f; e' - e_dot; e_dot' + 2 delta wn e_dot + wn^2 (e - u)].
int residual(sunrealtype t, N_Vector yy, N_Vector yd, N_Vector rr, void* user) {
  const Model& m = *static_cast<const Model*>(user);
  const double* y = N_VGetArrayPointer(yy);
  const double* yp = N_VGetArrayPointer(yd);
  double* F = N_VGetArrayPointer(rr);
  double w[kNw], f[kNq];
  m.inputs(t, w);
  m.force(y, w, f);
  for (int r = 0; r < kNq; ++r) {
    F[r] = yp[r] - y[kV + r];
    F[kV + r] = m.M[r] * yp[kV + r] - f[r];
  }
  for (int i = 0; i < kNc; ++i) {
    F[kE + i] = yp[kE + i] - y[kEd + i];
    F[kEd + i] = yp[kEd + i] + m.two_dwn * y[kEd + i] + m.wn2 * (y[kE + i] - w[7 + i]);
  }
  return 0;
}

// J = dF/dy + cj dF/dy' (exact: F is linear in y and y').
int jacobian(sunrealtype, sunrealtype cj, N_Vector, N_Vector, N_Vector, SUNMatrix J, void* user,
             N_Vector, N_Vector, N_Vector) {
  const Model& m = *static_cast<const Model*>(user);
  SUNMatZero(J);
  for (int r = 0; r < kNq; ++r) {
    SM_ELEMENT_D(J, r, r) = cj;
    SM_ELEMENT_D(J, r, kV + r) = -1.0;
    SM_ELEMENT_D(J, kV + r, kV + r) = cj * m.M[r];
    for (int c = 0; c < kNq; ++c) {
      SM_ELEMENT_D(J, kV + r, c) = m.K[r][c];
      SM_ELEMENT_D(J, kV + r, kV + c) += m.Cd[r][c];
    }
    for (int i = 0; i < kNc; ++i) SM_ELEMENT_D(J, kV + r, kE + i) = -m.Ke[r][i];
  }
  for (int i = 0; i < kNc; ++i) {
    SM_ELEMENT_D(J, kE + i, kE + i) = cj;
    SM_ELEMENT_D(J, kE + i, kEd + i) = -1.0;
    SM_ELEMENT_D(J, kEd + i, kEd + i) = cj + m.two_dwn;
    SM_ELEMENT_D(J, kEd + i, kE + i) = m.wn2;
  }
  return 0;
}

// Owns the SUNDIALS objects so that an exception frees them.
struct Ida {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, yp = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  Ida() = default;
  Ida(const Ida&) = delete;
  Ida& operator=(const Ida&) = delete;
  ~Ida() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (yp) N_VDestroy(yp);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

HandcodedResult run_handcoded_full_car(const std::map<std::string, double>& params,
                                       const HandcodedInputs& in, double t_end, double rtol,
                                       double atol, double dt_out, int max_order,
                                       const SolverParts& parts) {
  if (!(t_end > 0.0) || !(dt_out > 0.0)) {
    throw std::invalid_argument("run_handcoded_full_car: t_end and dt_out must be positive");
  }
  std::array<const Table*, kNw> tables{};
  for (const auto& [name, table] : in.tables) {
    auto it = std::find(kInputNames.begin(), kInputNames.end(), name);
    if (it == kInputNames.end())
      throw std::invalid_argument("run_handcoded_full_car: unknown input " + name);
    for (std::size_t r = 1; r < table.rows.size(); ++r) {
      if (table.rows[r].first < table.rows[r - 1].first) {
        throw std::invalid_argument("run_handcoded_full_car: table " + name + " not sorted");
      }
    }
    tables[static_cast<std::size_t>(it - kInputNames.begin())] = &table;
  }
  Model model = make_model(params);

  // Segment ends: every row time inside (0, t_end), then t_end.
  std::vector<double> ends;
  for (const Table* tab : tables) {
    if (!tab) continue;
    for (const auto& row : tab->rows) {
      if (row.first > 0.0 && row.first < t_end) ends.push_back(row.first);
    }
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(t_end);

  auto set_segment = [&](double ta, double tb) {
    model.ta = ta;
    for (int j = 0; j < kNw; ++j) {
      const Table* tab = tables[static_cast<std::size_t>(j)];
      const double wa = tab ? tab->at(ta) : 0.0, wb = tab ? tab->left_limit(tb) : 0.0;
      model.w0[j] = wa;
      model.slope[j] = (wb - wa) / (tb - ta);
    }
  };

  Ida ida;
  check(SUNContext_Create(nullptr, &ida.ctx), "SUNContext_Create");
  ida.y = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  ida.yp = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  if (parts.vector_ops) {  // before IDAInit, which clones y for its work vectors
    parts.vector_ops(ida.y);
    parts.vector_ops(ida.yp);
  }
  double* y = N_VGetArrayPointer(ida.y);
  double* yp = N_VGetArrayPointer(ida.yp);
  N_VConst(0.0, ida.y);
  set_segment(0.0, ends.front());
  model.derivative(0.0, y, yp);

  ida.mem = check_ptr(IDACreate(ida.ctx), "IDACreate");
  check(IDAInit(ida.mem, residual, 0.0, ida.y, ida.yp), "IDAInit");
  check(IDASStolerances(ida.mem, rtol, atol), "IDASStolerances");
  check(IDASetUserData(ida.mem, &model), "IDASetUserData");
  ida.A = check_ptr(SUNDenseMatrix(kN, kN, ida.ctx), "SUNDenseMatrix");
  if (parts.matrix_zero) parts.matrix_zero(ida.A);
  ida.LS = check_ptr(
      parts.dense_solver ? parts.dense_solver(kN, ida.ctx) : SUNLinSol_Dense(ida.y, ida.A, ida.ctx),
      "SUNLinSol_Dense");
  check(IDASetLinearSolver(ida.mem, ida.LS, ida.A), "IDASetLinearSolver");
  check(IDASetJacFn(ida.mem, jacobian), "IDASetJacFn");
  check(IDASetMaxOrd(ida.mem, max_order), "IDASetMaxOrd");
  check(IDASetMaxNumSteps(ida.mem, 1000000), "IDASetMaxNumSteps");

  HandcodedResult res;
  auto record = [&](double t) {
    res.times.push_back(t);
    res.zs_ztheta_zphi.push_back({y[0], y[1], y[2]});
  };
  // IDAReInit resets IDA's counters, so they are summed per segment.
  auto add_stats = [&]() {
    long n = 0;
    check(IDAGetNumSteps(ida.mem, &n), "IDAGetNumSteps");
    res.steps += n;
    check(IDAGetNumResEvals(ida.mem, &n), "IDAGetNumResEvals");
    res.residual_evals += n;
    check(IDAGetNumJacEvals(ida.mem, &n), "IDAGetNumJacEvals");
    res.jac_evals += n;
    check(IDAGetNumNonlinSolvConvFails(ida.mem, &n), "IDAGetNumNonlinSolvConvFails");
    res.nonlinear_failures += n;
    check(IDAGetNumErrTestFails(ida.mem, &n), "IDAGetNumErrTestFails");
    res.error_test_failures += n;
  };

  const long n_out = static_cast<long>(std::floor(t_end / dt_out * (1.0 + 1e-12))) + 1;
  record(0.0);
  long k = 1;
  double t = 0.0;
  for (std::size_t s = 0; s < ends.size(); ++s) {
    const double tb = ends[s];
    const double eps = 1e-12 * std::max(1.0, std::abs(tb));
    check(IDASetStopTime(ida.mem, tb), "IDASetStopTime");
    for (; k < n_out && static_cast<double>(k) * dt_out <= tb + eps; ++k) {
      const double tk = static_cast<double>(k) * dt_out;
      check(IDASolve(ida.mem, tb - tk <= eps ? tb : tk, &t, ida.y, ida.yp, IDA_NORMAL), "IDASolve");
      record(tk);
    }
    if (t < tb) check(IDASolve(ida.mem, tb, &t, ida.y, ida.yp, IDA_NORMAL), "IDASolve");
    add_stats();
    if (s + 1 < ends.size()) {
      set_segment(tb, ends[s + 1]);
      model.derivative(tb, y, yp);  // inputs may jump at tb; the state is continuous
      check(IDAReInit(ida.mem, tb, ida.y, ida.yp), "IDAReInit");
    }
  }
  res.final_zs = y[0];
  res.final_ztheta = y[1];
  res.final_zphi = y[2];
  return res;
}

}  // namespace vsim::bench
