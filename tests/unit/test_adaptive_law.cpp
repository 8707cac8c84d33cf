// The adaptive laws: saturation (9)-(10), dead zone (8), the projection inequalities (24), (26)
// and the algebra (23) of the proof, and the update and control laws (7), (11), (17)-(19).
#define BOOST_TEST_MODULE test_adaptive_law
#include <cmath>
#include <limits>
#include <random>

#include "ilc/control/adaptive_law.hpp"
#include "ilc/control/saturation.hpp"
#include "test_support.hpp"

using ilc::Mat;
using ilc::Vec;
using ilc_test::kEps;
using ilc_test::uniform;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec random_vec(std::mt19937_64& gen, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(gen, lo, hi);
  return v;
}

Mat random_mat(std::mt19937_64& gen, int r, int c, double lo, double hi) {
  Mat m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = uniform(gen, lo, hi);
  return m;
}

double sgn(double a) { return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0); }

}  // namespace

// ------------------------------------------------------------------ (9)-(10), (8)

BOOST_AUTO_TEST_CASE(saturation_values) {
  // sat picks one of a, abar, -abar: no arithmetic, so the checks are exact.
  BOOST_CHECK_EQUAL(ilc::sat(3.0, 2.0), 2.0);
  BOOST_CHECK_EQUAL(ilc::sat(-3.0, 2.0), -2.0);
  BOOST_CHECK_EQUAL(ilc::sat(1.5, 2.0), 1.5);
  BOOST_CHECK_EQUAL(ilc::sat(2.0, 2.0), 2.0);
  BOOST_CHECK_EQUAL(ilc::sat(-2.0, 2.0), -2.0);
  BOOST_CHECK_EQUAL(ilc::sat(0.0, 2.0), 0.0);
  BOOST_CHECK_EQUAL(ilc::sat(kInf, 2.0), 2.0);
  BOOST_CHECK_EQUAL(ilc::sat(-kInf, 2.0), -2.0);
  BOOST_CHECK_MESSAGE(std::isnan(ilc::sat(kNaN, 2.0)), "sat(NaN) = " << ilc::sat(kNaN, 2.0));
  std::mt19937_64 gen(301);
  for (int i = 0; i < 10000; ++i) {
    const double abar = uniform(gen, 0.01, 30), a = uniform(gen, -3 * abar, 3 * abar);
    const double expected = sgn(a) * std::min(std::abs(a), abar);  // (9) as printed
    BOOST_CHECK_MESSAGE(ilc::sat(a, abar) == expected, "draw " << i << ": sat(" << a << ", " << abar
                                                               << ") = " << ilc::sat(a, abar)
                                                               << ", expected " << expected
                                                               << ", tolerance 0");
  }
  // (10): componentwise on vectors.
  const Vec a{{-5.0, -1.0, 0.5, 7.0, kNaN}};
  Vec out(5);
  ilc::sat(a, 2.0, out);
  const double e[4] = {-2.0, -1.0, 0.5, 2.0};
  for (int i = 0; i < 4; ++i) BOOST_CHECK_EQUAL(out[i], e[i]);
  BOOST_CHECK(std::isnan(out[4]));
}

