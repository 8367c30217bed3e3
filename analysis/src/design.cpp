#include "vsim/analysis/design.hpp"

#include "vsim/lti/algebra.hpp"
#include "vsim/lti/response.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

// Fortran interfaces (gfortran: trailing hidden lengths of CHARACTER arguments).
extern "C" {
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g, const int* ldg,
             double* q, const int* ldq, double* rcond, double* wr, double* wi, double* s,
             const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t);
void tb01pd_(const char* job, const char* equil, const int* n, const int* m, const int* p,
             double* a, const int* lda, double* b, const int* ldb, double* c, const int* ldc,
             int* nr, const double* tol, int* iwork, double* dwork, const int* ldwork, int* info,
             std::size_t, std::size_t);
void ab09md_(const char* dico, const char* job, const char* equil, const char* ordsel, const int* n,
             const int* m, const int* p, int* nr, const double* alpha, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, int* ns, double* hsv,
             const double* tol, int* iwork, double* dwork, const int* ldwork, int* iwarn, int* info,
             std::size_t, std::size_t, std::size_t, std::size_t);
void sb10id_(const int* n, const int* m, const int* np, double* a, const int* lda, double* b,
             const int* ldb, double* c, const int* ldc, double* d, const int* ldd,
             const double* factor, int* nk, double* ak, const int* ldak, double* bk,
             const int* ldbk, double* ck, const int* ldck, double* dk, const int* lddk,
             double* rcond, int* iwork, double* dwork, const int* ldwork, int* bwork, int* info);
using Selctg = int (*)(const double*, const double*, const double*);
void dgges_(const char* jobvsl, const char* jobvsr, const char* sort, Selctg selctg, const int* n,
            double* a, const int* lda, double* b, const int* ldb, int* sdim, double* alphar,
            double* alphai, double* beta, double* vsl, const int* ldvsl, double* vsr,
            const int* ldvsr, double* work, const int* lwork, int* bwork, int* info, std::size_t,
            std::size_t, std::size_t);
void dtgsyl_(const char* trans, const int* ijob, const int* m, const int* n, const double* a,
             const int* lda, const double* b, const int* ldb, double* c, const int* ldc,
             const double* d, const int* ldd, const double* e, const int* lde, double* f,
             const int* ldf, double* scale, double* dif, double* work, const int* lwork, int* iwork,
             int* info, std::size_t);
}

namespace vsim::analysis {

using lti::is_stable;
using lti::peak_gain;
using lti::poles;

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

int ld(Eigen::Index n) {
  return std::max(1, static_cast<int>(n));
}

MatrixXd symmetric(const MatrixXd& M) {
  return 0.5 * (M + M.transpose());
}

}  // namespace

MatrixXd solve_care(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q) {
  const int n = static_cast<int>(A.rows());
  if (A.cols() != n || G.rows() != n || G.cols() != n || Q.rows() != n || Q.cols() != n)
    throw std::invalid_argument("solve_care: A, G and Q must be square of one size");
  if (n == 0) return MatrixXd(0, 0);
  MatrixXd a = A, g = symmetric(G), q = symmetric(Q);
  MatrixXd s(2 * n, 2 * n), u(2 * n, 2 * n);
  VectorXd wr(2 * n), wi(2 * n);
  std::vector<int> iwork(static_cast<std::size_t>(2 * n)), bwork(static_cast<std::size_t>(2 * n));
  const int ldwork = std::max(2, 6 * n) + 8 * n * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  double rcond = 0.0;
  int info = 0;
  const int n2 = 2 * n;
  sb02md_("C", "D", "U", "G", "S", &n, a.data(), &n, g.data(), &n, q.data(), &n, &rcond, wr.data(),
          wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(), &ldwork,
          bwork.data(), &info, 1, 1, 1, 1, 1);
  if (info != 0) {
    static const char* reasons[] = {
        "",
        "singular A",
        "the Hamiltonian cannot be reduced to Schur form",
        "the Schur form cannot be ordered",
        ("the Hamiltonian has fewer than n stable eigenvalues (eigenvalues on the imaginary axis: "
         "the system is not stabilisable or not detectable)"),
        "the solution is singular to working precision (U11 singular)"};
    throw std::runtime_error(
        std::string("Riccati equation (SLICOT SB02MD): ") +
        (info > 0 && info <= 5 ? reasons[info] : "illegal argument " + std::to_string(-info)));
  }
  return symmetric(q);
}

