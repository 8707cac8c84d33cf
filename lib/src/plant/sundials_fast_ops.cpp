#include "sundials_fast_ops.hpp"

#include <cmath>
#include <utility>

namespace ilc {
namespace {

// Each vector operation is defined in the SUNDIALS manual (section "Description of the NVECTOR
// operations"); the special cases of linear_sum and scale, and the order of the reductions,
// follow the serial implementation of SUNDIALS 6.4, so that rounding is the same.

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline realtype* dat(N_Vector v) { return NV_DATA_S(v); }

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = dat(x);
  const realtype* yd = dat(y);
  realtype* zd = dat(z);
  auto axpy = [n](realtype c, const realtype* u, realtype* w) {  // w <- c u + w
    if (c == 1.0)
      for (sunindextype i = 0; i < n; ++i) w[i] += u[i];
    else if (c == -1.0)
      for (sunindextype i = 0; i < n; ++i) w[i] -= u[i];
    else
      for (sunindextype i = 0; i < n; ++i) w[i] += c * u[i];
  };
  if (b == 1.0 && z == y) return axpy(a, xd, zd);
  if (a == 1.0 && z == x) return axpy(b, yd, zd);
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {  // the positive one minus the other
    const realtype* p = a == 1.0 ? xd : yd;
    const realtype* m = a == 1.0 ? yd : xd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = p[i] - m[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // c u + w, w the one with coefficient 1
    const realtype c = a == 1.0 ? b : a;
    const realtype* u = a == 1.0 ? yd : xd;
    const realtype* w = a == 1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * u[i] + w[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // c u - w, w the one with coefficient -1
    const realtype c = a == -1.0 ? b : a;
    const realtype* u = a == -1.0 ? yd : xd;
    const realtype* w = a == -1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * u[i] - w[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(realtype c, N_Vector z) {
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = dat(x), *yd = dat(y);
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = dat(x), *yd = dat(y);
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  if (z == x) {
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void abs_(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inv(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_const(N_Vector x, realtype b, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] + b;
}

realtype dot(N_Vector x, N_Vector y) {
  const realtype *xd = dat(x), *yd = dat(y);
  realtype s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) s += xd[i] * yd[i];
  return s;
}

realtype max_norm(N_Vector x) {
  const realtype* xd = dat(x);
  realtype m = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

realtype wsqr_sum(N_Vector x, N_Vector w) {
  const realtype *xd = dat(x), *wd = dat(w);
  realtype s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    const realtype p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

realtype wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const realtype *xd = dat(x), *wd = dat(w), *md = dat(id);
  realtype s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i)
    if (md[i] > 0.0) {
      const realtype p = xd[i] * wd[i];
      s += p * p;
    }
  return s;
}

inline realtype rsqrt(realtype v) { return v <= 0.0 ? 0.0 : std::sqrt(v); }  // SUNRsqrt

realtype wrms_norm(N_Vector x, N_Vector w) { return rsqrt(wsqr_sum(x, w) / len(x)); }
realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return rsqrt(wsqr_sum_mask(x, w, id) / len(x));
}
realtype wl2_norm(N_Vector x, N_Vector w) { return rsqrt(wsqr_sum(x, w)); }

realtype min_(N_Vector x) {
  const realtype* xd = dat(x);
  realtype m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

realtype l1_norm(N_Vector x) {
  const realtype* xd = dat(x);
  realtype s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) s += std::fabs(xd[i]);
  return s;
}

void compare(realtype c, N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype inv_test(N_Vector x, N_Vector z) {
  const realtype* xd = dat(x);
  realtype* zd = dat(z);
  booleantype no_zero = SUNTRUE;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    if (xd[i] == 0.0)
      no_zero = SUNFALSE;
    else
      zd[i] = 1.0 / xd[i];
  }
  return no_zero;
}

booleantype constr_mask(N_Vector c, N_Vector x, N_Vector m) {
  const realtype *cd = dat(c), *xd = dat(x);
  realtype* md = dat(m);
  bool violated = false;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    const realtype p = xd[i] * cd[i];
    if ((std::fabs(cd[i]) > 1.5 && p <= 0.0) || (std::fabs(cd[i]) > 0.5 && p < 0.0)) {
      md[i] = 1.0;
      violated = true;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}

realtype min_quotient(N_Vector num, N_Vector den) {
  const realtype *nd = dat(num), *dd = dat(den);
  bool first = true;
  realtype m = SUN_BIG_REAL;
  for (sunindextype i = 0, n = len(num); i < n; ++i) {
    if (dd[i] == 0.0) continue;
    const realtype q = nd[i] / dd[i];
    if (first) {
      m = q;
      first = false;
    } else {
      m = m < q ? m : q;  // SUNMIN(m, q), ties and NaN included
    }
  }
  return m;
}

// The dense solver: LU with partial pivoting (the first row of largest |a_ik|), the multipliers
// stored below the diagonal, on the column array of a SUNDIALS dense matrix; the same steps and
// order as SUNDIALS's denseGETRF / denseGETRS.
inline SUNLinearSolverContent_Dense dense(SUNLinearSolver S) {
  return static_cast<SUNLinearSolverContent_Dense>(S->content);
}

int dense_setup(SUNLinearSolver S, SUNMatrix A) {
  if (!S || !A) return SUNLS_MEM_NULL;
  if (SUNMatGetID(A) != SUNMATRIX_DENSE) return dense(S)->last_flag = SUNLS_ILL_INPUT;
  realtype** a = SUNDenseMatrix_Cols(A);
  sunindextype* p = dense(S)->pivots;
  if (!a || !p) return dense(S)->last_flag = SUNLS_MEM_FAIL;
  const sunindextype m = SUNDenseMatrix_Rows(A), n = SUNDenseMatrix_Columns(A);
  for (sunindextype k = 0; k < n; ++k) {
    realtype* ck = a[k];
    sunindextype l = k;
    for (sunindextype i = k + 1; i < m; ++i)
      if (std::fabs(ck[i]) > std::fabs(ck[l])) l = i;
    p[k] = l;
    if (ck[l] == 0.0) {
      dense(S)->last_flag = k + 1;  // a zero pivot: CVODES retries with a new Jacobian
      return SUNLS_LUFACT_FAIL;
    }
    if (l != k)
      for (sunindextype j = 0; j < n; ++j) std::swap(a[j][l], a[j][k]);
    const realtype mult = 1.0 / ck[k];
    for (sunindextype i = k + 1; i < m; ++i) ck[i] *= mult;
    for (sunindextype j = k + 1; j < n; ++j) {
      realtype* cj = a[j];
      const realtype akj = cj[k];
      if (akj != 0.0)
        for (sunindextype i = k + 1; i < m; ++i) cj[i] -= akj * ck[i];
    }
  }
  dense(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

int dense_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype /*tol*/) {
  if (!S || !A || !x || !b) return SUNLS_MEM_NULL;
  N_VScale(1.0, b, x);
  realtype* v = N_VGetArrayPointer(x);
  realtype** a = SUNDenseMatrix_Cols(A);
  const sunindextype* p = dense(S)->pivots;
  if (!v || !a || !p) return dense(S)->last_flag = SUNLS_MEM_FAIL;
  const sunindextype n = SUNDenseMatrix_Rows(A);
  for (sunindextype k = 0; k < n; ++k)
    if (p[k] != k) std::swap(v[k], v[p[k]]);
  for (sunindextype k = 0; k + 1 < n; ++k)  // L y = b
    for (sunindextype i = k + 1; i < n; ++i) v[i] -= a[k][i] * v[k];
  for (sunindextype k = n - 1; k > 0; --k) {  // U x = y
    v[k] /= a[k][k];
    for (sunindextype i = 0; i < k; ++i) v[i] -= a[k][i] * v[k];
  }
  v[0] /= a[0][0];
  dense(S)->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver use_fast_dense_ops(SUNLinearSolver S) {
  // Only a SUNDIALS dense solver with the library's own operations: what these reproduce.
  if (!S || SUNLinSolGetID(S) != SUNLINEARSOLVER_DENSE || S->ops->setup != SUNLinSolSetup_Dense ||
      S->ops->solve != SUNLinSolSolve_Dense)
    return S;
  S->ops->setup = dense_setup;
  S->ops->solve = dense_solve;
  return S;
}

N_Vector use_fast_serial_ops(N_Vector v) {
  // Only a serial vector with the library's own operations: what these reproduce.
  if (!v || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL || v->ops->nvlinearsum != N_VLinearSum_Serial)
    return v;
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = abs_;
  o->nvinv = inv;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = min_;
  o->nvwl2norm = wl2_norm;
  o->nvl1norm = l1_norm;
  o->nvcompare = compare;
  o->nvinvtest = inv_test;
  o->nvconstrmask = constr_mask;
  o->nvminquotient = min_quotient;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = min_;
  o->nvl1normlocal = l1_norm;
  o->nvinvtestlocal = inv_test;
  o->nvconstrmasklocal = constr_mask;
  o->nvminquotientlocal = min_quotient;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvwsqrsummasklocal = wsqr_sum_mask;
  return v;
}

}  // namespace ilc