BOOST_AUTO_TEST_CASE(dead_zone_values) {
  const double phi = 0.0005;
  std::mt19937_64 gen(302);
  int inside_not_exact_zero = 0;
  for (int i = 0; i < 10000; ++i) {
    const double s = uniform(gen, -3 * phi, 3 * phi);
    const double dz = ilc::dead_zone(s, phi);
    if (std::abs(s) <= phi) {
      // Inside the layer s - phi (s/phi): one division and one product, each rounded by at most
      // eps/2 relative to |s| <= phi, so the result is within eps phi of the exact 0.
      ILC_CHECK_ABS("draw " << i << " s " << s << " dead zone inside", dz, 0.0, kEps * phi);
      if (dz != 0.0) ++inside_not_exact_zero;
    } else {
      // Outside, sat_1(s/phi) is exactly +-1, so both sides are the single rounding of s -+ phi.
      ILC_CHECK_ABS("draw " << i << " s " << s << " dead zone outside", dz, s - phi * sgn(s), 0.0);
    }
  }
  BOOST_TEST_MESSAGE("dead_zone: " << inside_not_exact_zero
                                   << " of the inside-layer draws are not exactly 0 (rounding)");
  // Continuity at +-phi: the value is 0 there, and |dead_zone| <= |s| - phi next to it.
  BOOST_CHECK_EQUAL(ilc::dead_zone(phi, phi), 0.0);
  BOOST_CHECK_EQUAL(ilc::dead_zone(-phi, phi), 0.0);
  for (double d : {1e-3, 1e-6, 1e-9}) {
    for (double sign : {1.0, -1.0}) {
      const double s_out = sign * phi * (1 + d), s_in = sign * phi * (1 - d);
      // Slope 1 outside, 0 inside: |value| <= phi d, plus an eps phi of rounding.
      ILC_CHECK_ABS("s = " << s_out, ilc::dead_zone(s_out, phi), sign * phi * d, kEps * phi * 2);
      ILC_CHECK_ABS("s = " << s_in, ilc::dead_zone(s_in, phi), 0.0, kEps * phi);
    }
  }
  BOOST_CHECK_MESSAGE(std::isnan(ilc::dead_zone(kNaN, phi)), "dead_zone(NaN) is not NaN");
  // boundary_layer is (8) and sat_1(s/phi) componentwise.
  const Vec s{{-2 * phi, -0.5 * phi, 0.0, 0.25 * phi, 4 * phi, kNaN}};
  Vec sp(6), ss(6);
  ilc::boundary_layer(s, phi, sp, ss);
  for (int j = 0; j < 5; ++j) {
    ILC_CHECK_ABS("boundary_layer s_phi[" << j << "]", sp[j], ilc::dead_zone(s[j], phi), 0.0);
    ILC_CHECK_ABS("boundary_layer sat[" << j << "]", ss[j], ilc::sat(s[j] / phi, 1.0), 0.0);
  }
  BOOST_CHECK(std::isnan(sp[5]) && std::isnan(ss[5]));
}

// ------------------------------------------------------- the proof's steps (23), (24), (26)

BOOST_AUTO_TEST_CASE(projection_inequality_24) {
  // [sat(a) - theta]^T [sat(a) - a] <= 0 whenever |theta_i| <= thetabar. Each term is a product
  // of a factor >= 0 and one <= 0 (or exactly 0), and a floating-point subtraction never flips
  // a sign, so the inequality holds exactly: tolerance 0.
  std::mt19937_64 gen(303);
  const double bar = 20.0;
  for (int i = 0; i < 20000; ++i) {
    const int m = 3;
    Vec a = random_vec(gen, m, -3 * bar, 3 * bar), th = random_vec(gen, m, -bar, bar);
    if (i % 10 == 0) th[i % m] = (i % 20 == 0) ? bar : -bar;  // theta on the bound
    Vec sa(m);
    ilc::sat(a, bar, sa);
    double sum = 0.0;
    for (int r = 0; r < m; ++r) {
      const double term = (sa[r] - th[r]) * (sa[r] - a[r]);
      BOOST_CHECK_MESSAGE(term <= 0.0, "draw " << i << " component " << r << ": term " << term
                                               << " > 0 (a " << a[r] << ", theta " << th[r]
                                               << "), tolerance 0");
      sum += term;
    }
    BOOST_CHECK_MESSAGE(sum <= 0.0, "draw " << i << ": (24) sum " << sum << " > 0, tolerance 0");
  }
}

BOOST_AUTO_TEST_CASE(projection_inequality_26) {
  // [d_m - sat(d*)] [d* - sat(d*)] <= 0 whenever 0 <= d_m <= dbar; exact, as for (24).
  std::mt19937_64 gen(304);
  const double dbar = 5.0;
  for (int i = 0; i < 20000; ++i) {
    const double dstar = uniform(gen, -2 * dbar, 3 * dbar);
    const double dm = i % 10 == 0 ? (i % 20 == 0 ? dbar : 0.0) : uniform(gen, 0.0, dbar);
    const double sd = ilc::sat(dstar, dbar);
    const double term = (dm - sd) * (dstar - sd);
    BOOST_CHECK_MESSAGE(term <= 0.0, "draw " << i << ": (26) term " << term << " > 0 (d* " << dstar
                                             << ", d_m " << dm << "), tolerance 0");
  }
}