double care_residual(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& X) {
  return (A.transpose() * X + X * A - X * G * X + Q).norm();
}

lti::StateSpace minimal_realisation(const lti::StateSpace& g, double tol) {
  g.check();
  const int n = g.num_states(), m = g.num_inputs(), p = g.num_outputs();
  if (n == 0) return g;
  const int mp = std::max(m, p);
  MatrixXd a = g.A, b = MatrixXd::Zero(n, std::max(1, mp)), c = MatrixXd::Zero(std::max(1, mp), n);
  b.leftCols(m) = g.B;
  c.topRows(p) = g.C;
  const int lda = n, ldb = n, ldc = std::max(1, mp);
  int nr = 0, info = 0;
  std::vector<int> iwork(static_cast<std::size_t>(n + mp));
  const int ldwork = std::max(1, n + std::max(n, 3 * std::max(m, p))) + 4 * n * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  tb01pd_("M", "S", &n, &m, &p, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, &nr, &tol,
          iwork.data(), dwork.data(), &ldwork, &info, 1, 1);
  if (info != 0)
    throw std::runtime_error("minimal realisation (SLICOT TB01PD) failed, info " +
                             std::to_string(info));
  return {a.topLeftCorner(nr, nr), b.topLeftCorner(nr, m), c.topLeftCorner(p, nr), g.D};
}

BalancedTruncation balanced_truncation(const lti::StateSpace& g, int order) {
  g.check();
  const int n = g.num_states(), m = g.num_inputs(), p = g.num_outputs();
  BalancedTruncation r;
  if (n == 0 || m == 0 || p == 0) {
    r.system = g;
    return r;
  }
  MatrixXd a = g.A, b = g.B, c = MatrixXd::Zero(std::max(1, p), n);
  c.topRows(p) = g.C;
  int nr = std::clamp(order, 0, n), ns = 0, iwarn = 0, info = 0;
  const double alpha = 0.0, tol = 0.0;
  VectorXd hsv = VectorXd::Zero(n);
  std::vector<int> iwork(static_cast<std::size_t>(n));
  const int ldwork =
      std::max(1, n * (2 * n + std::max({n, m, p}) + 5) + n * (n + 1) / 2) + 4 * n * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const int ldc = std::max(1, p);
  ab09md_("C", "B", "N", order < 0 ? "A" : "F", &n, &m, &p, &nr, &alpha, a.data(), &n, b.data(), &n,
          c.data(), &ldc, &ns, hsv.data(), &tol, iwork.data(), dwork.data(), &ldwork, &iwarn, &info,
          1, 1, 1, 1);
  if (info != 0)
    throw std::runtime_error(
        "balanced truncation (SLICOT AB09MD) failed: " +
        std::string(info == 1   ? "the Schur form of A failed"
                    : info == 2 ? "stable and unstable poles too close to separate"
                    : info == 3 ? "the Hankel singular values failed"
                                : "illegal argument " + std::to_string(-info)));
  r.system = {a.topLeftCorner(nr, nr), b.topLeftCorner(nr, m), c.topLeftCorner(p, nr), g.D};
  r.unstable_order = n - ns;
  r.hankel_singular_values = hsv.head(ns);
  const int kept_stable = nr - r.unstable_order;
  for (int i = kept_stable; i < ns; ++i) r.error_bound += 2.0 * hsv[i];
  return r;
}

double ncf_closed_loop_norm(const lti::StateSpace& G, const lti::StateSpace& K,
                            const std::vector<double>& omega) {
  const int n = G.num_states(), m = G.num_inputs(), p = G.num_outputs();
  // Plant with inputs [w1 (p), w2 (m), u (m)], outputs [y (p), u (m), y (p)]:
  // y = G (u + w2) + w1. Closing u = K y gives [y; u] = [I; K](I - G K)^-1 [I, G] [w1; w2].
  lti::StateSpace P{G.A, MatrixXd(n, p + 2 * m), MatrixXd(2 * p + m, n),
              MatrixXd::Zero(2 * p + m, p + 2 * m)};
  P.B << MatrixXd::Zero(n, p), G.B, G.B;
  P.C << G.C, MatrixXd::Zero(m, n), G.C;
  P.D.block(0, 0, p, p).setIdentity();
  P.D.block(0, p, p, m) = G.D;
  P.D.block(0, p + m, p, m) = G.D;
  P.D.block(p, p + m, m, m).setIdentity();
  P.D.block(p + m, 0, p, p).setIdentity();
  P.D.block(p + m, p, p, m) = G.D;
  P.D.block(p + m, p + m, p, m) = G.D;
  const lti::StateSpace cl = lti::lower_lft(P, K, p, m);
  if (!is_stable(cl))
    throw std::runtime_error("the loop-shaping controller does not stabilise the shaped plant");
  return peak_gain(cl, omega).value;
}

