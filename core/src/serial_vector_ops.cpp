#include "serial_vector_ops.hpp"

#include <algorithm>
#include <cmath>

namespace vsim::core::detail {

namespace {

using Index = sunindextype;

double* data(N_Vector v) {
  return NV_DATA_S(v);
}
Index length(N_Vector v) {
  return NV_LENGTH_S(v);
}

// ---- z = a x + b y. The serial module picks one of these kernels by the values of a and b and
// by which vector z is; each kernel rounds differently (c (x + y) is not c x + c y), so the
// choice below follows the module's order of tests exactly.

enum class Kernel {
  AxpyIntoY,  // y += a x
  AxpyIntoX,  // x += b y
  Sum,        // z = x + y
  DiffXY,     // z = x - y
  DiffYX,     // z = y - x
  Lin1B,      // z = b y + x
  Lin1A,      // z = a x + y
  Lin2B,      // z = b y - x
  Lin2A,      // z = a x - y
  ScaleSum,   // z = a (x + y)
  ScaleDiff,  // z = a (x - y)
  General,    // z = a x + b y
};

Kernel choose(double a, double b, bool z_is_y, bool z_is_x) {
  if (b == 1.0 && z_is_y) return Kernel::AxpyIntoY;
  if (a == 1.0 && z_is_x) return Kernel::AxpyIntoX;
  if (a == 1.0 && b == 1.0) return Kernel::Sum;
  if (a == 1.0 && b == -1.0) return Kernel::DiffXY;
  if (a == -1.0 && b == 1.0) return Kernel::DiffYX;
  if (a == 1.0) return Kernel::Lin1B;
  if (b == 1.0) return Kernel::Lin1A;
  if (a == -1.0) return Kernel::Lin2B;
  if (b == -1.0) return Kernel::Lin2A;
  if (a == b) return Kernel::ScaleSum;
  if (a == -b) return Kernel::ScaleDiff;
  return Kernel::General;
}

// v += c u, with the module's separate loops for c = 1 and c = -1 (the same values: u + v and
// v - u are what v + 1 u and v + (-1) u round to).
void axpy(Index n, double c, const double* u, double* v) {
  if (c == 1.0) {
    for (Index i = 0; i < n; ++i) v[i] += u[i];
  } else if (c == -1.0) {
    for (Index i = 0; i < n; ++i) v[i] -= u[i];
  } else {
    for (Index i = 0; i < n; ++i) v[i] += c * u[i];
  }
}

void apply(Kernel k, Index n, double a, const double* x, double b, const double* y, double* z) {
  switch (k) {
    case Kernel::AxpyIntoY:
      axpy(n, a, x, z);
      return;
    case Kernel::AxpyIntoX:
      axpy(n, b, y, z);
      return;
    case Kernel::Sum:
      for (Index i = 0; i < n; ++i) z[i] = x[i] + y[i];
      return;
    case Kernel::DiffXY:
      for (Index i = 0; i < n; ++i) z[i] = x[i] - y[i];
      return;
    case Kernel::DiffYX:
      for (Index i = 0; i < n; ++i) z[i] = y[i] - x[i];
      return;
    case Kernel::Lin1B:
      for (Index i = 0; i < n; ++i) z[i] = b * y[i] + x[i];
      return;
    case Kernel::Lin1A:
      for (Index i = 0; i < n; ++i) z[i] = a * x[i] + y[i];
      return;
    case Kernel::Lin2B:
      for (Index i = 0; i < n; ++i) z[i] = b * y[i] - x[i];
      return;
    case Kernel::Lin2A:
      for (Index i = 0; i < n; ++i) z[i] = a * x[i] - y[i];
      return;
    case Kernel::ScaleSum:
      for (Index i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
      return;
    case Kernel::ScaleDiff:
      for (Index i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
      return;
    case Kernel::General:
      for (Index i = 0; i < n; ++i) z[i] = a * x[i] + b * y[i];
      return;
  }
}

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  apply(choose(a, b, z == y, z == x), length(x), a, data(x), b, data(y), data(z));
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const Index n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  if (z == x) {
    for (Index i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void constant(realtype c, N_Vector z) {
  double* zd = data(z);
  for (Index i = 0, n = length(z); i < n; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, realtype b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}

realtype dot(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  double s = 0.0;
  for (Index i = 0, n = length(x); i < n; ++i) s += xd[i] * yd[i];
  return s;
}

realtype max_norm(N_Vector x) {
  const double* xd = data(x);
  double m = 0.0;
  for (Index i = 0, n = length(x); i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

realtype minimum(N_Vector x) {
  const double* xd = data(x);
  double m = xd[0];
  for (Index i = 1, n = length(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

// Sums of squares in index order (a reduction: the order is part of the result).
realtype weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  double s = 0.0;
  for (Index i = 0, n = length(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

realtype weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *idd = data(id);
  double s = 0.0;
  for (Index i = 0, n = length(x); i < n; ++i) {
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      s += p * p;
    }
  }
  return s;
}

realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x)));
}

realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_mask(x, w, id) / static_cast<double>(length(x)));
}

// ---- Fused and vector-array operations.

int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  if (nvec == 2) {
    linear_sum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  const Index n = length(z);
  double* zd = data(z);
  if (X[0] == z) {
    if (c[0] != 1.0)
      for (Index j = 0; j < n; ++j) zd[j] *= c[0];
  } else {
    const double* x0 = data(X[0]);
    for (Index j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  }
  for (int i = 1; i < nvec; ++i) {
    const double* xd = data(X[i]);
    const double ci = c[i];
    for (Index j = 0; j < n; ++j) zd[j] += ci * xd[j];
  }
  return 0;
}

int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    linear_sum(a[0], x, 1.0, Y[0], Z[0]);
    return 0;
  }
  const Index n = length(x);
  const double* xd = data(x);
  for (int i = 0; i < nvec; ++i) {
    const double* yd = data(Y[i]);
    double* zd = data(Z[i]);
    const double ai = a[i];
    if (Y == Z) {
      for (Index j = 0; j < n; ++j) zd[j] += ai * xd[j];
    } else {
      for (Index j = 0; j < n; ++j) zd[j] = ai * xd[j] + yd[j];
    }
  }
  return 0;
}

int linear_sum_vector_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y,
                            N_Vector* Z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    linear_sum(a, X[0], b, Y[0], Z[0]);
    return 0;
  }
  // The same choice as for one vector, made on the arrays.
  const Kernel k = choose(a, b, Z == Y, Z == X);
  const Index n = length(Z[0]);
  for (int i = 0; i < nvec; ++i) apply(k, n, a, data(X[i]), b, data(Y[i]), data(Z[i]));
  return 0;
}

int scale_vector_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    scale(c[0], X[0], Z[0]);
    return 0;
  }
  const Index n = length(Z[0]);
  for (int i = 0; i < nvec; ++i) {
    const double* xd = data(X[i]);
    double* zd = data(Z[i]);
    const double ci = c[i];
    if (X == Z) {
      for (Index j = 0; j < n; ++j) zd[j] *= ci;
    } else {
      for (Index j = 0; j < n; ++j) zd[j] = ci * xd[j];
    }
  }
  return 0;
}

int const_vector_array(int nvec, realtype c, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
  return 0;
}

int wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, realtype* norms) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) norms[i] = wrms_norm(X[i], W[i]);
  return 0;
}

int wrms_norm_mask_vector_array(int nvec, N_Vector* X, N_Vector* W, N_Vector id, realtype* norms) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) norms[i] = wrms_norm_mask(X[i], W[i], id);
  return 0;
}

int zero_dense(SUNMatrix A) {
  std::fill_n(SM_DATA_D(A), SM_LDATA_D(A), 0.0);
  return 0;
}

}  // namespace

void use_compiled_matrix_zero(SUNMatrix A) {
  A->ops->zero = zero_dense;
}

void use_compiled_vector_ops(N_Vector v) {
  N_VEnableFusedOps_Serial(v, SUNTRUE);
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot;
  ops->nvmaxnorm = max_norm;
  ops->nvmin = minimum;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvdotprodlocal = dot;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_mask;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvlinearsumvectorarray = linear_sum_vector_array;
  ops->nvscalevectorarray = scale_vector_array;
  ops->nvconstvectorarray = const_vector_array;
  ops->nvwrmsnormvectorarray = wrms_norm_vector_array;
  ops->nvwrmsnormmaskvectorarray = wrms_norm_mask_vector_array;
}

}  // namespace vsim::core::detail
