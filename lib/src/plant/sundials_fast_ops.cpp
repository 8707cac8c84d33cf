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

template <int N, class F>
inline void each_fixed(F f) {
  for (int i = 0; i < N; ++i) f(i);
}

// f(0), ..., f(n-1), in this order. The vectors here are short (the arm's state and the four
// quadratures: 4 elements for the paper's arm), and for them a loop of unknown length costs more
// in set-up, alias checks and remainders than its arithmetic: up to 8 elements the length is a
// constant, the loop straight code.
template <class F>
inline void each(sunindextype n, F f) {
  switch (n) {
    case 1: return each_fixed<1>(f);
    case 2: return each_fixed<2>(f);
    case 3: return each_fixed<3>(f);
    case 4: return each_fixed<4>(f);
    case 5: return each_fixed<5>(f);
    case 6: return each_fixed<6>(f);
    case 7: return each_fixed<7>(f);
    case 8: return each_fixed<8>(f);
    default:
      for (sunindextype i = 0; i < n; ++i) f(i);
  }
}

// w <- c u + w: N_VLinearSum_Serial's axpy case (b == 1 and z == y, or a == 1 and z == x).
inline void axpy(sunindextype n, realtype c, const realtype* u, realtype* w) {
  if (c == 1.0)
    each(n, [=](sunindextype i) { w[i] += u[i]; });
  else if (c == -1.0)
    each(n, [=](sunindextype i) { w[i] -= u[i]; });
  else
    each(n, [=](sunindextype i) { w[i] += c * u[i]; });
}

// N_VLinearSum_Serial's cases after the two in-place ones, in its order.
void linear_sum_rest(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = dat(x);
  const realtype* yd = dat(y);
  realtype* zd = dat(z);
  const bool a1 = a == 1.0, b1 = b == 1.0;
  if (a1 && b1) return each(n, [=](sunindextype i) { zd[i] = xd[i] + yd[i]; });
  const bool am1 = a == -1.0, bm1 = b == -1.0;
  if ((a1 && bm1) || (am1 && b1)) {  // the positive one minus the other
    const realtype* p = a1 ? xd : yd;
    const realtype* m = a1 ? yd : xd;
    return each(n, [=](sunindextype i) { zd[i] = p[i] - m[i]; });
  }
  if (a1 || b1) {  // c u + w, w the one with coefficient 1
    const realtype c = a1 ? b : a;
    const realtype* u = a1 ? yd : xd;
    const realtype* w = a1 ? xd : yd;
    return each(n, [=](sunindextype i) { zd[i] = c * u[i] + w[i]; });
  }
  if (am1 || bm1) {  // c u - w, w the one with coefficient -1
    const realtype c = am1 ? b : a;
    const realtype* u = am1 ? yd : xd;
    const realtype* w = am1 ? xd : yd;
    return each(n, [=](sunindextype i) { zd[i] = c * u[i] - w[i]; });
  }
  if (a == b) return each(n, [=](sunindextype i) { zd[i] = a * (xd[i] + yd[i]); });
  if (a == -b) return each(n, [=](sunindextype i) { zd[i] = a * (xd[i] - yd[i]); });
  each(n, [=](sunindextype i) { zd[i] = a * xd[i] + b * yd[i]; });
}

// The library's first two cases, in place, are most of CVODES's calls (its predictor and
// corrector updates): tested on the vectors first, cheaper than the coefficients. With each(),
// 46 instructions per call from N_VLinearSum on the paper run, against 62 (callgrind).
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  if (z == y && b == 1.0) return axpy(len(x), a, dat(x), dat(z));
  if (z == x && a == 1.0) return axpy(len(x), b, dat(y), dat(z));
  linear_sum_rest(a, x, b, y, z);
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
  if (z == x)
    each(n, [=](sunindextype i) { zd[i] *= c; });
  else if (c == 1.0)
    each(n, [=](sunindextype i) { zd[i] = xd[i]; });
  else if (c == -1.0)
    each(n, [=](sunindextype i) { zd[i] = -xd[i]; });
  else
    each(n, [=](sunindextype i) { zd[i] = c * xd[i]; });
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

