#include "eigen_linear_solver.hpp"

#include <cmath>
#include <new>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <Eigen/LU>

namespace vsim::core::detail {
namespace {

/// First zero pivot of an LU factor (1-based), 0 if none.
sunindextype zero_pivot(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  const auto& LU = lu.matrixLU();
  for (Eigen::Index i = 0; i < LU.rows(); ++i)
    if (!(LU(i, i) != 0.0)) return static_cast<sunindextype>(i + 1);
  return 0;
}

struct Content {
  explicit Content(long n) : lu(static_cast<Eigen::Index>(n)) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  sunindextype last_flag = 0;
};

Content* content(SUNLinearSolver S) {
  return static_cast<Content*>(S->content);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID get_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}
int initialize(SUNLinearSolver S) {
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Content* c = content(S);
  const auto n = static_cast<Eigen::Index>(SM_ROWS_D(A));
  c->lu.compute(Eigen::Map<const Eigen::MatrixXd>(SM_DATA_D(A), n, n));
  // A zero pivot (an exactly singular Newton matrix): IDA cuts the step and tries again.
  c->last_flag = zero_pivot(c->lu);
  return c->last_flag ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype) {
  const auto n = static_cast<Eigen::Index>(SM_ROWS_D(A));
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), n);
  const Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), n);
  xv = content(S)->lu.solve(bv);  // permutation, then two in-place triangular solves
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) {
  return content(S)->last_flag;
}

int space(SUNLinearSolver S, long* lrw, long* liw) {
  const long n = static_cast<long>(content(S)->lu.rows());
  *lrw = n * n;
  *liw = n;
  return SUNLS_SUCCESS;
}

template <class C>
int free_solver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<C*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

/// A custom direct solver with content `c` (owned; nullptr when out of memory) and its ops.
template <class C>
SUNLinearSolver new_solver(
    SUNContext ctx, C* c, int (*init)(SUNLinearSolver), int (*setup_fn)(SUNLinearSolver, SUNMatrix),
    int (*solve_fn)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, realtype),
    sunindextype (*flag_fn)(SUNLinearSolver), int (*space_fn)(SUNLinearSolver, long*, long*)) {
  if (!c) return nullptr;
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) {
    delete c;
    return nullptr;
  }
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = init;
  S->ops->setup = setup_fn;
  S->ops->solve = solve_fn;
  S->ops->lastflag = flag_fn;
  S->ops->space = space_fn;
  S->ops->free = free_solver<C>;
  S->content = c;
  return S;
}

// ---- The block solver.
//
// With the unknowns ordered [q, v, w, lambda, mu, lambda_A] (w: element and controller
// states), the analytic Newton matrix is
//   [c I  -I   0   0   P   0 ]   q rows:        c dq - dv + P dmu = rq          (P = G^T)
//   [Kq   Kv   Kw  Pl  0   Pa]   v rows
//   [Wq   Wv   Ww  0   0   0 ]   w rows
//   [G    0    0   0   0   0 ]   g rows:        G dq = rg
//   [0    G    0   0   0   0 ]   G v rows:      G dv = rgv
//   [0    A    0   0   0   0 ]   A v rows:      A dv = ra
// G times the q rows with the g and G v rows gives (G P) dmu = rgv - c rg + G rq; then
// dq = a + dv / c with a = (rq - P dmu) / c; the w rows give dw = w0 - W1 dv with
// W1 = Ww^-1 (Wq / c + Wv), w0 = Ww^-1 (rw - Wq a); and the v rows with the G v and A v rows
// leave the reduced system
//   [H  Pl  Pa] [dv      ]   [rv - Kq a - Kw w0]
//   [G  0   0 ] [dlambda ] = [rgv              ],   H = Kv + Kq / c - Kw W1.
//   [A  0   0 ] [dlambda_A]  [ra               ]
struct BlockContent {
  explicit BlockContent(const BlockLayout& l)
      : L(l),
        n(l.size()),
        nw(l.nx + l.nc),
        nr(l.nv + l.ng + l.na),
        dense(n),
        Jp(n, n),
        gp_lu(l.ng),
        w_lu(nw),
        r_lu(nr),
        GP(l.ng, l.ng),
        W1(nw, l.nv),
        W1t(nw, l.nv),
        R(nr, nr),
        bp(n),
        xp(n),
        t_mu(l.ng),
        a(l.nv),
        t_w(nw),
        w0(nw),
        rr(nr),
        sol(nr) {
    // perm[i]: the index in y of the i-th unknown in block order.
    const int nv = l.nv, ny = 2 * nv + l.nx + 2 * l.ng + l.na;
    for (int i = 0; i < 2 * nv + l.nx; ++i) perm.push_back(i);
    for (int i = 0; i < l.nc; ++i) perm.push_back(ny + i);
    for (int i = 2 * nv + l.nx; i < ny; ++i) perm.push_back(i);
  }
  BlockLayout L;
  Eigen::Index n, nw, nr;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense;  // the fallback
  bool use_dense = false;
  std::vector<int> perm;
  Eigen::MatrixXd Jp;  // the Newton matrix in block order
  Eigen::PartialPivLU<Eigen::MatrixXd> gp_lu, w_lu, r_lu;
  Eigen::MatrixXd GP, W1, W1t, R;
  Eigen::VectorXd bp, xp, t_mu, a, t_w, w0, rr, sol;
  double c = 0.0;
  sunindextype last_flag = 0;
  long dense_setups = 0, block_setups = 0;

