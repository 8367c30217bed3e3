#include "eigen_linear_solver.hpp"

#include <new>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <Eigen/LU>

namespace vsim::core::detail {
namespace {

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
  const auto& LU = c->lu.matrixLU();
  for (Eigen::Index i = 0; i < n; ++i)
    if (LU(i, i) == 0.0) {
      c->last_flag = i + 1;
      return SUNLS_LUFACT_FAIL;
    }
  c->last_flag = 0;
  return SUNLS_SUCCESS;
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

int free_solver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_eigen_dense_solver(long n, SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->space = space;
  S->ops->free = free_solver;
  S->content = new (std::nothrow) Content(n);
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  return S;
}

}  // namespace vsim::core::detail