BOOST_AUTO_TEST_CASE(proof_algebra_23_24_26) {
  std::mt19937_64 gen(305);
  const double bar = 20.0, dbar = 5.0;
  for (int i = 0; i < 5000; ++i) {
    const int n = 2, m = 3;
    const double gamma1 = uniform(gen, 0.1, 3), gamma2 = uniform(gen, 0.1, 3);
    Vec theta_prev(m), d_prev(n);
    ilc::sat(random_vec(gen, m, -1.5 * bar, 1.5 * bar), bar, theta_prev);  // stored sat(thetahat_{k-1})
    ilc::sat(random_vec(gen, n, -1.0, 1.5 * dbar), dbar, d_prev);           // stored sat(d*_{k-1})
    const Vec theta = random_vec(gen, m, -bar, bar);   // true parameters, |theta_i| <= thetabar
    const Vec dm = random_vec(gen, n, 0.0, dbar);      // disturbance bounds, 0 <= d_m <= dbar
    const Mat W = random_mat(gen, n, m, -20, 20);
    const Vec s = random_vec(gen, n, -1, 1);
    Vec thetahat(m), theta_k(m), dstar(n), dhat(n);
    ilc::parameter_update(theta_prev, W, s, gamma1, bar, thetahat, theta_k);
    ilc::disturbance_update(d_prev, s, gamma2, dbar, dstar, dhat);

    // (23): |a|^2 - |b|^2 = -2 (theta - theta_k)^T (theta_k - theta_{k-1}) - |theta_k - theta_{k-1}|^2
    //       <= 2 a^T (theta_k - theta_{k-1}),  a = theta_k - theta, b = theta_{k-1} - theta.
    const Vec a = theta_k - theta, b = theta_prev - theta, dth = theta_k - theta_prev;
    const double lhs23 = a.squaredNorm() - b.squaredNorm();
    const double mid23 = -2.0 * (theta - theta_k).dot(dth) - dth.squaredNorm();
    // Sums of a few products of values up to ~60: rounding ~ eps times the squares' size.
    const double scale = 1.0 + a.squaredNorm() + b.squaredNorm() + dth.squaredNorm();
    ILC_CHECK_ABS("draw " << i << " (23) identity", lhs23, mid23, 64 * kEps * scale);
    BOOST_CHECK_MESSAGE(lhs23 <= 2.0 * a.dot(dth) + 64 * kEps * scale,
                        "draw " << i << ": (23) inequality " << lhs23 << " > " << 2.0 * a.dot(dth)
                                << " + tolerance " << 64 * kEps * scale);

    // (24), with (18): 1/gamma1 [a^T (theta_k - theta_{k-1}) + gamma1 s^T W a]
    //                = 1/gamma1 [sat(thetahat_k) - theta]^T [sat(thetahat_k) - thetahat_k] <= 0.
    const double lhs24 = (a.dot(dth) + gamma1 * s.dot(W * a)) / gamma1;
    const double rhs24 = (theta_k - theta).dot(theta_k - thetahat) / gamma1;
    const double scale24 = (1.0 + a.norm() * (dth.norm() + gamma1 * (W.transpose() * s).norm())) / gamma1;
    ILC_CHECK_ABS("draw " << i << " (24) equality", lhs24, rhs24, 64 * kEps * scale24);
    BOOST_CHECK_MESSAGE(rhs24 <= 0.0, "draw " << i << ": (24) right side " << rhs24 << " > 0");
    // The whole chain of (24): 1/(2 gamma1) (|a|^2 - |b|^2) + s^T W a <= 0.
    BOOST_CHECK_MESSAGE(lhs23 / (2 * gamma1) + s.dot(W * a) <= 64 * kEps * (scale / gamma1 + scale24),
                        "draw " << i << ": (24) chain " << lhs23 / (2 * gamma1) + s.dot(W * a) << " > 0");

    // (26), with (19): per joint, with dt_k = d_m - dhat_k, dt_{k-1} = d_m - dhat_{k-1}:
    // 1/(2 gamma2) (dt_k^2 - dt_{k-1}^2) + |s| dt_k
    //   <= 1/gamma2 [dt_k (dhat_{k-1} - dhat_k) + gamma2 |s| dt_k]
    //   =  1/gamma2 [d_m - sat(d*)] [d* - sat(d*)] <= 0.
    for (int j = 0; j < n; ++j) {
      const double dtk = dm[j] - dhat[j], dtp = dm[j] - d_prev[j];
      const double first = (dtk * dtk - dtp * dtp) / (2 * gamma2) + std::abs(s[j]) * dtk;
      const double middle = (dtk * (d_prev[j] - dhat[j]) + gamma2 * std::abs(s[j]) * dtk) / gamma2;
      const double last = (dm[j] - dhat[j]) * (dstar[j] - dhat[j]) / gamma2;
      const double sc = 64 * kEps * (1.0 + dtk * dtk + dtp * dtp + std::abs(s[j]) * std::abs(dtk)) / gamma2;
      BOOST_CHECK_MESSAGE(first <= middle + sc, "draw " << i << " joint " << j << ": (26) first "
                                                        << first << " > middle " << middle
                                                        << " + tolerance " << sc);
      ILC_CHECK_ABS("draw " << i << " joint " << j << " (26) equality", middle, last, sc);
      BOOST_CHECK_MESSAGE(last <= 0.0, "draw " << i << " joint " << j << ": (26) last " << last << " > 0");
    }
  }
}

