// The plant's compiled replacements for SUNDIALS's serial-vector and dense-solver operations
// (lib/src/plant/sundials_fast_ops.hpp) against the library's own, on the same inputs:
// bit-identical results (tolerance 0), since they promise the same special cases and the same
// order of operations. Every special case of N_VLinearSum and N_VScale is hit, with aliasing.
// The fused and vector-array operations are compared with what the library runs for a vector
// without them (the default): sundials_nvector.c's generic fallback over the library's ops.
#define BOOST_TEST_MODULE test_sundials_fast_ops
#include <boost/test/unit_test.hpp>

#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <tuple>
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

// K pairs of vectors; an operation's arguments are indices into it, so aliasing is a repeated
// index. After each call every vector of the bank is compared, written or not.
struct Bank {
  std::vector<std::unique_ptr<Pair>> v;
  std::vector<std::vector<double>> init;
  Bank(int k, sunindextype n, SUNContext c, std::mt19937_64& g) {
    for (int i = 0; i < k; ++i) {
      v.push_back(std::make_unique<Pair>(n, c));
      init.push_back(random_values(g, n, i % 3 == 2));
    }
    reset();
  }
  void reset() {
    for (size_t i = 0; i < v.size(); ++i) v[i]->set(init[i]);
  }
  std::vector<N_Vector> lib(const std::vector<int>& idx) const {
    std::vector<N_Vector> r;
    for (int i : idx) r.push_back(v[static_cast<size_t>(i)]->lib);
    return r;
  }
  std::vector<N_Vector> fast(const std::vector<int>& idx) const {
    std::vector<N_Vector> r;
    for (int i : idx) r.push_back(v[static_cast<size_t>(i)]->fast);
    return r;
  }
  N_Vector lib(int i) const { return v[static_cast<size_t>(i)]->lib; }
  N_Vector fast(int i) const { return v[static_cast<size_t>(i)]->fast; }
  bool all_same() const {
    for (const auto& p : v)
      if (!same(p->lib, p->fast)) return false;
    return true;
  }
};

// m coefficients among the special values (1, -1, 0) and others, some equal or opposite to an
// earlier one.
std::vector<double> draw_coefs(std::mt19937_64& g, int m) {
  const double pool[] = {1.0, -1.0, 0.0, 0.37, -2.5, 2.0, 1e-3};
  std::vector<double> c;
  for (int i = 0; i < m; ++i) {
    const unsigned r = static_cast<unsigned>(g() % 10);
    if (i > 0 && r == 0)
      c.push_back(c[g() % c.size()]);
    else if (i > 0 && r == 1)
      c.push_back(-c[g() % c.size()]);
    else
      c.push_back(pool[g() % 7]);
  }
  return c;
}