// The fused and vector-array operations. The serial vector's own (N_VEnableFusedOps_Serial) sum
// in another order, so they stay disabled; then sundials_nvector.c's generic fallbacks loop over
// the table's nvlinearsum, nvscale, ... These are those loops (SUNDIALS 6.4.1, the same order of
// vectors) calling the functions above directly: the same results, and the same under aliasing
// (z among X, Z[i] == Y[i], x among Z), with no -O0 dispatcher between. Each returns 0 as the
// fallbacks do.

// Fallback: nvscale(c[0], X[0], z), then nvlinearsum(c[i], X[i], 1, z, z) for i >= 1, whose
// first case (b == 1, z == y) is axpy.
int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  scale(c[0], X[0], z);
  realtype* zd = dat(z);
  for (int i = 1; i < nvec; ++i) axpy(len(X[i]), c[i], dat(X[i]), zd);
  return 0;
}

// Fallback: nvlinearsum(a[i], x, 1, Y[i], Z[i]) for each i; Z[i] may be x or Y[i].
int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) linear_sum(a[i], x, 1.0, Y[i], Z[i]);
  return 0;
}

// Fallback: dotprods[i] = nvdotprod(x, Y[i]) (CVODES's fixed-point and Krylov modules).
int dot_prod_multi(int nvec, N_Vector x, N_Vector* Y, realtype* dotprods) {
  for (int i = 0; i < nvec; ++i) dotprods[i] = dot(x, Y[i]);
  return 0;
}

int linear_sum_vector_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y,
                            N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) linear_sum(a, X[i], b, Y[i], Z[i]);
  return 0;
}

int scale_vector_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}

int const_vector_array(int nvec, realtype c, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
  return 0;
}

int wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, realtype* nrm) {
  for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm(X[i], W[i]);
  return 0;
}

// Fallback (with or without nvscaleaddmulti in the table): for each i, for each j,
// nvlinearsum(a[j], X[i], 1, Y[j][i], Z[j][i]).
int scale_add_multi_vector_array(int nvec, int nsum, realtype* a, N_Vector* X, N_Vector** Y,
                                 N_Vector** Z) {
  for (int i = 0; i < nvec; ++i)
    for (int j = 0; j < nsum; ++j) linear_sum(a[j], X[i], 1.0, Y[j][i], Z[j][i]);
  return 0;
}

// Fallback (with or without nvlinearcombination): for each i, the linear combination of
// X[0][i], ..., X[nsum-1][i] into Z[i], as linear_combination.
int linear_combination_vector_array(int nvec, int nsum, realtype* c, N_Vector** X, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) {
    scale(c[0], X[0][i], Z[i]);
    realtype* zd = dat(Z[i]);
    for (int j = 1; j < nsum; ++j) axpy(len(X[j][i]), c[j], dat(X[j][i]), zd);
  }
  return 0;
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
  // What these reproduce is the generic fallbacks: only with none of the serial vector's own
  // fused kernels enabled (the default; the vector-array fallbacks call nvlinearcombination and
  // nvscaleaddmulti when present). The mask norm's vector array keeps its fallback: CVODES does
  // not call it.
  if (!o->nvlinearcombination && !o->nvscaleaddmulti && !o->nvdotprodmulti &&
      !o->nvlinearsumvectorarray && !o->nvscalevectorarray && !o->nvconstvectorarray &&
      !o->nvwrmsnormvectorarray && !o->nvwrmsnormmaskvectorarray &&
      !o->nvscaleaddmultivectorarray && !o->nvlinearcombinationvectorarray) {
    o->nvlinearcombination = linear_combination;
    o->nvscaleaddmulti = scale_add_multi;
    o->nvdotprodmulti = dot_prod_multi;
    o->nvlinearsumvectorarray = linear_sum_vector_array;
    o->nvscalevectorarray = scale_vector_array;
    o->nvconstvectorarray = const_vector_array;
    o->nvwrmsnormvectorarray = wrms_norm_vector_array;
    o->nvscaleaddmultivectorarray = scale_add_multi_vector_array;
    o->nvlinearcombinationvectorarray = linear_combination_vector_array;
  }
  return v;
}

}  // namespace ilc