// ------------------------------------------------------ update and control laws, by hand

BOOST_AUTO_TEST_CASE(laws_hand_computed_small_example) {
  // Every number below is exactly representable and every intermediate too: tolerance 0.
  const Mat W = (Mat(2, 3) << 1, 2, 3, 4, 5, 6).finished();
  const Vec s_phi{{0.5, -1.0}};
  // (18): W^T s = [0.5 - 4, 1 - 5, 1.5 - 6] = [-3.5, -4, -4.5]; thetahat = prev - 2 W^T s.
  const Vec theta_prev{{1.0, 2.0, 19.5}};
  Vec thetahat(3), theta(3);
  ilc::parameter_update(theta_prev, W, s_phi, 2.0, 20.0, thetahat, theta);
  const double th_e[3] = {8.0, 10.0, 28.5}, t_e[3] = {8.0, 10.0, 20.0};
  for (int i = 0; i < 3; ++i) {
    ILC_CHECK_ABS("thetahat[" << i << "]", thetahat[i], th_e[i], 0.0);
    ILC_CHECK_ABS("theta[" << i << "]", theta[i], t_e[i], 0.0);
  }
  // (19): d* = prev + 0.5 |s| = [0.25 + 0.25, 4.75 + 0.5]; dhat = sat_5(d*).
  Vec dstar(2), dhat(2);
  ilc::disturbance_update(Vec{{0.25, 4.75}}, s_phi, 0.5, 5.0, dstar, dhat);
  ILC_CHECK_ABS("dstar[0]", dstar[0], 0.5, 0.0);
  ILC_CHECK_ABS("dstar[1]", dstar[1], 5.25, 0.0);
  ILC_CHECK_ABS("dhat[0]", dhat[0], 0.5, 0.0);
  ILC_CHECK_ABS("dhat[1]", dhat[1], 5.0, 0.0);
  // (17): tau = -5 s_phi + W [1, 0, -1] - diag([0.5, 2]) [1, -1] = [-2.5 - 2 - 0.5, 5 - 2 + 2].
  Vec tau(2);
  ilc::control_law(s_phi, W, Vec{{1.0, 0.0, -1.0}}, Vec{{0.5, 2.0}}, Vec{{1.0, -1.0}}, 5.0, tau);
  ILC_CHECK_ABS("tau[0]", tau[0], -5.0, 0.0);
  ILC_CHECK_ABS("tau[1]", tau[1], 5.0, 0.0);
  // (7) and (11): z = q - q_r, dz = q' - q_r', s = dz + alpha z; v = q_r' - alpha z, v' = q_r'' - alpha dz.
  Vec z(2), dz(2), s(2), v(2), dv(2);
  ilc::sliding_variable(Vec{{1.5, -0.25}}, Vec{{2.0, 1.0}}, Vec{{1.0, 0.25}}, Vec{{0.5, 1.5}}, 4.0,
                        z, dz, s);
  ILC_CHECK_ABS("z[0]", z[0], 0.5, 0.0);
  ILC_CHECK_ABS("z[1]", z[1], -0.5, 0.0);
  ILC_CHECK_ABS("dz[0]", dz[0], 1.5, 0.0);
  ILC_CHECK_ABS("dz[1]", dz[1], -0.5, 0.0);
  ILC_CHECK_ABS("s[0]", s[0], 3.5, 0.0);
  ILC_CHECK_ABS("s[1]", s[1], -2.5, 0.0);
  ilc::reference_velocity(Vec{{0.5, 1.5}}, Vec{{-1.0, 2.0}}, z, dz, 4.0, v, dv);
  ILC_CHECK_ABS("v[0]", v[0], -1.5, 0.0);
  ILC_CHECK_ABS("v[1]", v[1], 3.5, 0.0);
  ILC_CHECK_ABS("dv[0]", dv[0], -7.0, 0.0);
  ILC_CHECK_ABS("dv[1]", dv[1], 4.0, 0.0);
}

