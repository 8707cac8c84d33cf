// The plant's compiled replacements for SUNDIALS's serial-vector and dense-solver operations
// (lib/src/plant/sundials_fast_ops.hpp) against the library's own, on the same inputs:
// bit-identical results (tolerance 0), since they promise the same special cases and the same
// order of operations. Every special case of N_VLinearSum and N_VScale is hit, with aliasing.
#define BOOST_TEST_MODULE test_sundials_fast_ops
#include <boost/test/unit_test.hpp>

#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sundials_fast_ops.hpp"

namespace {

struct Ctx {
  SUNContext c = nullptr;
  Ctx() { SUNContext_Create(nullptr, &c); }
  ~Ctx() { SUNContext_Free(&c); }
};

// A library vector and a fast one, holding the same values.
struct Pair {
  N_Vector lib, fast;
  Pair(sunindextype n, SUNContext c)
      : lib(N_VNew_Serial(n, c)), fast(ilc::use_fast_serial_ops(N_VNew_Serial(n, c))) {}
  ~Pair() {
    N_VDestroy(lib);
    N_VDestroy(fast);
  }
  void set(const std::vector<double>& v) {
    std::memcpy(N_VGetArrayPointer(lib), v.data(), v.size() * sizeof(double));
    std::memcpy(N_VGetArrayPointer(fast), v.data(), v.size() * sizeof(double));
  }
};

bool same(N_Vector a, N_Vector b) {  // bit for bit
  const sunindextype n = N_VGetLength(a);
  return n == N_VGetLength(b) &&
         std::memcmp(N_VGetArrayPointer(a), N_VGetArrayPointer(b), n * sizeof(double)) == 0;
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<double> random_values(std::mt19937_64& g, sunindextype n, bool zeros) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<double> v(static_cast<size_t>(n));
  for (double& x : v) x = zeros && g() % 4 == 0 ? 0.0 : u(g) * std::ldexp(1.0, static_cast<int>(g() % 20) - 10);
  return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(vector_operations_are_bit_identical) {
  Ctx ctx;
  std::mt19937_64 g(4242);
  const double coefs[] = {1.0, -1.0, 0.0, 0.37, -2.5};
  int checked = 0;
  for (sunindextype n : {1, 4, 7, 40}) {
    for (int trial = 0; trial < 20; ++trial) {
      Pair x(n, ctx.c), y(n, ctx.c), z(n, ctx.c), w(n, ctx.c);
      const auto X = random_values(g, n, trial % 2 == 1), Y = random_values(g, n, false),
                 Z = random_values(g, n, false), Wv = random_values(g, n, trial % 3 == 0);
      auto reset = [&] { x.set(X), y.set(Y), z.set(Z), w.set(Wv); };
      // N_VLinearSum: every (a, b) among the special values, into z, into y (z == y) and into x.
      for (double a : coefs)
        for (double b : {a, -a, 1.0, -1.0, 0.37, 2.0}) {
          for (int target = 0; target < 3; ++target) {
            reset();
            N_Vector zl = target == 0 ? z.lib : (target == 1 ? y.lib : x.lib);
            N_Vector zf = target == 0 ? z.fast : (target == 1 ? y.fast : x.fast);
            N_VLinearSum(a, x.lib, b, y.lib, zl);
            N_VLinearSum(a, x.fast, b, y.fast, zf);
            BOOST_CHECK_MESSAGE(same(zl, zf), "N_VLinearSum a " << a << " b " << b << " target "
                                                                << target << " n " << n);
            ++checked;
          }
        }
      for (double c : coefs) {  // N_VScale, in place and not
        reset();
        N_VScale(c, x.lib, z.lib), N_VScale(c, x.fast, z.fast);
        BOOST_CHECK(same(z.lib, z.fast));
        N_VScale(c, x.lib, x.lib), N_VScale(c, x.fast, x.fast);
        BOOST_CHECK(same(x.lib, x.fast));
        reset();
        N_VConst(c, z.lib), N_VConst(c, z.fast);
        BOOST_CHECK(same(z.lib, z.fast));
        N_VAddConst(x.lib, c, z.lib), N_VAddConst(x.fast, c, z.fast);
        BOOST_CHECK(same(z.lib, z.fast));
        N_VCompare(std::abs(c), x.lib, z.lib), N_VCompare(std::abs(c), x.fast, z.fast);
        BOOST_CHECK(same(z.lib, z.fast));
        checked += 5;
      }
      reset();
      N_VProd(x.lib, y.lib, z.lib), N_VProd(x.fast, y.fast, z.fast);
      BOOST_CHECK(same(z.lib, z.fast));
      N_VDiv(x.lib, y.lib, z.lib), N_VDiv(x.fast, y.fast, z.fast);
      BOOST_CHECK(same(z.lib, z.fast));
      N_VAbs(x.lib, z.lib), N_VAbs(x.fast, z.fast);
      BOOST_CHECK(same(z.lib, z.fast));
      N_VInv(y.lib, z.lib), N_VInv(y.fast, z.fast);
      BOOST_CHECK(same(z.lib, z.fast));
      reset();
      BOOST_CHECK_EQUAL(N_VInvTest(x.lib, z.lib), N_VInvTest(x.fast, z.fast));
      BOOST_CHECK(same(z.lib, z.fast));
      BOOST_CHECK(same(N_VDotProd(x.lib, y.lib), N_VDotProd(x.fast, y.fast)));
      BOOST_CHECK(same(N_VMaxNorm(x.lib), N_VMaxNorm(x.fast)));
      BOOST_CHECK(same(N_VWrmsNorm(x.lib, y.lib), N_VWrmsNorm(x.fast, y.fast)));
      BOOST_CHECK(same(N_VWrmsNormMask(x.lib, y.lib, w.lib), N_VWrmsNormMask(x.fast, y.fast, w.fast)));
      BOOST_CHECK(same(N_VMin(x.lib), N_VMin(x.fast)));
      BOOST_CHECK(same(N_VWL2Norm(x.lib, y.lib), N_VWL2Norm(x.fast, y.fast)));
      BOOST_CHECK(same(N_VL1Norm(x.lib), N_VL1Norm(x.fast)));
      BOOST_CHECK(same(N_VMinQuotient(y.lib, x.lib), N_VMinQuotient(y.fast, x.fast)));
      BOOST_CHECK(same(N_VWSqrSumLocal(x.lib, y.lib), N_VWSqrSumLocal(x.fast, y.fast)));
      BOOST_CHECK(same(N_VWSqrSumMaskLocal(x.lib, y.lib, w.lib), N_VWSqrSumMaskLocal(x.fast, y.fast, w.fast)));
      // Constraints: c in {0, +-1, +-2} against x of both signs and zeros.
      std::vector<double> C(static_cast<size_t>(n));
      for (double& c : C) c = static_cast<double>(static_cast<int>(g() % 5) - 2);
      z.set(C);
      BOOST_CHECK_EQUAL(N_VConstrMask(z.lib, x.lib, w.lib), N_VConstrMask(z.fast, x.fast, w.fast));
      BOOST_CHECK(same(w.lib, w.fast));
      checked += 17;
    }
  }
  // Clones carry the fast table: what CVODES relies on for its own vectors.
  Pair p(3, ctx.c);
  N_Vector c = N_VClone(p.fast);
  BOOST_CHECK(c->ops->nvlinearsum == p.fast->ops->nvlinearsum);
  BOOST_CHECK(c->ops->nvlinearsum != p.lib->ops->nvlinearsum);
  N_VDestroy(c);
  BOOST_TEST_MESSAGE(checked << " operation results compared bit for bit");
}

BOOST_AUTO_TEST_CASE(dense_solver_is_bit_identical) {
  Ctx ctx;
  std::mt19937_64 g(4343);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (sunindextype n : {1, 2, 4, 9}) {
    for (int trial = 0; trial < 30; ++trial) {
      SUNMatrix Al = SUNDenseMatrix(n, n, ctx.c), Af = SUNDenseMatrix(n, n, ctx.c);
      N_Vector bl = N_VNew_Serial(n, ctx.c), xl = N_VNew_Serial(n, ctx.c);
      N_Vector bf = N_VNew_Serial(n, ctx.c), xf = N_VNew_Serial(n, ctx.c);
      SUNLinearSolver Sl = SUNLinSol_Dense(bl, Al, ctx.c);
      SUNLinearSolver Sf = ilc::use_fast_dense_ops(SUNLinSol_Dense(bf, Af, ctx.c));
      // The I - gamma J matrices CVODES factors, plus singular ones (a zero or repeated column).
      for (sunindextype j = 0; j < n; ++j)
        for (sunindextype i = 0; i < n; ++i) {
          double v = (i == j ? 1.0 : 0.0) - std::ldexp(u(g), static_cast<int>(g() % 12) - 4);
          if (trial == 7 && j == n - 1) v = 0.0;
          if (trial == 8 && n > 1 && j == 1) v = SM_ELEMENT_D(Al, i, 0);
          SM_ELEMENT_D(Al, i, j) = SM_ELEMENT_D(Af, i, j) = v;
        }
      for (sunindextype i = 0; i < n; ++i) NV_Ith_S(bl, i) = NV_Ith_S(bf, i) = u(g);
      const int rl = SUNLinSolSetup(Sl, Al), rf = SUNLinSolSetup(Sf, Af);
      BOOST_CHECK_EQUAL(rl, rf);
      BOOST_CHECK_EQUAL(SUNLinSolLastFlag(Sl), SUNLinSolLastFlag(Sf));
      BOOST_CHECK(std::memcmp(SUNDenseMatrix_Data(Al), SUNDenseMatrix_Data(Af), n * n * sizeof(double)) == 0);
      if (rl == SUNLS_SUCCESS) {
        BOOST_CHECK_EQUAL(SUNLinSolSolve(Sl, Al, xl, bl, 0.0), SUNLinSolSolve(Sf, Af, xf, bf, 0.0));
        BOOST_CHECK_MESSAGE(same(xl, xf), "dense solve n " << n << " trial " << trial);
      } else {
        BOOST_TEST_MESSAGE("n " << n << " trial " << trial << ": singular, flag " << rl);
      }
      SUNLinSolFree(Sl), SUNLinSolFree(Sf);
      N_VDestroy(bl), N_VDestroy(xl), N_VDestroy(bf), N_VDestroy(xf);
      SUNMatDestroy(Al), SUNMatDestroy(Af);
    }
  }
}
