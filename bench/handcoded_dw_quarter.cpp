#include "handcoded_dw_quarter.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vsim::bench {
namespace {

constexpr int kNq = 4, kNg = 2, kN = 2 * kNq + 2 * kNg;  // y = [q, v, lambda, mu]
constexpr int kV = kNq, kL = 2 * kNq, kMu = 2 * kNq + kNg;
constexpr int kNw = 2;  // inputs Fs, zr
const std::array<const char*, kNw> kInputNames = {"Fs", "zr"};

// ---- forward-mode dual numbers (exact first derivatives) ----------------------------------
template <int N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};
  Dual() = default;
  Dual(double x) : v(x) {}  // NOLINT: constants promote implicitly
};
template <int N>
Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  a.v += b.v;
  for (int i = 0; i < N; ++i) a.d[i] += b.d[i];
  return a;
}
template <int N>
Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  a.v -= b.v;
  for (int i = 0; i < N; ++i) a.d[i] -= b.d[i];
  return a;
}
template <int N>
Dual<N> operator-(Dual<N> a) {
  a.v = -a.v;
  for (int i = 0; i < N; ++i) a.d[i] = -a.d[i];
  return a;
}
template <int N>
Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v * b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int N>
Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v / b.v);
  for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) / b.v;
  return r;
}
template <int N>
Dual<N> operator+(Dual<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
Dual<N> operator+(double b, Dual<N> a) {
  a.v += b;
  return a;
}
template <int N>
Dual<N> operator-(Dual<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
Dual<N> operator-(double b, const Dual<N>& a) {
  return Dual<N>(b) - a;
}
template <int N>
Dual<N> operator*(Dual<N> a, double b) {
  a.v *= b;
  for (int i = 0; i < N; ++i) a.d[i] *= b;
  return a;
}
template <int N>
Dual<N> operator*(double b, const Dual<N>& a) {
  return a * b;
}
template <int N>
Dual<N> sin(const Dual<N>& a) {
  Dual<N> r(std::sin(a.v));
  const double c = std::cos(a.v);
  for (int i = 0; i < N; ++i) r.d[i] = c * a.d[i];
  return r;
}
template <int N>
Dual<N> cos(const Dual<N>& a) {
  Dual<N> r(std::cos(a.v));
  const double s = -std::sin(a.v);
  for (int i = 0; i < N; ++i) r.d[i] = s * a.d[i];
  return r;
}
template <int N>
Dual<N> sqrt(const Dual<N>& a) {
  Dual<N> r(std::sqrt(a.v));
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] / (2.0 * r.v);
  return r;
}
inline double value(double x) {
  return x;
}
template <int N>
double value(const Dual<N>& x) {
  return x.v;
}

// ---- the mechanism ------------------------------------------------------------------------
// Plane (Y, Z) of ISO axes, positions relative to Q at the nominal configuration. A rotation by
// t about +X maps (y, z) to (y cos t - z sin t, y sin t + z cos t).
template <class T>
struct V2 {
  T y, z;
};
template <class T>
V2<T> rot(const T& c, const T& s, const V2<double>& r) {
  return {c * r.y - s * r.z, s * r.y + c * r.z};
}
template <class T>
V2<T> perp(const V2<T>& r) {  // d/dt of R(t) r per unit rate: X x r
  return {-r.z, r.y};
}
template <class T>
T dot(const V2<T>& a, const V2<T>& b) {
  return a.y * b.y + a.z * b.z;
}

// Spec M8 side 1, ISO (Y, Z) = (listing y, -listing x).
const V2<double> kB0{-0.94, 0.05}, kA0{-1.0, -0.25}, kR0{-1.04, 0.25};
const V2<double> kC_B{-0.46, -0.20};  // C - B, on the upper wishbone
const V2<double> kD_A{-0.40, 0.0};    // D - A, on the lower wishbone
const V2<double> kP_C{-0.10, -0.05}, kS_C{0.0, -0.05}, kT_C{-0.10, -0.20}, kD_C{0.0, -0.10};

struct Params {
  double ms, mu, Iu, k, c, kt, L0;
};

// Everything the residual and the consistent initialisation need at (q, v): constraint g and
// its Jacobian G (rows Y, Z), the mass matrix M, velocity-product forces h = c(q, v), the
// applied generalised forces Q, the bias acceleration of g (g'' at v' = 0) and the outputs.
template <class T>
struct Terms {
  T g[kNg], G[kNg][kNq], M[kNq][kNq], h[kNq], Q[kNq], gdd0[kNg];
  T zu, D;
};

template <class T>
void evaluate(const Params& p, const T* q, const T* v, const double* w, Terms<T>& o) {
  const T &zs = q[0], &a = q[1], &b = q[2], &c = q[3];
  const T &da = v[1], &db = v[2], phid = v[1] + v[3];
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
  const T phi = a + c, cp = cos(phi), sp = sin(phi);
  const V2<T> uC = rot(ca, sa, kC_B), lD = rot(cb, sb, kD_A);
  const V2<T> wP = rot(cp, sp, kP_C), wS = rot(cp, sp, kS_C), wT = rot(cp, sp, kT_C),
              wD = rot(cp, sp, kD_C);
  const V2<T> nC = perp(uC), nP = perp(wP), nS = perp(wS), nT = perp(wT), nD = perp(wD),
              nL = perp(lD);

  // g = D_lower - D_upright (the heave zs cancels), G = dg/dq.
  o.g[0] = kA0.y + lD.y - (kB0.y + uC.y + wD.y);
  o.g[1] = kA0.z + lD.z - (kB0.z + uC.z + wD.z);
  const V2<T> Ga{-(nC.y + nD.y), -(nC.z + nD.z)};
  o.G[0][0] = T(0.0), o.G[0][1] = Ga.y, o.G[0][2] = nL.y, o.G[0][3] = -nD.y;
  o.G[1][0] = T(0.0), o.G[1][1] = Ga.z, o.G[1][2] = nL.z, o.G[1][3] = -nD.z;
  // g'' at v' = 0: centripetal terms, -(R r) t'^2 per pin.
  const T da2 = da * da, db2 = db * db, phid2 = phid * phid;
  o.gdd0[0] = -lD.y * db2 + uC.y * da2 + wD.y * phid2;
  o.gdd0[1] = -lD.z * db2 + uC.z * da2 + wD.z * phid2;

  // Wheel centre P (upright cm): Jacobian columns (zs, a, b, c).
  const V2<T> JP[kNq] = {{T(0.0), T(1.0)}, {nC.y + nP.y, nC.z + nP.z}, {T(0.0), T(0.0)}, nP};
  for (int r = 0; r < kNq; ++r)
    for (int s = 0; s < kNq; ++s) o.M[r][s] = p.mu * dot(JP[r], JP[s]);
  o.M[0][0] = o.M[0][0] + p.ms;
  o.M[1][1] = o.M[1][1] + p.Iu, o.M[1][3] = o.M[1][3] + p.Iu;  // upright angle phi = a + c
  o.M[3][1] = o.M[3][1] + p.Iu, o.M[3][3] = o.M[3][3] + p.Iu;
  const V2<T> aP0{-(uC.y * da2 + wP.y * phid2), -(uC.z * da2 + wP.z * phid2)};
  for (int r = 0; r < kNq; ++r) o.h[r] = p.mu * dot(JP[r], aP0);

  // Strut R (body) - S (upright): L = |S - R|, f = -k (L - L0) - c L' pushes them apart.
  const V2<T> SR{kB0.y + uC.y + wS.y - kR0.y, kB0.z + uC.z + wS.z - kR0.z};
  const T L = sqrt(dot(SR, SR));
  const V2<T> e{SR.y / L, SR.z / L};
  const T dL[kNq] = {T(0.0), dot(e, nC) + dot(e, nS), T(0.0), dot(e, nS)};
  const T Ld = dL[1] * v[1] + dL[3] * v[3];
  const T f = -p.k * (L - p.L0) - p.c * Ld;
  // Tyre: vertical spring at T, F = kt (zr - s), s = T_z - T_z,nominal.
  const T sT = zs + uC.z + wT.z - (kC_B.z + kT_C.z);
  const T Ft = p.kt * (w[1] - sT);
  const T dsT[kNq] = {T(1.0), nC.z + nT.z, T(0.0), nT.z};
  for (int r = 0; r < kNq; ++r) o.Q[r] = f * dL[r] + Ft * dsT[r];
  o.Q[0] = o.Q[0] + w[0];  // load Fs at Q, up

  o.zu = zs + uC.z + wP.z - (kC_B.z + kP_C.z);
  o.D = L - p.L0;
}

// F for scalar T at y = [q, v, lambda, mu] (q, v of type T), y' = [q', v', ...] (double).
template <class T>
void residual_rows(const Params& p, const T* q, const T* v, const double* lam, const double* mu,
                   const double* qp, const double* vp, const double* w, T* F, Terms<T>& o) {
  evaluate(p, q, v, w, o);
  for (int i = 0; i < kNq; ++i) {
    T rq = qp[i] - v[i], rv = o.h[i] - o.Q[i];
    for (int k = 0; k < kNg; ++k) {
      rq = rq + o.G[k][i] * mu[k];
      rv = rv + o.G[k][i] * lam[k];
    }
    for (int j = 0; j < kNq; ++j) rv = rv + o.M[i][j] * vp[j];
    F[i] = rq;
    F[kV + i] = rv;
  }
  for (int k = 0; k < kNg; ++k) {
    T gv = T(0.0);
    for (int j = 0; j < kNq; ++j) gv = gv + o.G[k][j] * v[j];
    F[kL + k] = o.g[k];
    F[kMu + k] = gv;
  }
}

struct Model {
  Params p;
  // Current segment [ta, tb]: w(t) = w0 + slope (t - ta), exact since every row time is a break.
  double ta = 0.0, w0[kNw] = {}, slope[kNw] = {};
  void inputs(double t, double* w) const {
    for (int j = 0; j < kNw; ++j) w[j] = w0[j] + slope[j] * (t - ta);
  }
};

int residual(sunrealtype t, N_Vector yy, N_Vector yd, N_Vector rr, void* user) {
  const Model& m = *static_cast<const Model*>(user);
  const double* y = N_VGetArrayPointer(yy);
  const double* yp = N_VGetArrayPointer(yd);
  double w[kNw];
  m.inputs(t, w);
  Terms<double> o;
  residual_rows(m.p, y, y + kV, y + kL, y + kMu, yp, yp + kV, w, N_VGetArrayPointer(rr), o);
  return 0;
}

// J = dF/dy + cj dF/dy', exact: the q and v columns by dual numbers, the rest in closed form
// (dF/dq' = I, dF/dv' = M, dF/dlambda = [0; G^T; 0; 0], dF/dmu = [G^T; 0; 0; 0]).
int jacobian(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yd, N_Vector, SUNMatrix J,
             void* user, N_Vector, N_Vector, N_Vector) {
  using D8 = Dual<2 * kNq>;
  const Model& m = *static_cast<const Model*>(user);
  const double* y = N_VGetArrayPointer(yy);
  const double* yp = N_VGetArrayPointer(yd);
  double w[kNw];
  m.inputs(t, w);
  D8 qv[2 * kNq], F[kN];
  for (int i = 0; i < 2 * kNq; ++i) {
    qv[i] = D8(y[i]);
    qv[i].d[static_cast<std::size_t>(i)] = 1.0;
  }
  Terms<D8> o;
  residual_rows(m.p, qv, qv + kV, y + kL, y + kMu, yp, yp + kV, w, F, o);
  SUNMatZero(J);
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < 2 * kNq; ++c) SM_ELEMENT_D(J, r, c) = F[r].d[static_cast<std::size_t>(c)];
  for (int i = 0; i < kNq; ++i) {
    SM_ELEMENT_D(J, i, i) += cj;
    for (int j = 0; j < kNq; ++j) SM_ELEMENT_D(J, kV + i, kV + j) += cj * o.M[i][j].v;
    for (int k = 0; k < kNg; ++k) {
      SM_ELEMENT_D(J, i, kMu + k) = o.G[k][i].v;
      SM_ELEMENT_D(J, kV + i, kL + k) = o.G[k][i].v;
    }
  }
  return 0;
}