BOOST_AUTO_TEST_CASE(laws_match_explicit_loops_on_random_data) {
  std::mt19937_64 gen(306);
  for (int i = 0; i < 5000; ++i) {
    const int n = 1 + static_cast<int>(gen() % 4), m = 1 + static_cast<int>(gen() % 5);
    const Mat W = random_mat(gen, n, m, -30, 30);
    const Vec s_phi = random_vec(gen, n, -0.2, 0.2), sat_s = random_vec(gen, n, -1, 1);
    const Vec theta_prev = random_vec(gen, m, -20, 20), d_prev = random_vec(gen, n, -5, 5);
    const double gamma1 = uniform(gen, 0.1, 3), gamma2 = uniform(gen, 0.1, 3), mu = uniform(gen, 0, 10);
    const double bar = 20, dbar = 5;
    Vec thetahat(m), theta(m), dstar(n), dhat(n), tau(n);
    ilc::parameter_update(theta_prev, W, s_phi, gamma1, bar, thetahat, theta);
    ilc::disturbance_update(d_prev, s_phi, gamma2, dbar, dstar, dhat);
    ilc::control_law(s_phi, W, theta, dhat, sat_s, mu, tau);
    // Loops sum the same products possibly in another order: within ~n eps of the sum of
    // |terms| (<= ~30 * 0.2 * 4 + 20); 64 eps of that scale is ample and far below any error.
    for (int r = 0; r < m; ++r) {
      double wts = 0, sc = std::abs(theta_prev[r]);
      for (int j = 0; j < n; ++j) wts += W(j, r) * s_phi[j], sc += gamma1 * std::abs(W(j, r) * s_phi[j]);
      const double th_e = theta_prev[r] - gamma1 * wts;
      ILC_CHECK_ABS("draw " << i << " thetahat[" << r << "]", thetahat[r], th_e, 64 * kEps * sc);
      ILC_CHECK_ABS("draw " << i << " theta[" << r << "]", theta[r], ilc::sat(th_e, bar), 64 * kEps * sc);
    }
    for (int j = 0; j < n; ++j) {
      const double ds_e = d_prev[j] + gamma2 * std::abs(s_phi[j]);
      ILC_CHECK_MIXED("draw " << i << " dstar[" << j << "]", dstar[j], ds_e, 4 * kEps);
      ILC_CHECK_MIXED("draw " << i << " dhat[" << j << "]", dhat[j], ilc::sat(ds_e, dbar), 4 * kEps);
      double wt = 0, sc = mu * std::abs(s_phi[j]) + std::abs(dhat[j] * sat_s[j]);
      for (int r = 0; r < m; ++r) wt += W(j, r) * theta[r], sc += std::abs(W(j, r) * theta[r]);
      const double tau_e = -mu * s_phi[j] + wt - dhat[j] * sat_s[j];
      ILC_CHECK_ABS("draw " << i << " tau[" << j << "]", tau[j], tau_e, 64 * kEps * sc);
    }
  }
}