LoopShaping ncf_loop_shaping(const lti::StateSpace& Gs, double factor) {
  Gs.check();
  if (!(factor >= 1.0)) throw std::invalid_argument("loop shaping: the gamma factor must be >= 1");
  const int n = Gs.num_states(), m = Gs.num_inputs(), p = Gs.num_outputs();
  if (n == 0) throw std::invalid_argument("loop shaping: the shaped plant has no states");
  LoopShaping r;
  // Normalised coprime factorisation Riccati equations (McFarlane & Glover 1992, eqs. for
  // D != 0): S = I + D^T D, R = I + D D^T, Ar = A - B S^-1 D^T C.
  const MatrixXd S = MatrixXd::Identity(m, m) + Gs.D.transpose() * Gs.D;
  const MatrixXd R = MatrixXd::Identity(p, p) + Gs.D * Gs.D.transpose();
  const MatrixXd Sinv = S.inverse(), Rinv = R.inverse();
  const MatrixXd Ar = Gs.A - Gs.B * Sinv * Gs.D.transpose() * Gs.C;
  const MatrixXd Gx = Gs.B * Sinv * Gs.B.transpose(), Qx = Gs.C.transpose() * Rinv * Gs.C;
  r.X = solve_care(Ar, Gx, Qx);
  r.Z = solve_care(Ar.transpose(), Qx, Gx);
  r.residual_X = care_residual(Ar, Gx, Qx, r.X);
  r.residual_Z = care_residual(Ar.transpose(), Qx, Gx, r.Z);
  const Eigen::VectorXcd lam = Eigen::EigenSolver<MatrixXd>(r.X * r.Z, false).eigenvalues();
  double lmax = 0.0;
  for (auto l : lam) lmax = std::max(lmax, l.real());
  r.gamma_min = std::sqrt(1.0 + lmax);
  r.gamma = factor * r.gamma_min;

  MatrixXd a = Gs.A, b = Gs.B, c = Gs.C, d = Gs.D;
  MatrixXd ak(n, n), bk(n, std::max(1, p)), ck(std::max(1, m), n),
      dk(std::max(1, m), std::max(1, p));
  int nk = 0, info = 0;
  double rcond[2] = {0, 0};
  std::vector<int> iwork(static_cast<std::size_t>(std::max({2 * n, n * n, m, p, 1})));
  std::vector<int> bwork(static_cast<std::size_t>(2 * n));
  const int ldwork = 10 * n * n + m * m + p * p + 2 * m * n + 2 * n * p + 4 * n + 5 +
                     std::max(1, 4 * n * n + 8 * n) + 16 * (n + m + p) * (n + m + p);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  const int lda = ld(n), ldc = ld(p), ldck = ld(m);
  sb10id_(&n, &m, &p, a.data(), &lda, b.data(), &lda, c.data(), &ldc, d.data(), &ldc, &factor, &nk,
          ak.data(), &lda, bk.data(), &lda, ck.data(), &ldck, dk.data(), &ldck, rcond, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &info);
  if (info != 0) {
    static const char* reasons[] = {"",
                                    "the X Riccati equation failed",
                                    "the Z Riccati equation failed",
                                    "an eigenvalue or singular value iteration failed",
                                    "I - D Dk is singular",
                                    "I - Dk D is singular",
                                    "the closed loop is unstable"};
    throw std::runtime_error(
        std::string("loop shaping (SLICOT SB10ID): ") +
        (info > 0 && info <= 6 ? reasons[info] : "illegal argument " + std::to_string(-info)));
  }
  r.controller = {ak.topLeftCorner(nk, nk), bk.topLeftCorner(nk, p), ck.topLeftCorner(m, nk),
                  dk.topLeftCorner(m, p)};

  // Achieved margin on a grid that covers the closed-loop dynamics.
  double wmax = 1.0;
  for (auto z : poles(Gs)) wmax = std::max(wmax, std::abs(z));
  for (auto z : poles(r.controller)) wmax = std::max(wmax, std::abs(z));
  std::vector<double> grid;
  const int points = 2000;
  const double lo = std::log10(1e-4 * wmax) - 2, hi = std::log10(wmax) + 3;
  for (int i = 0; i < points; ++i)
    grid.push_back(std::pow(10.0, lo + (hi - lo) * i / (points - 1)));
  grid.push_back(0.0);
  r.achieved_margin = 1.0 / ncf_closed_loop_norm(Gs, r.controller, grid);
  return r;
}