  // Block offsets in the permuted order.
  Eigen::Index oq() const { return 0; }
  Eigen::Index ov() const { return L.nv; }
  Eigen::Index ow() const { return 2 * L.nv; }
  Eigen::Index ol() const { return 2 * L.nv + nw; }
  Eigen::Index om() const { return ol() + L.ng; }
  Eigen::Index oa() const { return om() + L.ng; }
};

BlockContent* block(SUNLinearSolver S) {
  return static_cast<BlockContent*>(S->content);
}

bool zero(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (m(i, j) != 0.0) return false;
  return true;
}

/// True when Jp has the structure above (exact zeros, exact identities, the same G twice).
bool has_block_structure(BlockContent& b) {
  const auto& J = b.Jp;
  const Eigen::Index nv = b.L.nv, ng = b.L.ng, na = b.L.na, nw = b.nw;
  const Eigen::Index oq = b.oq(), ov = b.ov(), ow = b.ow(), ol = b.ol(), om = b.om(), oa = b.oa();
  if (nv == 0) return false;
  b.c = J(0, 0);
  if (!(b.c > 0.0) || !std::isfinite(b.c)) return false;
  for (Eigen::Index j = 0; j < nv; ++j)
    for (Eigen::Index i = 0; i < nv; ++i) {
      if (J(oq + i, oq + j) != (i == j ? b.c : 0.0)) return false;
      if (J(oq + i, ov + j) != (i == j ? -1.0 : 0.0)) return false;
    }
  return zero(J.block(oq, ow, nv, nw)) && zero(J.block(oq, ol, nv, ng)) &&
         zero(J.block(oq, oa, nv, na)) && zero(J.block(ov, om, nv, ng)) &&
         zero(J.block(ow, ol, nw, 2 * ng + na)) &&
         zero(J.block(ol, ov, ng, nv + nw + 2 * ng + na)) && zero(J.block(om, oq, ng, nv)) &&
         zero(J.block(om, ow, ng, nw + 2 * ng + na)) &&
         J.block(om, ov, ng, nv) == J.block(ol, oq, ng, nv) && zero(J.block(oa, oq, na, nv)) &&
         zero(J.block(oa, ow, na, nw + 2 * ng + na));
}

