// LearnedSignals: the stored sat(thetahat_k)(t), sat(d*_k)(t) on a uniform grid, read back by
// linear interpolation: exact at samples, linear between, clamped outside [0, T], and never
// outside the range of the neighbouring samples (what keeps (24), (26) valid between samples).
#define BOOST_TEST_MODULE test_learned_signals
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ilc/control/learned_signals.hpp"
#include "test_support.hpp"

using ilc::LearnedSignals;
using ilc::Vec;
using ilc_test::kEps;
using ilc_test::uniform;

namespace {

constexpr int kM = 3, kN = 2;  // theta and d lengths

// Samples s[i][c], c = 0..m-1 theta components, m..m+n-1 d components.
using Samples = std::vector<std::vector<double>>;

Samples fill_random(LearnedSignals& ls, std::mt19937_64& gen, double lo, double hi) {
  Samples s(static_cast<size_t>(ls.num_samples()), std::vector<double>(kM + kN));
  for (int i = 0; i < ls.num_samples(); ++i) {
    Vec th(kM), d(kN);
    for (int c = 0; c < kM; ++c) th[c] = s[i][c] = uniform(gen, lo, hi);
    for (int c = 0; c < kN; ++c) d[c] = s[i][kM + c] = uniform(gen, lo, hi);
    ls.set(i, th, d);
  }
  return s;
}

std::vector<double> read(const LearnedSignals& ls, double t) {
  Vec th(kM), d(kN);
  ls.interpolate(t, th, d);
  std::vector<double> v(th.data(), th.data() + kM);
  v.insert(v.end(), d.data(), d.data() + kN);
  return v;
}

double delta_around(const Samples& s, int i, int c) {  // largest neighbour difference at i
  double m = 0;
  if (i > 0) m = std::max(m, std::abs(s[i][c] - s[i - 1][c]));
  if (i + 1 < static_cast<int>(s.size())) m = std::max(m, std::abs(s[i + 1][c] - s[i][c]));
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(construction_and_grid) {
  const LearnedSignals ls(4.0, 4000, kM, kN);
  BOOST_CHECK_EQUAL(ls.num_samples(), 4001);
  BOOST_CHECK_EQUAL(ls.m(), kM);
  BOOST_CHECK_EQUAL(ls.n(), kN);
  BOOST_CHECK_EQUAL(ls.time(0), 0.0);
  BOOST_CHECK_EQUAL(ls.time(4000), 4.0);  // 4 * 4000 / 4000, exact
  ILC_CHECK_ABS("time(1234)", ls.time(1234), 1.234, kEps);  // one rounding of 4936 / 4000
  // thetahat_{-1} = 0, d*_{-1} = 0: every sample and every interpolated value is zero.
  for (double t : {-1.0, 0.0, 0.0005, 1.7, 4.0, 9.0})
    for (double v : read(ls, t)) BOOST_CHECK_EQUAL(v, 0.0);
  // fill_theta sets theta only.
  LearnedSignals f(2.0, 10, kM, kN);
  f.fill_theta(Vec{{1.0, 0.32, 0.4}});
  for (int i = 0; i < f.num_samples(); ++i) {
    BOOST_CHECK_EQUAL(f.theta_sample(i)[0], 1.0);
    BOOST_CHECK_EQUAL(f.theta_sample(i)[1], 0.32);
    BOOST_CHECK_EQUAL(f.theta_sample(i)[2], 0.4);
    BOOST_CHECK_EQUAL(f.d_sample(i)[0], 0.0);
    BOOST_CHECK_EQUAL(f.d_sample(i)[1], 0.0);
  }
}

BOOST_AUTO_TEST_CASE(exact_at_samples) {
  std::mt19937_64 gen(701);
  int exact = 0, total = 0;
  for (const auto& [T, N] : {std::pair{4.0, 4000}, std::pair{2.0, 8}, std::pair{3.7, 1234}}) {
    LearnedSignals ls(T, N, kM, kN);
    const Samples s = fill_random(ls, gen, -20, 20);
    for (int i = 0; i < ls.num_samples(); ++i) {
      const std::vector<double> v = read(ls, ls.time(i));
      for (int c = 0; c < kM + kN; ++c) {
        // t_i = T i / N and the index t/T * N are each rounded, so the index can land ~1.5 eps i
        // below i, mixing in that fraction of the neighbour difference; plus ~2 eps of rounding
        // of the value. Bit-exact hits are counted and reported.
        const double tol = 2 * kEps * (i + 1) * delta_around(s, i, c) + 4 * kEps * std::abs(s[i][c]);
        ILC_CHECK_ABS("T " << T << " N " << N << " sample " << i << " component " << c, v[c],
                      s[i][c], tol);
        exact += v[c] == s[i][c];
        ++total;
      }
    }
  }
  BOOST_TEST_MESSAGE("interpolation at the sample times: " << exact << " of " << total
                                                           << " values bit-exact");
}

BOOST_AUTO_TEST_CASE(linear_between_samples) {
  std::mt19937_64 gen(702);
  const double T = 4.0;
  const int N = 400;
  LearnedSignals ls(T, N, kM, kN);
  const Samples s = fill_random(ls, gen, -20, 20);
  for (int k = 0; k < 20000; ++k) {
    const int i = static_cast<int>(gen() % N);
    const long double w = static_cast<long double>(uniform(gen, 0.0, 1.0));
    const double t = static_cast<double>((i + w) * T / N);
    // Expected from the rounded t, in long double: the exact line through the two samples.
    const long double we = static_cast<long double>(t) * N / T - i;
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM + kN; ++c) {
      const long double a = s[i][c], b = s[i + 1][c];
      const double e = static_cast<double>(a + we * (b - a));
      // Index rounding ~1.5 eps N of the difference, value rounding ~2 eps of the magnitudes.
      const double tol = 2 * kEps * (N + 1) * std::abs(s[i + 1][c] - s[i][c]) +
                         4 * kEps * (std::abs(s[i][c]) + std::abs(s[i + 1][c]));
      ILC_CHECK_ABS("draw " << k << " t " << t << " component " << c, v[c], e, tol);
    }
  }
}

BOOST_AUTO_TEST_CASE(affine_signals_are_reproduced) {
  // What the closed-loop data test relies on: samples p0 + p1 t_i read back as p0 + p1 t.
  std::mt19937_64 gen(703);
  const double T = 4.0;
  const int N = 4000;
  for (int c = 0; c < 20; ++c) {
    LearnedSignals ls(T, N, kM, kN);
    std::vector<double> p0(kM + kN), p1(kM + kN);
    for (int j = 0; j < kM + kN; ++j) p0[j] = uniform(gen, -20, 20), p1[j] = uniform(gen, -2, 2);
    for (int i = 0; i < ls.num_samples(); ++i) {
      Vec th(kM), d(kN);
      for (int j = 0; j < kM; ++j) th[j] = p0[j] + p1[j] * ls.time(i);
      for (int j = 0; j < kN; ++j) d[j] = p0[kM + j] + p1[kM + j] * ls.time(i);
      ls.set(i, th, d);
    }
    for (int k = 0; k < 500; ++k) {
      const double t = uniform(gen, 0.0, T);
      const std::vector<double> v = read(ls, t);
      for (int j = 0; j < kM + kN; ++j) {
        // The samples carry ~eps (|p0| + |p1| T) of rounding and the weight ~eps N of the
        // difference |p1| T / N: together a few eps of |p0| + |p1| T.
        const double tol = 8 * kEps * (std::abs(p0[j]) + std::abs(p1[j]) * T);
        ILC_CHECK_ABS("case " << c << " t " << t << " component " << j, v[j], p0[j] + p1[j] * t, tol);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(clamped_outside_0_T) {
  std::mt19937_64 gen(704);
  const double T = 2.5;
  const int N = 50;
  LearnedSignals ls(T, N, kM, kN);
  const Samples s = fill_random(ls, gen, -5, 5);
  for (double t : {-1e-300, -0.001, -3.0, -1e300}) {
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM + kN; ++c)  // weight 0 on sample 0: exact
      ILC_CHECK_ABS("t " << t << " component " << c, v[c], s[0][c], 0.0);
  }
  int exact_end = 0;
  for (double t : {T, T * (1 + 4 * kEps), T + 0.001, 7.0, 1e300}) {
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM + kN; ++c) {
      // Weight 1 on sample N: a + (b - a) is b up to two roundings of the samples' magnitude.
      ILC_CHECK_ABS("t " << t << " component " << c, v[c], s[N][c],
                    2 * kEps * (std::abs(s[N][c]) + std::abs(s[N - 1][c])));
      exact_end += v[c] == s[N][c];
    }
  }
  BOOST_TEST_MESSAGE("clamping at t >= T: " << exact_end << " of " << 5 * (kM + kN)
                                            << " values bit-exact");
}

BOOST_AUTO_TEST_CASE(never_outside_the_samples_range) {
  // Tolerance 0: the header promises that an interpolated value stays within the samples
  // (hence within [-thetabar, thetabar] when they are), which (24), (26) need between samples.
  std::mt19937_64 gen(705);
  const double bar = 20.0;
  for (int pass = 0; pass < 3; ++pass) {
    const double T = 4.0;
    const int N = 4000;
    LearnedSignals ls(T, N, kM, kN);
    Samples s(static_cast<size_t>(N + 1), std::vector<double>(kM + kN));
    for (int i = 0; i <= N; ++i) {
      Vec th(kM), d(kN);
      for (int c = 0; c < kM + kN; ++c) {
        double v;
        if (pass == 0) v = (i + c) % 2 == 0 ? bar : -bar;                      // alternating bounds
        else if (pass == 1) v = gen() % 3 == 0 ? bar * (gen() % 2 ? 1 : -1) : uniform(gen, -bar, bar);
        else v = uniform(gen, -1, 1) * std::pow(10.0, uniform(gen, -17, 2));  // mixed magnitudes
        s[i][c] = v;
        (c < kM ? th[c] : d[c - kM]) = v;
      }
      ls.set(i, th, d);
    }
    // Violations are counted and the first and worst reported once per pass (not one line each).
    int violations = 0, reads = 0;
    double worst_excess = 0.0;
    std::string first;
    for (int k = 0; k < 50000; ++k) {
      const double t = k % 10 == 0 ? ls.time(static_cast<int>(gen() % (N + 1))) : uniform(gen, -0.1, T + 0.1);
      const std::vector<double> v = read(ls, t);
      const int i = std::clamp(static_cast<int>(std::floor(t / T * N)), 0, N);
      for (int c = 0; c < kM + kN; ++c) {
        // The neighbours of the interval holding t (one more on each side for index rounding).
        double lo = s[i][c], hi = s[i][c];
        for (int j = std::max(0, i - 1); j <= std::min(N, i + 2); ++j)
          lo = std::min(lo, s[j][c]), hi = std::max(hi, s[j][c]);
        ++reads;
        const bool outside = !(v[c] >= lo && v[c] <= hi) || (pass < 2 && std::abs(v[c]) > bar);
        if (outside) {
          const double excess = std::max(lo - v[c], v[c] - hi);
          worst_excess = std::max(worst_excess, excess);
          if (violations++ == 0) {
            std::ostringstream os;
            os << std::setprecision(17) << "t " << t << " component " << c << ": value " << v[c]
               << " outside [" << lo << ", " << hi << "]";
            first = os.str();
          }
        }
      }
    }
    BOOST_CHECK_MESSAGE(violations == 0, "pass " << pass << ": " << violations << " of " << reads
                                                 << " reads outside the neighbouring samples' range"
                                                 << " (tolerance 0), worst by " << worst_excess
                                                 << "; first: " << first);
  }
}

BOOST_AUTO_TEST_CASE(last_sample_read_back_within_thetabar) {
  // Both samples within [-thetabar, thetabar] = [-20, 20]; at t >= T the weight on the last
  // sample is 1 and the value must be that sample, hence within the bound (tolerance 0). These
  // two numbers are a case where a + 1 * (b - a) rounds to 20.000000000000004.
  const double bar = 20.0;
  LearnedSignals ls(1.0, 4, kM, kN);
  for (int i = 0; i < ls.num_samples(); ++i) {
    const double v = i == 4 ? bar : (i == 3 ? -14.778566331273037 : 0.0);
    ls.set(i, Vec::Constant(kM, v), Vec::Constant(kN, i == 4 ? 5.0 : 0.0));
  }
  for (double t : {1.0, 2.0}) {
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM; ++c)
      BOOST_CHECK_MESSAGE(v[c] == bar && std::abs(v[c]) <= bar,
                          "t " << t << " theta[" << c << "]: value " << std::setprecision(17) << v[c]
                               << ", expected the last sample " << bar
                               << " (tolerance 0; thetabar " << bar << ")");
  }
}