namespace {

thread_local double g_infinite_threshold = 0.0;

int select_finite(const double* alphar, const double* alphai, const double* beta) {
  return std::abs(*beta) > g_infinite_threshold * std::hypot(*alphar, *alphai) ? 1 : 0;
}

}  // namespace

lti::StateSpace right_ratio(const lti::StateSpace& T, const std::vector<int>& m_rows,
                      const std::vector<int>& n_rows) {
  T.check();
  const int n = T.num_states(), r = static_cast<int>(m_rows.size()), q = static_cast<int>(n_rows.size());
  if (r != T.num_inputs())
    throw std::runtime_error("the " + std::to_string(r) +
                             " M rows do not make a square block for the " +
                             std::to_string(T.num_inputs()) + " inputs");
  const lti::StateSpace M = lti::subsystem(T, m_rows, [&] {
    std::vector<int> all(static_cast<std::size_t>(T.num_inputs()));
    for (int j = 0; j < T.num_inputs(); ++j) all[static_cast<std::size_t>(j)] = j;
    return all;
  }());
  std::vector<int> all_in(static_cast<std::size_t>(T.num_inputs()));
  for (int j = 0; j < T.num_inputs(); ++j) all_in[static_cast<std::size_t>(j)] = j;
  const lti::StateSpace N = lti::subsystem(T, n_rows, all_in);
  // Inverse of M as a descriptor system in z = [x; w], input v = y_M, output y_N:
  //   [sI - A, -B; -C_M, -D_M] z = [0; -v],  y_N = [C_N, D_N] z.
  const int k = n + r;
  MatrixXd Ad(k, k), E = MatrixXd::Zero(k, k), Bd = MatrixXd::Zero(k, r), Cd(q, k);
  Ad << T.A, T.B, M.C, M.D;
  E.topLeftCorner(n, n).setIdentity();
  Bd.bottomRows(r) = -MatrixXd::Identity(r, r);
  Cd << N.C, N.D;
  // Scale the pencil so that A and E have comparable norms.
  const double scale = std::max(1.0, Ad.lpNorm<Eigen::Infinity>());
  MatrixXd S = Ad / scale, Tm = E;  // s E - Ad = scale (s' E - S) with s' = s / scale
  g_infinite_threshold = 1e3 * std::numeric_limits<double>::epsilon() * std::max(1.0, S.norm());
  int sdim = 0, info = 0;
  VectorXd ar(k), ai(k), be(k);
  MatrixXd Ql(k, k), Zr(k, k);
  const int lwork = 8 * k + 16 + 4 * k * k;
  std::vector<double> work(static_cast<std::size_t>(lwork));
  std::vector<int> bwork(static_cast<std::size_t>(k));
  dgges_("V", "V", "S", &select_finite, &k, S.data(), &k, Tm.data(), &k, &sdim, ar.data(),
         ai.data(), be.data(), Ql.data(), &k, Zr.data(), &k, work.data(), &lwork, bwork.data(),
         &info, 1, 1, 1);
  if (info != 0)
    throw std::runtime_error("QZ decomposition (LAPACK DGGES) failed, info " +
                             std::to_string(info));
  const int nf = sdim, ni = k - nf;
  if (ni < r)
    throw std::runtime_error(
        "the measurement block M is singular (fewer infinite eigenvalues than inputs)");
  // Q^T (s' E - S) Z = s' Tm - S, upper (quasi-)triangular. Decouple with
  // [I Lx; 0 I] (s'Tm - S) [I Rx; 0 I]: S11 Rx - (-Lx) S22 = -S12, T11 Rx - (-Lx) T22 = -T12.
  MatrixXd Rx = -S.topRightCorner(nf, ni), Lm = -Tm.topRightCorner(nf, ni);
  if (nf > 0) {
    const MatrixXd S11 = S.topLeftCorner(nf, nf), S22 = S.bottomRightCorner(ni, ni);
    const MatrixXd T11 = Tm.topLeftCorner(nf, nf), T22 = Tm.bottomRightCorner(ni, ni);
    int ijob = 0, liwork_info = 0;
    double sc = 1.0, dif = 0.0;
    const int lw = std::max(1, 2 * nf * ni);
    std::vector<double> w(static_cast<std::size_t>(lw));
    std::vector<int> iw(static_cast<std::size_t>(nf + ni + 6));
    dtgsyl_("N", &ijob, &nf, &ni, S11.data(), &nf, S22.data(), &ni, Rx.data(), &nf, T11.data(), &nf,
            T22.data(), &ni, Lm.data(), &nf, &sc, &dif, w.data(), &lw, iw.data(), &liwork_info, 1);
    if (liwork_info != 0)
      throw std::runtime_error("generalised Sylvester equation (LAPACK DTGSYL) failed, info " +
                               std::to_string(liwork_info));
    Rx /= sc;
    Lm /= sc;
  }
  const MatrixXd Lx = -Lm;
  MatrixXd Bt = Ql.transpose() * Bd, Ct = Cd * Zr;
  const MatrixXd B1 = Bt.topRows(nf) + Lx * Bt.bottomRows(ni), B2 = Bt.bottomRows(ni);
  const MatrixXd C1 = Ct.leftCols(nf), C2 = Ct.leftCols(nf) * Rx + Ct.rightCols(ni);
  // Transfer function: (sE - Ad)^-1 = (1/scale) (s' Tm - S)^-1 in the rotated coordinates.
  // Finite part: C1 (s' T11 - S11)^-1 B1 / scale = C1 (s I - scale T11^-1 S11)^-1 T11^-1 B1.
  lti::StateSpace L;
  const MatrixXd T11 = Tm.topLeftCorner(nf, nf), S11 = S.topLeftCorner(nf, nf);
  const MatrixXd T11inv = T11.inverse();
  L.A = scale * T11inv * S11;
  L.B = T11inv * B1;
  L.C = C1;
  // Infinite part: (s' T22 - S22)^-1 = -sum_j s'^j (S22^-1 T22)^j S22^-1.
  const MatrixXd S22 = S.bottomRightCorner(ni, ni), T22 = Tm.bottomRightCorner(ni, ni);
  Eigen::FullPivLU<MatrixXd> lu(S22);
  if (!lu.isInvertible())
    throw std::runtime_error("the measurement block M is singular (singular pencil)");
  const MatrixXd Nil = lu.solve(T22);
  MatrixXd term = lu.solve(B2);
  L.D = -C2 * term / scale;
  const double dnorm = std::max(L.D.norm(), L.C.norm() * L.B.norm() / std::max(1e-12, L.A.norm()));
  for (int j = 1; j < ni; ++j) {
    term = Nil * term;
    // Coefficient of s^j in rad/s units: -C2 Nil^j S22^-1 B2 / scale^(j+1).
    const double c = (C2 * term).norm() / std::pow(scale, j + 1);
    if (c * std::pow(1e3, j) > 1e-6 * std::max(dnorm, 1e-300))
      throw std::runtime_error(
          "N M^-1 is improper (a term in s^" + std::to_string(j) +
          "): choose measurements for M of the same relative degree as N or lower");
  }
  return L;
}

