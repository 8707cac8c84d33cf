// LearnedSignals: the stored sat(thetahat_k)(t), sat(d*_k)(t) at the grid points and the graded
// t = 0+ layer nodes, read back by monotone cubic (PCHIP) interpolation: the same values as
// SciPy's PchipInterpolator, exact at samples, affine signals reproduced, third order on smooth
// monotone data, C1 at the nodes, clamped outside [0, T], and never outside the range of the
// neighbouring samples (what keeps (24), (26) valid between samples).
#define BOOST_TEST_MODULE test_learned_signals
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>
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
  ls.finish();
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

// The node interval holding t, by search (independent of the class's arithmetic lookup).
int interval_of(const LearnedSignals& ls, double t) {
  const std::vector<double>& x = ls.times();
  const auto it = std::upper_bound(x.begin(), x.end(), t);
  return std::clamp(static_cast<int>(it - x.begin()) - 1, 0, static_cast<int>(x.size()) - 2);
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
  for (int i : {0, 1, 1234, 4000}) BOOST_CHECK_EQUAL(ls.grid_index(i), i);
  // thetahat_{-1} = 0, d*_{-1} = 0: every sample and every interpolated value is zero.
  for (double t : {-1.0, 0.0, 0.0005, 1.7, 4.0, 9.0})
    for (double v : read(ls, t)) BOOST_CHECK_EQUAL(v, 0.0);
  // The layer: t = 0, h/2^L .. h/2 (exact powers of two of h), then the grid from h.
  const LearnedSignals g(2.0, 8, kM, kN, 3);  // h = 0.25
  const std::vector<double> want{0.0, 0.25 / 8, 0.25 / 4, 0.25 / 2, 0.25, 0.5, 0.75, 1.0,
                                 1.25, 1.5, 1.75, 2.0};
  BOOST_REQUIRE_EQUAL(g.num_samples(), static_cast<int>(want.size()));
  for (int i = 0; i < g.num_samples(); ++i) {
    BOOST_CHECK_EQUAL(g.time(i), want[static_cast<size_t>(i)]);
    BOOST_CHECK_EQUAL(g.grid_index(i), i == 0 ? 0 : (i <= 3 ? -1 : i - 3));
  }
  // fill_theta sets theta only.
  LearnedSignals f(2.0, 10, kM, kN, 4);
  f.fill_theta(Vec{{1.0, 0.32, 0.4}});
  f.finish();
  for (int i = 0; i < f.num_samples(); ++i) {
    BOOST_CHECK_EQUAL(f.theta_sample(i)[0], 1.0);
    BOOST_CHECK_EQUAL(f.theta_sample(i)[1], 0.32);
    BOOST_CHECK_EQUAL(f.theta_sample(i)[2], 0.4);
    BOOST_CHECK_EQUAL(f.d_sample(i)[0], 0.0);
    BOOST_CHECK_EQUAL(f.d_sample(i)[1], 0.0);
  }
  for (double t : {0.0, 0.01, 0.3, 1.99}) BOOST_CHECK_EQUAL(read(f, t)[1], 0.32);  // constant: exact
  BOOST_CHECK_THROW(LearnedSignals(2.0, 0, kM, kN), std::invalid_argument);
  BOOST_CHECK_THROW(LearnedSignals(2.0, 4, kM, kN, -1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(set_without_finish_is_refused) {
  // Reading slopes of older samples would interpolate a mixture of two iterations silently.
  LearnedSignals ls(1.0, 4, kM, kN);
  ls.set(2, Vec::Ones(kM), Vec::Ones(kN));
  BOOST_CHECK_THROW(read(ls, 0.5), std::logic_error);
  ls.finish();
  BOOST_CHECK_NO_THROW(read(ls, 0.5));
  ls.fill_theta(Vec::Ones(kM));
  BOOST_CHECK_THROW(read(ls, 0.5), std::logic_error);
}

BOOST_AUTO_TEST_CASE(matches_scipy_pchip) {
  // Expected values from SciPy 1.10.1, PchipInterpolator(t, y, axis=0), on the nodes of
  // T = 1, N = 4, L = 2 (0, h/4, h/2, h, 2h, 3h, 4h; h = 0.25): sign changes, flat stretches and
  // unequal intervals. Both compute the same closed-form formulas, so they agree to rounding:
  // tolerance 1e-14, some tens of eps of the values (|y| <= 2.5, slopes up to 38 on h/4).
  LearnedSignals ls(1.0, 4, 1, 1, 2);
  const double y[7][2] = {{0.0, 1.0}, {0.9, -0.5}, {1.1, -0.25}, {0.4, 0.0},
                          {0.4, 2.0}, {-1.5, 2.5}, {0.7, 2.5}};
  for (int i = 0; i < 7; ++i) ls.set(i, Vec::Constant(1, y[i][0]), Vec::Constant(1, y[i][1]));
  ls.finish();
  const double scipy[10][3] = {{0.01, 0.1958295272727273, 0.62896},
                               {0.05, 0.804509090909091, -0.42000000000000004},
                               {0.1, 1.0610181818181819, -0.3629230769230769},
                               {0.2, 0.6464000000000001, -0.10876923076923073},
                               {0.3, 0.4, 0.2783999999999999},
                               {0.45, 0.4, 1.7136000000000005},
                               {0.6, -0.2687999999999996, 2.2912},
                               {0.8, -1.4072, 2.5},
                               {0.95, -0.07280000000000057, 2.5},
                               {1.0, 0.7000000000000002, 2.5}};
  Vec th(1), d(1);
  for (const auto& r : scipy) {
    ls.interpolate(r[0], th, d);
    ILC_CHECK_ABS("theta at t " << r[0], th[0], r[1], 1e-14);
    ILC_CHECK_ABS("d at t " << r[0], d[0], r[2], 1e-14);
  }
}

BOOST_AUTO_TEST_CASE(exact_at_samples) {
  std::mt19937_64 gen(701);
  int exact = 0, total = 0;
  for (const auto& [T, N, L] : {std::tuple{4.0, 4000, 0}, std::tuple{2.0, 8, 5}, std::tuple{3.7, 1234, 12}}) {
    LearnedSignals ls(T, N, kM, kN, L);
    const Samples s = fill_random(ls, gen, -20, 20);
    for (int i = 0; i < ls.num_samples(); ++i) {
      const std::vector<double> v = read(ls, ls.time(i));
      for (int c = 0; c < kM + kN; ++c) {
        // Tolerance 0: at a node time the position in its interval is exactly 0 or 1 (if
        // floor(t / h) lands on the neighbouring interval, u is clamped to its end), and the
        // cubic's terms are then exactly the sample.
        ILC_CHECK_ABS("T " << T << " N " << N << " node " << i << " component " << c, v[c],
                      s[i][c], 0.0);
        exact += v[c] == s[i][c];
        ++total;
      }
    }
  }
  BOOST_TEST_MESSAGE("interpolation at the node times: " << exact << " of " << total
                                                         << " values bit-exact");
}

BOOST_AUTO_TEST_CASE(affine_signals_are_reproduced) {
  // What the closed-loop data test relies on: samples p0 + p1 t_i read back as p0 + p1 t (every
  // PCHIP slope of affine data is p1, and the cubic is then the line).
  std::mt19937_64 gen(703);
  const double T = 4.0;
  const int N = 4000;
  for (int c = 0; c < 20; ++c) {
    LearnedSignals ls(T, N, kM, kN, c % 2 == 0 ? 0 : 12);
    std::vector<double> p0(kM + kN), p1(kM + kN);
    for (int j = 0; j < kM + kN; ++j) p0[j] = uniform(gen, -20, 20), p1[j] = uniform(gen, -2, 2);
    for (int i = 0; i < ls.num_samples(); ++i) {
      Vec th(kM), d(kN);
      for (int j = 0; j < kM; ++j) th[j] = p0[j] + p1[j] * ls.time(i);
      for (int j = 0; j < kN; ++j) d[j] = p0[kM + j] + p1[kM + j] * ls.time(i);
      ls.set(i, th, d);
    }
    ls.finish();
    for (int k = 0; k < 500; ++k) {
      const double t = k < 50 ? uniform(gen, 0.0, 2.0 * T / N) : uniform(gen, 0.0, T);
      const std::vector<double> v = read(ls, t);
      for (int j = 0; j < kM + kN; ++j) {
        // The samples carry ~eps (|p0| + |p1| T) of rounding, which the slopes turn into
        // differences of that size over an interval; the cubic's four terms add a few more:
        // together some eps of |p0| + |p1| T.
        const double tol = 16 * kEps * (std::abs(p0[j]) + std::abs(p1[j]) * T);
        ILC_CHECK_ABS("case " << c << " t " << t << " component " << j, v[j], p0[j] + p1[j] * t, tol);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(third_order_on_smooth_monotone_data) {
  // PCHIP is third order where the data are smooth and strictly monotone (Fritsch & Carlson
  // 1980): halving h divides the error by 2^3 = 8 asymptotically. Bounds: the ratio must exceed
  // 6 (order > 2.58; linear interpolation gives 4) and the error must be below linear
  // interpolation's on the same nodes.
  auto f = [](double t) { return std::tanh(2 * t - 1) + 0.3 * t; };  // f' > 0 on [0, 2]
  auto max_err = [&](int N, bool cubic) {
    LearnedSignals ls(2.0, N, kM, kN);
    for (int i = 0; i < ls.num_samples(); ++i)
      ls.set(i, Vec::Constant(kM, f(ls.time(i))), Vec::Constant(kN, f(ls.time(i))));
    ls.finish();
    double e = 0;
    for (int k = 0; k <= 20000; ++k) {
      const double t = 2.0 * k / 20000;
      double v = read(ls, t)[0];
      if (!cubic) {
        const int i = interval_of(ls, t);
        const double a = ls.time(i), b = ls.time(i + 1);
        v = f(a) + (t - a) / (b - a) * (f(b) - f(a));
      }
      e = std::max(e, std::abs(v - f(t)));
    }
    return e;
  };
  const double e1 = max_err(40, true), e2 = max_err(80, true), lin = max_err(80, false);
  BOOST_TEST_MESSAGE("PCHIP max error: N = 40 " << e1 << ", N = 80 " << e2 << " (ratio " << e1 / e2
                                                << "); linear, N = 80: " << lin);
  BOOST_CHECK_GT(e1 / e2, 6.0);
  BOOST_CHECK_LT(e2, lin);
}

BOOST_AUTO_TEST_CASE(continuous_slope_at_the_nodes) {
  // No slope kink at a node (what linear interpolation had at every one): the one-sided
  // difference quotients over 1e-6 of an interval on either side of each node agree. The
  // interpolant's second derivative is bounded by ~ 12 |Delta y| / H^2 on an interval of length
  // H, so each quotient is within 6e-6 |Delta y| / H of the node's slope; the test allows 1e-4
  // of the largest neighbour difference per interval (rounding of the quotients is ~ eps / 1e-6).
  std::mt19937_64 gen(706);
  LearnedSignals ls(2.0, 40, kM, kN, 4);
  const Samples s = fill_random(ls, gen, -1, 1);
  for (int i = 1; i + 1 < ls.num_samples(); ++i) {
    const double H = std::min(ls.time(i) - ls.time(i - 1), ls.time(i + 1) - ls.time(i));
    const double dt = 1e-6 * H, t = ls.time(i);
    const std::vector<double> l = read(ls, t - dt), m = read(ls, t), r = read(ls, t + dt);
    for (int c = 0; c < kM + kN; ++c) {
      const double left = (m[c] - l[c]) / dt, right = (r[c] - m[c]) / dt;
      const double scale = delta_around(s, i, c) / H;
      ILC_CHECK_ABS("node " << i << " component " << c << " left and right slopes", left, right,
                    1e-4 * scale);
    }
  }
}

BOOST_AUTO_TEST_CASE(layer_nodes_resolve_a_fast_start) {
  // What the layer is for: a signal 0 at t = 0 and 1 from h/2^L on (every theta_k, dhat_k after
  // the t = 0+ layer). Read at 0.3 h, between the layer nodes h/4 and h/2, it is 1 with the
  // layer nodes (both samples there are 1, and the monotone cubic between two equal samples is
  // that value exactly); without them the first interval [0, h] holds only the samples 0 and 1
  // and the read is between them.
  for (int L : {0, 8}) {
    LearnedSignals ls(1.0, 100, kM, kN, L);
    for (int i = 1; i < ls.num_samples(); ++i) ls.set(i, Vec::Ones(kM), Vec::Ones(kN));
    ls.finish();
    const double v = read(ls, 0.3 * 0.01)[0];
    if (L > 0)
      BOOST_CHECK_EQUAL(v, 1.0);
    else
      BOOST_CHECK_LT(v, 0.9);
    BOOST_TEST_MESSAGE("L = " << L << ": read at 0.3 h " << v);
  }
}

BOOST_AUTO_TEST_CASE(clamped_outside_0_T) {
  std::mt19937_64 gen(704);
  const double T = 2.5;
  const int N = 50;
  LearnedSignals ls(T, N, kM, kN, 3);
  const Samples s = fill_random(ls, gen, -5, 5);
  const int last = ls.num_samples() - 1;
  for (double t : {-1e-300, -0.001, -3.0, -1e300}) {
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM + kN; ++c)  // u = 0 on node 0: exact
      ILC_CHECK_ABS("t " << t << " component " << c, v[c], s[0][c], 0.0);
  }
  int exact_end = 0;
  for (double t : {T, T * (1 + 4 * kEps), T + 0.001, 7.0, 1e300}) {
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM + kN; ++c) {
      // u = 1 on the last interval: exactly the last sample (tolerance 0).
      ILC_CHECK_ABS("t " << t << " component " << c, v[c], s[last][c], 0.0);
      exact_end += v[c] == s[last][c];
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
    LearnedSignals ls(T, N, kM, kN, 12);
    const int K = ls.num_samples();
    Samples s(static_cast<size_t>(K), std::vector<double>(kM + kN));
    for (int i = 0; i < K; ++i) {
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
    ls.finish();
    // Violations are counted and the first and worst reported once per pass (not one line each).
    int violations = 0, reads = 0;
    double worst_excess = 0.0;
    std::string first;
    for (int k = 0; k < 50000; ++k) {
      const double t = k % 10 == 0 ? ls.time(static_cast<int>(gen() % K))
                       : k % 10 == 1 ? uniform(gen, 0.0, 2 * T / N)  // the layer
                                     : uniform(gen, -0.1, T + 0.1);
      const std::vector<double> v = read(ls, t);
      const int i = interval_of(ls, t);
      for (int c = 0; c < kM + kN; ++c) {
        // The two samples of the interval holding t (found by search; at a node either
        // neighbouring interval gives that node's sample).
        double lo = s[i][c], hi = s[i][c];
        for (int j = i; j <= std::min(K - 1, i + 1); ++j)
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
  // Both samples within [-thetabar, thetabar] = [-20, 20]; at t >= T the read is at u = 1 of
  // the last interval and must be that sample, hence within the bound (tolerance 0). These two
  // numbers are a case where an unclamped a + 1 * (b - a) rounds to 20.000000000000004.
  const double bar = 20.0;
  LearnedSignals ls(1.0, 4, kM, kN);
  for (int i = 0; i < ls.num_samples(); ++i) {
    const double v = i == 4 ? bar : (i == 3 ? -14.778566331273037 : 0.0);
    ls.set(i, Vec::Constant(kM, v), Vec::Constant(kN, i == 4 ? 5.0 : 0.0));
  }
  ls.finish();
  for (double t : {1.0, 2.0}) {
    const std::vector<double> v = read(ls, t);
    for (int c = 0; c < kM; ++c)
      BOOST_CHECK_MESSAGE(v[c] == bar && std::abs(v[c]) <= bar,
                          "t " << t << " theta[" << c << "]: value " << std::setprecision(17) << v[c]
                               << ", expected the last sample " << bar
                               << " (tolerance 0; thetabar " << bar << ")");
  }
}

BOOST_AUTO_TEST_CASE(one_grid_interval_and_the_first_grid_step) {
  // N = 1: two nodes without the layer (the linear case of PCHIP), L + 2 with it; reads just
  // below h and in [h/2, h) use the interval that holds them (search, independent of the lookup).
  std::mt19937_64 gen(707);
  for (int L : {0, 1, 6}) {
    LearnedSignals ls(0.5, 1, kM, kN, L);
    BOOST_REQUIRE_EQUAL(ls.num_samples(), L + 2);
    const Samples s = fill_random(ls, gen, -3, 3);
    for (double t : {0.0, 0.5 * std::nextafter(0.5, 0.0), 0.25, 0.3, std::nextafter(0.5, 0.0), 0.5}) {
      const std::vector<double> v = read(ls, t);
      const int i = interval_of(ls, t);
      for (int c = 0; c < kM + kN; ++c) {
        const double lo = std::min(s[i][c], s[i + 1][c]), hi = std::max(s[i][c], s[i + 1][c]);
        BOOST_CHECK_MESSAGE(v[c] >= lo && v[c] <= hi, "L " << L << " t " << t << " component " << c
                                                           << ": " << v[c] << " outside [" << lo << ", " << hi << "]");
        if (L == 0)  // two nodes: the line through them, to rounding of the four cubic terms
          ILC_CHECK_ABS("L 0 t " << t << " component " << c, v[c],
                        s[0][c] + (s[1][c] - s[0][c]) * (t / 0.5), 8 * kEps * (std::abs(s[0][c]) + std::abs(s[1][c])));
      }
    }
  }
  BOOST_CHECK_THROW(LearnedSignals(1.0, 4, kM, kN, 61), std::invalid_argument);
  const LearnedSignals empty;
  Vec th(kM), d(kN);
  BOOST_CHECK_THROW(empty.interpolate(0.1, th, d), std::logic_error);
}