// Solves A x = b in place (n <= 8) by Gaussian elimination with partial pivoting.
template <int N>
void solve_dense(double (&A)[N][N], double (&b)[N]) {
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    if (!(std::abs(A[piv][c]) > 1e-300))
      throw std::runtime_error("run_handcoded_dw_quarter: singular constrained system");
    if (piv != c) {
      for (int k = 0; k < N; ++k) std::swap(A[c][k], A[piv][k]);
      std::swap(b[c], b[piv]);
    }
    for (int r = c + 1; r < N; ++r) {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < N; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = N - 1; r >= 0; --r) {
    for (int k = r + 1; k < N; ++k) b[r] -= A[r][k] * b[k];
    b[r] /= A[r][r];
  }
}

// Consistent y' and multipliers at (q, v): the KKT system
// [M G^T; G 0] [v'; lambda] = [Q - h; -g''(v' = 0)], mu = 0, q' = v, multiplier rates 0.
void make_consistent(const Model& m, double t, double* y, double* yp) {
  double w[kNw];
  m.inputs(t, w);
  Terms<double> o;
  evaluate(m.p, y, y + kV, w, o);
  constexpr int n = kNq + kNg;
  double K[n][n] = {}, rhs[n] = {};
  for (int i = 0; i < kNq; ++i) {
    for (int j = 0; j < kNq; ++j) K[i][j] = o.M[i][j];
    for (int k = 0; k < kNg; ++k) K[i][kNq + k] = K[kNq + k][i] = o.G[k][i];
    rhs[i] = o.Q[i] - o.h[i];
  }
  for (int k = 0; k < kNg; ++k) rhs[kNq + k] = -o.gdd0[k];
  solve_dense(K, rhs);
  for (int i = 0; i < kNq; ++i) yp[i] = y[kV + i], yp[kV + i] = rhs[i];
  for (int k = 0; k < kNg; ++k) {
    y[kL + k] = rhs[kNq + k];
    y[kMu + k] = 0.0;
    yp[kL + k] = yp[kMu + k] = 0.0;
  }
}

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
    throw std::invalid_argument("run_handcoded_dw_quarter: missing parameter " + key);
  return it->second;
}