Structure controller_structure(const lti::StateSpace& T31, const std::vector<int>& m_rows, int order) {
  T31.check();
  const int p3 = T31.num_outputs(), r3 = T31.num_inputs();
  if (static_cast<int>(m_rows.size()) != r3)
    throw std::runtime_error("need " + std::to_string(r3) +
                             " measurements for the M block (one per road input), got " +
                             std::to_string(m_rows.size()));
  if (p3 <= r3)
    throw std::runtime_error("U2 needs more measurements (" + std::to_string(p3) +
                             ") than road inputs (" + std::to_string(r3) + ")");
  std::vector<int> n_rows;
  for (int i = 0; i < p3; ++i)
    if (std::find(m_rows.begin(), m_rows.end(), i) == m_rows.end()) n_rows.push_back(i);
  Structure s;
  // Step 2 of analysis.md §5.2 with F = s^k I: road inputs at rest produce no acceleration and
  // no steady deflection, so T31 = s^k T^ exactly. If T(0) = D - C A^-1 B = 0 then
  // T(s) = s C (sI - A)^-1 A^-1 B; repeat while it holds. N M^-1 = N^ M^^-1, and the zeros at
  // the origin no longer have to cancel numerically against poles of M^-1.
  lti::StateSpace Tmin = minimal_realisation(T31);
  while (Tmin.num_states() > 0) {
    Eigen::FullPivLU<MatrixXd> lu(Tmin.A);
    if (!lu.isInvertible()) break;
    const MatrixXd AinvB = lu.solve(Tmin.B);
    const double t0 = (Tmin.D - Tmin.C * AinvB).norm();
    if (t0 > 1e-8 * (Tmin.D.norm() + Tmin.C.norm() * AinvB.norm())) break;
    Tmin = minimal_realisation(
        lti::StateSpace{Tmin.A, AinvB, Tmin.C, MatrixXd::Zero(Tmin.num_outputs(), Tmin.num_inputs())});
    ++s.zeros_at_origin;
  }
  // The double zeros of T31 at s = 0 (analysis.md §5.2 step 2) reappear as poles of M^-1 that
  // cancel against the zeros of N only to about sqrt(eps) (a multiple root), so the rank
  // decisions of this minimal realisation use a relative tolerance of 1e-9 rather than
  // SLICOT's n^2 eps default.
  s.L = minimal_realisation(right_ratio(Tmin, m_rows, n_rows), 1e-9);
  const int nl = s.L.num_states(), q = p3 - r3;
  lti::StateSpace U;
  s.coprime_identity = is_stable(s.L, 1e-9 * std::max(1.0, s.L.A.norm()));
  MatrixXd Bm, Bn, Dm, Dn, Cu, Au;
  if (s.coprime_identity) {
    // L stable: M~ = I, N~ = L, U2 = [-L, I] (analysis.md §5.2 step 5 with a trivial factor).
    Au = s.L.A;
    Bm = -s.L.B;
    Bn = MatrixXd::Zero(nl, q);
    Cu = s.L.C;
    Dm = -s.L.D;
    Dn = MatrixXd::Identity(q, q);
  } else {
    // Normalised left coprime factorisation (Zhou, Doyle & Glover §13.4):
    // R~ = I + D D^T, Z from (A - B D^T R~^-1 C) Z + Z (.)^T - Z C^T R~^-1 C Z + B (I + D^T D)^-1
    // B^T = 0, H = -(B D^T + Z C^T) R~^-1, M~ = R~^-1/2 (A + H C, H, C, I), N~ = R~^-1/2 (A + H C,
    // B + H D, C, D).
    const lti::StateSpace& L = s.L;
    const MatrixXd Rt = MatrixXd::Identity(q, q) + L.D * L.D.transpose();
    const MatrixXd St = MatrixXd::Identity(r3, r3) + L.D.transpose() * L.D;
    const MatrixXd Rinv = Rt.inverse();
    const MatrixXd Ar = L.A - L.B * L.D.transpose() * Rinv * L.C;
    const MatrixXd Z = solve_care(Ar.transpose(), L.C.transpose() * Rinv * L.C,
                                  L.B * St.inverse() * L.B.transpose());
    const MatrixXd H = -(L.B * L.D.transpose() + Z * L.C.transpose()) * Rinv;
    const Eigen::LLT<MatrixXd> llt(Rt);
    const MatrixXd Rhalf_inv =
        MatrixXd(llt.matrixL()).inverse();  // R~ = Lc Lc^T; Lc^-1 M~ is normalised too
    Au = L.A + H * L.C;
    Bm = -(L.B + H * L.D);
    Bn = H;
    Cu = Rhalf_inv * L.C;
    Dm = -Rhalf_inv * L.D;
    Dn = Rhalf_inv;
  }
  U.A = Au;
  U.B = MatrixXd(nl, p3);
  U.C = Cu;
  U.D = MatrixXd(q, p3);
  for (int j = 0; j < r3; ++j) {
    U.B.col(m_rows[static_cast<std::size_t>(j)]) = Bm.col(j);
    U.D.col(m_rows[static_cast<std::size_t>(j)]) = Dm.col(j);
  }
  for (int j = 0; j < q; ++j) {
    U.B.col(n_rows[static_cast<std::size_t>(j)]) = Bn.col(j);
    U.D.col(n_rows[static_cast<std::size_t>(j)]) = Dn.col(j);
  }
  if (order >= 0 && order < U.num_states()) {
    BalancedTruncation bt = balanced_truncation(U, order);
    s.U2 = bt.system;
    s.hankel_singular_values = bt.hankel_singular_values;
    s.reduction_bound = bt.error_bound;
  } else {
    BalancedTruncation bt = balanced_truncation(U, -1);
    s.U2 = bt.system;
    s.hankel_singular_values = bt.hankel_singular_values;
    s.reduction_bound = bt.error_bound;
  }
  return s;
}

}  // namespace vsim::analysis