int initialize_block(SUNLinearSolver S) {
  block(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

int block_setup(SUNLinearSolver S, SUNMatrix A) {
  BlockContent& b = *block(S);
  const Eigen::Map<const Eigen::MatrixXd> J(SM_DATA_D(A), b.n, b.n);
  for (Eigen::Index j = 0; j < b.n; ++j)
    for (Eigen::Index i = 0; i < b.n; ++i) b.Jp(i, j) = J(b.perm[i], b.perm[j]);
  b.use_dense = !has_block_structure(b);
  b.last_flag = 0;
  if (b.use_dense) {
    ++b.dense_setups;
    b.dense.compute(J);
    b.last_flag = zero_pivot(b.dense);
    return b.last_flag ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
  }
  ++b.block_setups;
  const auto& Jp = b.Jp;
  const Eigen::Index nv = b.L.nv, ng = b.L.ng, na = b.L.na, nw = b.nw;
  const double c = b.c;
  if (ng > 0) {
    b.GP.noalias() = Jp.block(b.ol(), b.oq(), ng, nv) * Jp.block(b.oq(), b.om(), nv, ng);
    b.gp_lu.compute(b.GP);
    if (zero_pivot(b.gp_lu)) {
      b.last_flag = 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  auto H = b.R.topLeftCorner(nv, nv);
  H = Jp.block(b.ov(), b.ov(), nv, nv) + Jp.block(b.ov(), b.oq(), nv, nv) / c;
  if (nw > 0) {
    b.w_lu.compute(Jp.block(b.ow(), b.ow(), nw, nw));
    if (const sunindextype z = zero_pivot(b.w_lu)) {
      b.last_flag = z;
      return SUNLS_LUFACT_FAIL;
    }
    b.W1t = Jp.block(b.ow(), b.oq(), nw, nv) / c + Jp.block(b.ow(), b.ov(), nw, nv);
    b.W1 = b.w_lu.solve(b.W1t);
    H.noalias() -= Jp.block(b.ov(), b.ow(), nv, nw) * b.W1;
  }
  b.R.block(0, nv, nv, ng) = Jp.block(b.ov(), b.ol(), nv, ng);
  b.R.block(0, nv + ng, nv, na) = Jp.block(b.ov(), b.oa(), nv, na);
  b.R.block(nv, 0, ng, nv) = Jp.block(b.om(), b.ov(), ng, nv);
  b.R.block(nv + ng, 0, na, nv) = Jp.block(b.oa(), b.ov(), na, nv);
  b.R.bottomRightCorner(ng + na, ng + na).setZero();
  b.r_lu.compute(b.R);
  if (const sunindextype z = zero_pivot(b.r_lu)) {
    b.last_flag = z;
    return SUNLS_LUFACT_FAIL;
  }
  return SUNLS_SUCCESS;
}

int block_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector bvec, realtype) {
  BlockContent& b = *block(S);
  const double* bb = N_VGetArrayPointer(bvec);
  double* xx = N_VGetArrayPointer(x);
  b.last_flag = 0;
  if (b.use_dense) {
    Eigen::Map<Eigen::VectorXd> xv(xx, b.n);
    xv = b.dense.solve(Eigen::Map<const Eigen::VectorXd>(bb, b.n));
    return SUNLS_SUCCESS;
  }
  for (Eigen::Index i = 0; i < b.n; ++i) b.bp[i] = bb[b.perm[i]];
  const auto& Jp = b.Jp;
  const Eigen::Index nv = b.L.nv, ng = b.L.ng, na = b.L.na, nw = b.nw;
  const double c = b.c;
  const auto rq = b.bp.segment(b.oq(), nv), rv = b.bp.segment(b.ov(), nv),
             rw = b.bp.segment(b.ow(), nw), rg = b.bp.segment(b.ol(), ng),
             rgv = b.bp.segment(b.om(), ng), ra = b.bp.segment(b.oa(), na);
  auto dq = b.xp.segment(b.oq(), nv), dv = b.xp.segment(b.ov(), nv), dw = b.xp.segment(b.ow(), nw),
       dl = b.xp.segment(b.ol(), ng), dmu = b.xp.segment(b.om(), ng),
       dla = b.xp.segment(b.oa(), na);
  b.a = rq;
  if (ng > 0) {
    b.t_mu = rgv - c * rg;
    b.t_mu.noalias() += Jp.block(b.ol(), b.oq(), ng, nv) * rq;
    dmu = b.gp_lu.solve(b.t_mu);
    b.a.noalias() -= Jp.block(b.oq(), b.om(), nv, ng) * dmu;
  }
  b.a /= c;
  auto rt = b.rr.head(nv);
  rt = rv;
  rt.noalias() -= Jp.block(b.ov(), b.oq(), nv, nv) * b.a;
  if (nw > 0) {
    b.t_w = rw;
    b.t_w.noalias() -= Jp.block(b.ow(), b.oq(), nw, nv) * b.a;
    b.w0 = b.w_lu.solve(b.t_w);
    rt.noalias() -= Jp.block(b.ov(), b.ow(), nv, nw) * b.w0;
  }
  b.rr.segment(nv, ng) = rgv;
  b.rr.segment(nv + ng, na) = ra;
  b.sol = b.r_lu.solve(b.rr);
  dv = b.sol.head(nv);
  dl = b.sol.segment(nv, ng);
  dla = b.sol.segment(nv + ng, na);
  dq = b.a + dv / c;
  if (nw > 0) {
    dw = b.w0;
    dw.noalias() -= b.W1 * dv;
  }
  for (Eigen::Index i = 0; i < b.n; ++i) xx[b.perm[i]] = b.xp[i];
  return SUNLS_SUCCESS;
}

sunindextype block_last_flag(SUNLinearSolver S) {
  return block(S)->last_flag;
}

int block_space(SUNLinearSolver S, long* lrw, long* liw) {
  const BlockContent& b = *block(S);
  *lrw = static_cast<long>(2 * b.n * b.n + b.nr * b.nr + b.nw * b.nw);
  *liw = static_cast<long>(2 * b.n);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_eigen_dense_solver(long n, SUNContext ctx) {
  return new_solver(ctx, new (std::nothrow) Content(n), initialize, setup, solve, last_flag, space);
}

SUNLinearSolver make_eigen_block_solver(const BlockLayout& layout, SUNContext ctx) {
  return new_solver(ctx, new (std::nothrow) BlockContent(layout), initialize_block, block_setup,
                    block_solve, block_last_flag, block_space);
}

std::pair<long, long> block_solver_setups(SUNLinearSolver S) {
  return {block(S)->block_setups, block(S)->dense_setups};
}

}  // namespace vsim::core::detail