struct Ida {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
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
    for (N_Vector v : {atol, id, yp, y})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

DwQuarterResult run_handcoded_dw_quarter(const std::map<std::string, double>& params,
                                         const HandcodedInputs& in, double t_end, double rtol,
                                         double atol, double dt_out, int max_order) {
  if (!(t_end > 0.0) || !(dt_out > 0.0))
    throw std::invalid_argument("run_handcoded_dw_quarter: t_end and dt_out must be positive");
  std::array<const Table*, kNw> tables{};
  for (const auto& [name, table] : in.tables) {
    auto it = std::find_if(kInputNames.begin(), kInputNames.end(),
                           [&](const char* s) { return name == s; });
    if (it == kInputNames.end())
      throw std::invalid_argument("run_handcoded_dw_quarter: unknown input " + name);
    for (std::size_t r = 1; r < table.rows.size(); ++r)
      if (table.rows[r].first < table.rows[r - 1].first)
        throw std::invalid_argument("run_handcoded_dw_quarter: table " + name + " not sorted");
    tables[static_cast<std::size_t>(it - kInputNames.begin())] = &table;
  }
  Model model;
  model.p = {get(params, "ms"),
             get(params, "mu"),
             get(params, "Iu"),
             get(params, "k"),
             get(params, "c"),
             get(params, "kt"),
             0.0};
  const V2<double> SR0{kB0.y + kC_B.y + kS_C.y - kR0.y, kB0.z + kC_B.z + kS_C.z - kR0.z};
  model.p.L0 = std::sqrt(dot(SR0, SR0));

  // Segment ends: every row time inside (0, t_end), then t_end.
  std::vector<double> ends;
  for (const Table* tab : tables) {
    if (!tab) continue;
    for (const auto& row : tab->rows)
      if (row.first > 0.0 && row.first < t_end) ends.push_back(row.first);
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
  ida.id = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  ida.atol = check_ptr(N_VNew_Serial(kN, ida.ctx), "N_VNew_Serial");
  double* y = N_VGetArrayPointer(ida.y);
  double* yp = N_VGetArrayPointer(ida.yp);
  double* id = N_VGetArrayPointer(ida.id);
  double* at = N_VGetArrayPointer(ida.atol);
  for (int i = 0; i < kN; ++i) {
    const bool algebraic = i >= kL;
    id[i] = algebraic ? 0.0 : 1.0;
    // As vsim's Simulator: the multipliers' weights do not limit the Newton iteration either.
    at[i] = algebraic ? 1e6 : atol;
  }
  N_VConst(0.0, ida.y);
  set_segment(0.0, ends.front());
  make_consistent(model, 0.0, y, yp);

  ida.mem = check_ptr(IDACreate(ida.ctx), "IDACreate");
  check(IDAInit(ida.mem, residual, 0.0, ida.y, ida.yp), "IDAInit");
  check(IDASVtolerances(ida.mem, rtol, ida.atol), "IDASVtolerances");
  check(IDASetUserData(ida.mem, &model), "IDASetUserData");
  ida.A = check_ptr(SUNDenseMatrix(kN, kN, ida.ctx), "SUNDenseMatrix");
  ida.LS = check_ptr(SUNLinSol_Dense(ida.y, ida.A, ida.ctx), "SUNLinSol_Dense");
  check(IDASetLinearSolver(ida.mem, ida.LS, ida.A), "IDASetLinearSolver");
  check(IDASetJacFn(ida.mem, jacobian), "IDASetJacFn");
  check(IDASetMaxOrd(ida.mem, max_order), "IDASetMaxOrd");
  check(IDASetMaxNumSteps(ida.mem, 1000000), "IDASetMaxNumSteps");
  check(IDASetId(ida.mem, ida.id), "IDASetId");
  check(IDASetSuppressAlg(ida.mem, SUNTRUE), "IDASetSuppressAlg");

  DwQuarterResult res;
  auto record = [&](double t) {
    double w[kNw];
    model.inputs(t, w);
    Terms<double> o;
    evaluate(model.p, y, y + kV, w, o);
    res.times.push_back(t);
    res.zs_zu_D.push_back({y[0], o.zu, o.D});
    for (int k = 0; k < kNg; ++k) {
      double gv = 0.0;
      for (int j = 0; j < kNq; ++j) gv += o.G[k][j] * y[kV + j];
      res.max_g = std::max(res.max_g, std::abs(o.g[k]));
      res.max_Gv = std::max(res.max_Gv, std::abs(gv));
    }
  };
  auto add_stats = [&]() {  // IDAReInit resets IDA's counters
    long n = 0;
    check(IDAGetNumSteps(ida.mem, &n), "IDAGetNumSteps");
    res.steps += n;
    check(IDAGetNumResEvals(ida.mem, &n), "IDAGetNumResEvals");
    res.residual_evals += n;
    check(IDAGetNumJacEvals(ida.mem, &n), "IDAGetNumJacEvals");
    res.jac_evals += n;
    check(IDAGetNumNonlinSolvIters(ida.mem, &n), "IDAGetNumNonlinSolvIters");
    res.nonlinear_iterations += n;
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
      make_consistent(model, tb, y, yp);  // the inputs jump at tb; q and v are continuous
      check(IDAReInit(ida.mem, tb, ida.y, ida.yp), "IDAReInit");
    }
  }
  res.final_values = res.zs_zu_D.back();
  return res;
}

}  // namespace vsim::bench