std::vector<int> draw_indices(std::mt19937_64& g, int m, int k) {
  std::vector<int> r;
  for (int i = 0; i < m; ++i) r.push_back(static_cast<int>(g() % static_cast<unsigned>(k)));
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(vector_operations_are_bit_identical) {
  Ctx ctx;
  std::mt19937_64 g(4242);
  const double coefs[] = {1.0, -1.0, 0.0, 0.37, -2.5};
  int checked = 0;
  // Every length with its own straight code (1 to 8), the loop (9, 40).
  for (sunindextype n : {1, 2, 3, 4, 5, 6, 7, 8, 9, 40}) {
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

// The library's vectors have no fused or vector-array operations (so N_V... runs the generic
// fallback), the fast ones have them all but the mask norm's array; a vector with the library's
// fused kernels enabled keeps them.
BOOST_AUTO_TEST_CASE(fused_operations_are_installed_only_over_the_fallbacks) {
  Ctx ctx;
  Pair p(3, ctx.c);
  const N_Vector_Ops l = p.lib->ops, f = p.fast->ops;
  BOOST_CHECK(!l->nvlinearcombination && !l->nvscaleaddmulti && !l->nvdotprodmulti &&
              !l->nvlinearsumvectorarray && !l->nvscalevectorarray && !l->nvconstvectorarray &&
              !l->nvwrmsnormvectorarray && !l->nvscaleaddmultivectorarray &&
              !l->nvlinearcombinationvectorarray);
  BOOST_CHECK(f->nvlinearcombination && f->nvscaleaddmulti && f->nvdotprodmulti &&
              f->nvlinearsumvectorarray && f->nvscalevectorarray && f->nvconstvectorarray &&
              f->nvwrmsnormvectorarray && f->nvscaleaddmultivectorarray &&
              f->nvlinearcombinationvectorarray);
  BOOST_CHECK(!f->nvwrmsnormmaskvectorarray);
  N_Vector c = N_VClone(p.fast);
  BOOST_CHECK(c->ops->nvlinearcombination == f->nvlinearcombination);
  N_VDestroy(c);
  N_Vector e = N_VNew_Serial(3, ctx.c);
  N_VEnableFusedOps_Serial(e, SUNTRUE);
  ilc::use_fast_serial_ops(e);
  BOOST_CHECK(e->ops->nvlinearcombination == N_VLinearCombination_Serial);
  BOOST_CHECK(e->ops->nvscaleaddmultivectorarray == N_VScaleAddMultiVectorArray_Serial);
  BOOST_CHECK(e->ops->nvlinearsum != N_VLinearSum_Serial);  // the plain operations still are
  N_VDestroy(e);
}

// Each fused and vector-array operation against the library's fallback, on a bank of vectors:
// the aliasing CVODES uses (z among X, Z == Y, x among Z) spelled out, then random argument
// lists with repeated vectors and coefficients among 1, -1, 0, equal and opposite.
BOOST_AUTO_TEST_CASE(fused_operations_are_bit_identical) {
  Ctx ctx;
  std::mt19937_64 g(4444);
  const int K = 6;
  int checked = 0;
  using Idx = std::vector<int>;
  for (sunindextype n : {1, 4, 7, 12}) {
    Bank bank(K, n, ctx.c, g);
    auto check = [&](const char* op, bool ok, int rl, int rf, const Idx& a, const Idx& b,
                     const std::vector<double>& c) {
      std::ostringstream s;
      s << op << " n " << n << " args";
      for (int i : a) s << ' ' << i;
      s << " /";
      for (int i : b) s << ' ' << i;
      s << " coefs";
      for (double x : c) s << ' ' << x;
      BOOST_CHECK_MESSAGE(ok && bank.all_same() && rl == rf, s.str());
      ++checked;
    };

    // N_VLinearCombination(nvec, c, X, z): z apart, z == X[0], z == X[last], z repeated in X.
    {
      std::vector<std::pair<Idx, int>> cases = {{{0}, 5},       {{0}, 0},       {{0, 1}, 5},
                                                {{0, 1}, 0},    {{0, 1}, 1},    {{0, 1, 2}, 2},
                                                {{2, 0, 2}, 2}, {{1, 1, 1}, 1}, {{0, 1, 2, 3}, 4}};
      for (int t = 0; t < 60; ++t) {
        const int m = 1 + static_cast<int>(g() % 5);
        cases.push_back({draw_indices(g, m, K), static_cast<int>(g() % K)});
      }
      for (const auto& [xi, zi] : cases)
        for (int r = 0; r < 4; ++r) {
          std::vector<double> c = draw_coefs(g, static_cast<int>(xi.size()));
          if (r == 0) c.assign(xi.size(), 1.0);
          bank.reset();
          auto Xl = bank.lib(xi), Xf = bank.fast(xi);
          const int m = static_cast<int>(xi.size());
          const int rl = N_VLinearCombination(m, c.data(), Xl.data(), bank.lib(zi));
          const int rf = N_VLinearCombination(m, c.data(), Xf.data(), bank.fast(zi));
          check("N_VLinearCombination", true, rl, rf, xi, {zi}, c);
        }
    }

    // N_VScaleAddMulti(nvec, a, x, Y, Z): Z == Y (CVODES's use), Z apart, x among Z, x among Y.
    {
      std::vector<std::tuple<int, Idx, Idx>> cases = {
          {0, {1}, {1}},       {0, {1}, {2}},       {0, {1, 2}, {1, 2}}, {0, {1, 2, 3}, {4, 5, 3}},
          {0, {1, 2}, {1, 0}}, {0, {1, 2}, {0, 2}}, {0, {0, 1}, {2, 3}}, {0, {1, 1}, {1, 1}}};
      for (int t = 0; t < 60; ++t) {
        const int m = 1 + static_cast<int>(g() % 4);
        cases.push_back({static_cast<int>(g() % K), draw_indices(g, m, K), draw_indices(g, m, K)});
      }
      for (const auto& [xi, yi, zi] : cases)
        for (int r = 0; r < 4; ++r) {
          std::vector<double> a = draw_coefs(g, static_cast<int>(yi.size()));
          if (r == 0) a.assign(yi.size(), -1.0);
          bank.reset();
          auto Yl = bank.lib(yi), Yf = bank.fast(yi), Zl = bank.lib(zi), Zf = bank.fast(zi);
          const int m = static_cast<int>(yi.size());
          const int rl = N_VScaleAddMulti(m, a.data(), bank.lib(xi), Yl.data(), Zl.data());
          const int rf = N_VScaleAddMulti(m, a.data(), bank.fast(xi), Yf.data(), Zf.data());
          Idx args = yi;
          args.insert(args.begin(), xi);
          check("N_VScaleAddMulti", true, rl, rf, args, zi, a);
        }
    }

    // N_VDotProdMulti(nvec, x, Y, d): x among Y.
    for (const Idx& yi : {Idx{1}, Idx{0, 1, 2}, Idx{3, 0, 3, 5}}) {
      std::vector<double> dl(yi.size()), df(yi.size());
      bank.reset();
      auto Yl = bank.lib(yi), Yf = bank.fast(yi);
      const int m = static_cast<int>(yi.size());
      const int rl = N_VDotProdMulti(m, bank.lib(0), Yl.data(), dl.data());
      const int rf = N_VDotProdMulti(m, bank.fast(0), Yf.data(), df.data());
      bool ok = true;
      for (size_t i = 0; i < yi.size(); ++i) ok = ok && same(dl[i], df[i]);
      check("N_VDotProdMulti", ok, rl, rf, yi, {0}, {});
    }

    // N_VLinearSumVectorArray(nvec, a, X, b, Y, Z): every (a, b) of the N_VLinearSum test, into
    // vectors apart, into X (Z == X), into Y (Z == Y), and X == Y.
    {
      const std::vector<std::tuple<Idx, Idx, Idx>> cases = {
          {{0, 1}, {2, 3}, {4, 5}}, {{0, 1}, {2, 3}, {0, 1}}, {{0, 1}, {2, 3}, {2, 3}},
          {{0, 1}, {0, 1}, {2, 3}}, {{0, 1, 2}, {3, 4, 5}, {3, 1, 5}},
          {{0, 1}, {2, 3}, {1, 0}},  {{0, 1}, {2, 3}, {3, 2}}};  // Z[i] an earlier or later input
      for (double a : {1.0, -1.0, 0.0, 0.37, -2.5})
        for (double b : {a, -a, 1.0, -1.0, 0.37, 2.0})
          for (const auto& [xi, yi, zi] : cases) {
            bank.reset();
            auto Xl = bank.lib(xi), Xf = bank.fast(xi), Yl = bank.lib(yi), Yf = bank.fast(yi);
            auto Zl = bank.lib(zi), Zf = bank.fast(zi);
            const int m = static_cast<int>(xi.size());
            const int rl = N_VLinearSumVectorArray(m, a, Xl.data(), b, Yl.data(), Zl.data());
            const int rf = N_VLinearSumVectorArray(m, a, Xf.data(), b, Yf.data(), Zf.data());
            check("N_VLinearSumVectorArray", true, rl, rf, xi, zi, {a, b});
          }
    }

    // N_VScaleVectorArray(nvec, c, X, Z): in place (Z == X) and not; N_VConstVectorArray;
    // N_VWrmsNormVectorArray.
    for (const auto& [xi, zi] : std::vector<std::pair<Idx, Idx>>{
             {{0, 1, 2}, {3, 4, 5}}, {{0, 1, 2}, {0, 1, 2}}, {{0, 1, 2}, {1, 2, 3}}, {{4}, {4}}}) {
      for (int r = 0; r < 6; ++r) {
        std::vector<double> c = draw_coefs(g, static_cast<int>(xi.size()));
        if (r < 3) c.assign(xi.size(), r == 0 ? 1.0 : (r == 1 ? -1.0 : 0.0));
        const int m = static_cast<int>(xi.size());
        bank.reset();
        auto Xl = bank.lib(xi), Xf = bank.fast(xi), Zl = bank.lib(zi), Zf = bank.fast(zi);
        int rl = N_VScaleVectorArray(m, c.data(), Xl.data(), Zl.data());
        int rf = N_VScaleVectorArray(m, c.data(), Xf.data(), Zf.data());
        check("N_VScaleVectorArray", true, rl, rf, xi, zi, c);
        rl = N_VConstVectorArray(m, c[0], Zl.data());
        rf = N_VConstVectorArray(m, c[0], Zf.data());
        check("N_VConstVectorArray", true, rl, rf, {}, zi, {c[0]});
        bank.reset();
        std::vector<double> nl(xi.size()), nf(xi.size());
        rl = N_VWrmsNormVectorArray(m, Xl.data(), Zl.data(), nl.data());
        rf = N_VWrmsNormVectorArray(m, Xf.data(), Zf.data(), nf.data());
        bool ok = true;
        for (size_t i = 0; i < xi.size(); ++i) ok = ok && same(nl[i], nf[i]);
        check("N_VWrmsNormVectorArray", ok, rl, rf, xi, zi, {});
      }
    }

    // N_VScaleAddMultiVectorArray(nvec, nsum, a, X, Y, Z), Y[j][i] and Z[j][i] with j < nsum,
    // i < nvec: Z == Y (CVODES's use), Z apart, X[i] among Z, and random lists.
    {
      struct Case {
        Idx x;
        std::vector<Idx> y, z;  // [j][i]
      };
      std::vector<Case> cases = {{{0}, {{1}}, {{1}}},
                                 {{0, 1}, {{2, 3}, {4, 5}}, {{2, 3}, {4, 5}}},
                                 {{0, 1}, {{2, 3}}, {{4, 5}}},
                                 {{0, 1}, {{2, 3}, {4, 5}}, {{2, 0}, {1, 5}}},
                                 {{0, 1}, {{0, 1}, {2, 3}}, {{0, 1}, {2, 3}}}};
      for (int t = 0; t < 40; ++t) {
        const int nvec = 1 + static_cast<int>(g() % 3), nsum = 1 + static_cast<int>(g() % 3);
        Case c{draw_indices(g, nvec, K), {}, {}};
        for (int j = 0; j < nsum; ++j) {
          c.y.push_back(draw_indices(g, nvec, K));
          c.z.push_back(g() % 2 ? c.y.back() : draw_indices(g, nvec, K));
        }
        cases.push_back(c);
      }
      for (const Case& cs : cases)
        for (int r = 0; r < 3; ++r) {
          const int nvec = static_cast<int>(cs.x.size()), nsum = static_cast<int>(cs.y.size());
          std::vector<double> a = draw_coefs(g, nsum);
          if (r == 0) a.assign(static_cast<size_t>(nsum), 1.0);
          bank.reset();
          auto Xl = bank.lib(cs.x), Xf = bank.fast(cs.x);
          std::vector<std::vector<N_Vector>> yl, yf, zl, zf;
          std::vector<N_Vector*> Yl, Yf, Zl, Zf;
          for (int j = 0; j < nsum; ++j) {
            yl.push_back(bank.lib(cs.y[j])), yf.push_back(bank.fast(cs.y[j]));
            zl.push_back(bank.lib(cs.z[j])), zf.push_back(bank.fast(cs.z[j]));
          }
          for (int j = 0; j < nsum; ++j) {
            Yl.push_back(yl[j].data()), Yf.push_back(yf[j].data());
            Zl.push_back(zl[j].data()), Zf.push_back(zf[j].data());
          }
          const int rl =
              N_VScaleAddMultiVectorArray(nvec, nsum, a.data(), Xl.data(), Yl.data(), Zl.data());
          const int rf =
              N_VScaleAddMultiVectorArray(nvec, nsum, a.data(), Xf.data(), Yf.data(), Zf.data());
          Idx zs;
          for (const Idx& z : cs.z) zs.insert(zs.end(), z.begin(), z.end());
          check("N_VScaleAddMultiVectorArray", true, rl, rf, cs.x, zs, a);
        }
    }

    // N_VLinearCombinationVectorArray(nvec, nsum, c, X, Z), X[j][i]: Z apart, Z[i] == X[0][i],
    // Z[i] == X[j][i] for j > 0, and random lists.
    {
      struct Case {
        std::vector<Idx> x;  // [j][i]
        Idx z;
      };
      std::vector<Case> cases = {{{{0}}, {1}},
                                 {{{0, 1}, {2, 3}}, {4, 5}},
                                 {{{0, 1}, {2, 3}}, {0, 1}},
                                 {{{0, 1}, {2, 3}, {4, 5}}, {4, 3}},
                                 {{{0, 0}, {1, 1}}, {2, 3}}};
      for (int t = 0; t < 40; ++t) {
        const int nvec = 1 + static_cast<int>(g() % 3), nsum = 1 + static_cast<int>(g() % 4);
        Case c;
        for (int j = 0; j < nsum; ++j) c.x.push_back(draw_indices(g, nvec, K));
        c.z = draw_indices(g, nvec, K);
        cases.push_back(c);
      }
      for (const Case& cs : cases)
        for (int r = 0; r < 3; ++r) {
          const int nvec = static_cast<int>(cs.z.size()), nsum = static_cast<int>(cs.x.size());
          std::vector<double> c = draw_coefs(g, nsum);
          if (r == 0) c.assign(static_cast<size_t>(nsum), -1.0);
          bank.reset();
          std::vector<std::vector<N_Vector>> xl, xf;
          std::vector<N_Vector*> Xl, Xf;
          for (int j = 0; j < nsum; ++j)
            xl.push_back(bank.lib(cs.x[j])), xf.push_back(bank.fast(cs.x[j]));
          for (int j = 0; j < nsum; ++j) Xl.push_back(xl[j].data()), Xf.push_back(xf[j].data());
          auto Zl = bank.lib(cs.z), Zf = bank.fast(cs.z);
          const int rl =
              N_VLinearCombinationVectorArray(nvec, nsum, c.data(), Xl.data(), Zl.data());
          const int rf =
              N_VLinearCombinationVectorArray(nvec, nsum, c.data(), Xf.data(), Zf.data());
          Idx xs;
          for (const Idx& x : cs.x) xs.insert(xs.end(), x.begin(), x.end());
          check("N_VLinearCombinationVectorArray", true, rl, rf, xs, cs.z, c);
        }
    }
  }
  BOOST_TEST_MESSAGE(checked << " fused and vector-array results compared bit for bit");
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
