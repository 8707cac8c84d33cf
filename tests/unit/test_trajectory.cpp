// Trajectories: chi and the desired error trajectory (3)-(6) with Remark 1, the rectified
// reference (49)-(52), joint references and the paper's schedule (46)-(47).
#define BOOST_TEST_MODULE test_trajectory
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "ilc/trajectory/desired_error.hpp"
#include "ilc/trajectory/rectified_reference.hpp"
#include "ilc/trajectory/reference.hpp"
#include "test_support.hpp"

using ilc::Vec;
using ilc_test::kEps;
using ilc_test::uniform;

namespace {

constexpr double kTh = 0.6;  // t_h of Section V
constexpr double kT = 4.0;   // T of Section V
constexpr double kH = 1e-6;  // finite-difference step

// Tolerance of a central difference (f(t+h) - f(t-h)) / 2h against the exact derivative:
// rounding of the two evaluations, each within ~2 eps of `scale` (the sum of the magnitudes of
// the terms that make up f, which may cancel), divided by 2h, twice over for margin; plus twice
// the truncation bound h^2/6 |f'''|.
double fd_tolerance(double scale, double h, double bound3) {
  return 4 * kEps * scale / h + 2 * h * h / 6 * bound3;
}

// 3-point Gauss-Legendre on [a, b] in `panels` panels: exact for polynomials of degree <= 5,
// so for chi (a quintic on [0, t_h)) it is exact up to rounding.
template <class F>
double gauss3(F f, double a, double b, int panels) {
  const double x = std::sqrt(3.0 / 5.0);
  double sum = 0.0;
  const double w = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double m = a + (p + 0.5) * w, r = 0.5 * w;
    sum += r * (5.0 / 9.0 * f(m - r * x) + 8.0 / 9.0 * f(m) + 5.0 / 9.0 * f(m + r * x));
  }
  return sum;
}

Vec random_vec(std::mt19937_64& gen, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(gen, lo, hi);
  return v;
}

}  // namespace

// ---------------------------------------------------------------- chi

BOOST_AUTO_TEST_CASE(chi_boundary_values) {
  for (double th : {kTh, 0.25, 1.7}) {
    const ilc::Chi c0 = ilc::chi(0.0, th);
    // At u = 1 the polynomial is 10 - 15 + 6 = 1 and the derivatives' sums cancel exactly in
    // floating point (integers times 1); a couple of eps covers the division by t_h.
    const double tol = 4 * kEps;
    ILC_CHECK_ABS("t_h " << th << " chi(0)", c0.value, 1.0, tol);
    ILC_CHECK_ABS("t_h " << th << " chi'(0)", c0.dot, 0.0, tol / th);
    ILC_CHECK_ABS("t_h " << th << " chi''(0)", c0.ddot, 0.0, tol / (th * th));
    ILC_CHECK_ABS("t_h " << th << " X(0)", c0.integral, 0.0, tol * th);
    const ilc::Chi ch = ilc::chi(th, th);
    ILC_CHECK_ABS("t_h " << th << " chi(t_h)", ch.value, 0.0, 0.0);  // exactly 0 on [t_h, T]
    ILC_CHECK_ABS("t_h " << th << " chi'(t_h)", ch.dot, 0.0, 0.0);
    ILC_CHECK_ABS("t_h " << th << " chi''(t_h)", ch.ddot, 0.0, 0.0);
    // X(t_h) = t_h int_0^1 (10u^3 - 15u^4 + 6u^5) du = t_h (5/2 - 3 + 1) = t_h / 2.
    ILC_CHECK_ABS("t_h " << th << " X(t_h)", ch.integral, 0.5 * th, tol * th);
    // Left limits at t_h: chi ~ 10 u^3, chi' ~ -30 u^2 / t_h, chi'' ~ 60 u / t_h^2 with
    // u = delta / t_h, so all three vanish as delta -> 0 (C2 join); bound by twice the leading term.
    for (double delta : {1e-3, 1e-5, 1e-7}) {
      const ilc::Chi cl = ilc::chi(th - delta, th);
      const double u = delta / th;
      ILC_CHECK_ABS("t_h " << th << " chi(t_h - " << delta << ")", cl.value, 0.0, 20 * u * u * u);
      ILC_CHECK_ABS("t_h " << th << " chi'(t_h - " << delta << ")", cl.dot, 0.0, 60 * u * u / th);
      ILC_CHECK_ABS("t_h " << th << " chi''(t_h - " << delta << ")", cl.ddot, 0.0,
                    120 * u / (th * th));
    }
  }
}

BOOST_AUTO_TEST_CASE(chi_derivatives_match_finite_differences) {
  std::mt19937_64 gen(201);
  const double h = 1e-5;  // balances rounding (~eps 200 / h) and truncation (~h^2 3e3) for chi
  // |chi'''| <= 60 / t_h^3, |chi''''| <= 360 / t_h^4, |X'''| = |chi''| <= 6 / t_h^2 (closed forms).
  const double b3 = 60 / std::pow(kTh, 3), b4 = 360 / std::pow(kTh, 4), bx = 6 / (kTh * kTh);
  // Rounding scales, the sums of the terms' magnitudes: chi <= 10 + 15 + 6, chi' <= (30 + 60 +
  // 30) / t_h, X <= t_h (1/2 + 5/2 + 3 + 1).
  const double sv = 31, sd = 120 / kTh, sx = 7 * kTh;
  for (int i = 0; i < 1000; ++i) {
    const double t = uniform(gen, h, kTh - h);  // stay on the quintic piece
    const ilc::Chi c = ilc::chi(t, kTh), cp = ilc::chi(t + h, kTh), cm = ilc::chi(t - h, kTh);
    ILC_CHECK_ABS("t " << t << " chi'", c.dot, (cp.value - cm.value) / (2 * h), fd_tolerance(sv, h, b3));
    ILC_CHECK_ABS("t " << t << " chi''", c.ddot, (cp.dot - cm.dot) / (2 * h), fd_tolerance(sd, h, b4));
    ILC_CHECK_ABS("t " << t << " X' = chi", c.value, (cp.integral - cm.integral) / (2 * h),
                  fd_tolerance(sx, h, bx));
  }
}

BOOST_AUTO_TEST_CASE(chi_integral_matches_quadrature) {
  std::mt19937_64 gen(202);
  auto f = [](double s) { return ilc::chi(s, kTh).value; };
  for (int i = 0; i < 500; ++i) {
    const double t = uniform(gen, 0.0, kT);
    // Split at t_h: each piece is a polynomial of degree <= 5, integrated exactly by Gauss3, so
    // the only error is rounding of ~50 terms of size <= t_h: 1e-14 is ~100 eps of margin.
    const double exact = t < kTh ? gauss3(f, 0.0, t, 4) : gauss3(f, 0.0, kTh, 4) + gauss3(f, kTh, t, 4);
    ILC_CHECK_ABS("t " << t << " X(t)", ilc::chi(t, kTh).integral, exact, 1e-14);
  }
}

// ------------------------------------------------------ desired error trajectory (3)-(6)

BOOST_AUTO_TEST_CASE(desired_error_characteristics) {
  std::mt19937_64 gen(203);
  const int n = 3;
  Vec qs(n), dqs(n), ddqs(n);
  for (int c = 0; c < 200; ++c) {
    const Vec e0 = random_vec(gen, n, -0.5, 0.5), de0 = random_vec(gen, n, -2, 2);
    const ilc::DesiredErrorTrajectory d(kTh, e0, de0);
    // (a) chi(0) = 1, chi'(0) = 0, X(0) = 0, each exact up to an eps or two.
    d.eval(0.0, qs, dqs, ddqs);
    for (int j = 0; j < n; ++j) {
      ILC_CHECK_ABS("case " << c << " joint " << j << " qs(0) = e0", qs[j], e0[j], 4 * kEps);
      ILC_CHECK_ABS("case " << c << " joint " << j << " dqs(0) = de0", dqs[j], de0[j], 4 * kEps);
    }
    // (b) zero on [t_h, T], including t_h itself: chi = chi' = chi'' = 0 there, exactly.
    for (int i = 0; i < 50; ++i) {
      const double t = i == 0 ? kTh : uniform(gen, kTh, kT);
      d.eval(t, qs, dqs, ddqs);
      for (int j = 0; j < n; ++j) {
        ILC_CHECK_ABS("case " << c << " t " << t << " qs", qs[j], 0.0, 0.0);
        ILC_CHECK_ABS("case " << c << " t " << t << " dqs", dqs[j], 0.0, 0.0);
        ILC_CHECK_ABS("case " << c << " t " << t << " ddqs", ddqs[j], 0.0, 0.0);
      }
    }
    // (c) continuity (C2) at t_h: near t_h, u = delta / t_h, X ~ t_h / 2 and
    //   qs ~ (e0 + de0 t_h/2) 10 u^3, dqs ~ -(e0 + de0 t_h/2) 30 u^2 / t_h,
    //   ddqs ~ (e0 + de0 t_h/2) 60 u / t_h^2, so the left limits are 0 = the values at t_h.
    //   Bound: twice the leading term (|e0| + |de0| t_h/2) plus rounding.
    for (double delta : {1e-4, 1e-6}) {
      d.eval(kTh - delta, qs, dqs, ddqs);
      const double u = delta / kTh;
      for (int j = 0; j < n; ++j) {
        const double a = std::abs(e0[j]) + std::abs(de0[j]) * kTh / 2;
        ILC_CHECK_ABS("case " << c << " joint " << j << " qs(t_h-" << delta << ")", qs[j], 0.0,
                      2 * a * 10 * u * u * u + kEps);
        ILC_CHECK_ABS("case " << c << " joint " << j << " dqs(t_h-" << delta << ")", dqs[j], 0.0,
                      2 * a * 30 * u * u / kTh + kEps);
        ILC_CHECK_ABS("case " << c << " joint " << j << " ddqs(t_h-" << delta << ")", ddqs[j],
                      0.0, 2 * a * 60 * u / (kTh * kTh) + kEps);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(desired_error_derivatives_match_finite_differences) {
  std::mt19937_64 gen(204);
  const int n = 2;
  Vec qs(n), dqs(n), ddqs(n), qp(n), dqp(n), ddqp(n), qm(n), dqm(n), ddqm(n);
  for (int c = 0; c < 1000; ++c) {
    const Vec e0 = random_vec(gen, n, -0.5, 0.5), de0 = random_vec(gen, n, -2, 2);
    const ilc::DesiredErrorTrajectory d(kTh, e0, de0);
    double t = uniform(gen, kH, kT - kH);
    if (std::abs(t - kTh) < 2 * kH) t += 4 * kH;  // keep the stencil on one side of the join
    d.eval(t, qs, dqs, ddqs);
    d.eval(t + kH, qp, dqp, ddqp);
    d.eval(t - kH, qm, dqm, ddqm);
    // The error trajectory is chi, chi', chi'', X times O(|e0| + |de0|): FD rounding
    // ~ eps |qs| / h ~ 1e-10 and truncation h^2/6 |qs''''| ~ 1e-12 * 360 / t_h^4 ~ 5e-10, each
    // times (1 + |e0| + |de0|); 1e-7 of that scale leaves two orders of margin.
    for (int j = 0; j < n; ++j) {
      const double tol = 1e-7 * (1.0 + std::abs(e0[j]) + std::abs(de0[j]));
      ILC_CHECK_ABS("case " << c << " t " << t << " joint " << j << " dqs = qs'", dqs[j],
                    (qp[j] - qm[j]) / (2 * kH), tol);
      ILC_CHECK_ABS("case " << c << " t " << t << " joint " << j << " ddqs = dqs'", ddqs[j],
                    (dqp[j] - dqm[j]) / (2 * kH), tol);
    }
  }
}

// ------------------------------------------------------- joint references and (46)-(47)

BOOST_AUTO_TEST_CASE(polynomial_reference_closed_form_and_fd) {
  std::mt19937_64 gen(205);
  for (int c = 0; c < 500; ++c) {
    ilc::JointReference r;
    r.kind = ilc::JointReference::Kind::kPolynomial;
    const int deg = static_cast<int>(gen() % 6);  // 0..5
    for (int i = 0; i <= deg; ++i) r.coefficients.push_back(uniform(gen, -2, 2));
    const double t = uniform(gen, kH, kT);
    double q, dq, ddq;
    r.eval(t, q, dq, ddq);
    // Power sums of the closed form, and |q'''| <= sum |c_i| i(i-1)(i-2) t^(i-3).
    double qe = 0, dqe = 0, ddqe = 0, b3 = 0, b4 = 0, s0 = 0, s1 = 0, s2 = 0;
    for (int i = 0; i <= deg; ++i) {
      const double ci = r.coefficients[static_cast<size_t>(i)];
      qe += ci * std::pow(t, i);
      s0 += std::abs(ci) * std::pow(t, i);
      if (i >= 1) dqe += i * ci * std::pow(t, i - 1), s1 += i * std::abs(ci) * std::pow(t, i - 1);
      if (i >= 2)
        ddqe += i * (i - 1) * ci * std::pow(t, i - 2), s2 += i * (i - 1) * std::abs(ci) * std::pow(t, i - 2);
      if (i >= 3) b3 += std::abs(ci) * i * (i - 1) * (i - 2) * std::pow(t + kH, i - 3);
      if (i >= 4) b4 += std::abs(ci) * i * (i - 1) * (i - 2) * (i - 3) * std::pow(t + kH, i - 4);
    }
    // Horner vs power sum: both within ~deg eps of the sum of |terms| of each derivative.
    ILC_CHECK_ABS("case " << c << " q", q, qe, 64 * kEps * (1.0 + s0));
    ILC_CHECK_ABS("case " << c << " dq", dq, dqe, 64 * kEps * (1.0 + s1));
    ILC_CHECK_ABS("case " << c << " ddq", ddq, ddqe, 64 * kEps * (1.0 + s2));
    double qp, dqp, ddqp, qm, dqm, ddqm;
    r.eval(t + kH, qp, dqp, ddqp);
    r.eval(t - kH, qm, dqm, ddqm);
    ILC_CHECK_ABS("case " << c << " dq vs FD", dq, (qp - qm) / (2 * kH), fd_tolerance(s0, kH, b3));
    ILC_CHECK_ABS("case " << c << " ddq vs FD", ddq, (dqp - dqm) / (2 * kH), fd_tolerance(s1, kH, b4));
  }
  ilc::JointReference empty;  // no coefficients: the zero polynomial
  double q = 1, dq = 1, ddq = 1;
  empty.eval(1.3, q, dq, ddq);
  BOOST_CHECK_EQUAL(q, 0.0);
  BOOST_CHECK_EQUAL(dq, 0.0);
  BOOST_CHECK_EQUAL(ddq, 0.0);
}

BOOST_AUTO_TEST_CASE(sinusoid_reference_closed_form_and_fd) {
  std::mt19937_64 gen(206);
  for (int c = 0; c < 500; ++c) {
    ilc::JointReference r;
    r.kind = ilc::JointReference::Kind::kSinusoid;
    r.offset = uniform(gen, -1, 1);
    r.amplitude = uniform(gen, -2, 2);
    r.omega = uniform(gen, 0.1, 5);
    r.phase = uniform(gen, -M_PI, M_PI);
    r.use_sin = c % 2 == 1;
    const double t = uniform(gen, 0.0, kT);
    double q, dq, ddq;
    r.eval(t, q, dq, ddq);
    const double a = r.omega * t + r.phase, A = r.amplitude, w = r.omega;
    const double f = r.use_sin ? std::sin(a) : std::cos(a);
    const double df = r.use_sin ? std::cos(a) : -std::sin(a);
    // Same closed form, a handful of roundings of values up to |A| w^2 ~ 50: 64 eps mixed.
    const double tol = 64 * kEps;
    ILC_CHECK_MIXED("case " << c << " q", q, r.offset + A * f, tol);
    ILC_CHECK_MIXED("case " << c << " dq", dq, A * w * df, tol);
    ILC_CHECK_MIXED("case " << c << " ddq", ddq, -A * w * w * f, tol);
    double qp, dqp, ddqp, qm, dqm, ddqm;
    r.eval(t + kH, qp, dqp, ddqp);
    r.eval(t - kH, qm, dqm, ddqm);
    const double b3 = std::abs(A) * w * w * w, b4 = b3 * w;  // |f'''|, |f''''| bounds
    // Rounding scales: the argument w t + phase carries eps (|w t| + |phase|), times |A| (|A| w).
    const double arg = 1.0 + std::abs(w * t) + std::abs(r.phase);
    const double s0 = std::abs(r.offset) + std::abs(A) * arg, s1 = std::abs(A) * w * arg;
    ILC_CHECK_ABS("case " << c << " dq vs FD", dq, (qp - qm) / (2 * kH), fd_tolerance(s0, kH, b3));
    ILC_CHECK_ABS("case " << c << " ddq vs FD", ddq, (dqp - dqm) / (2 * kH), fd_tolerance(s1, kH, b4));
  }
}

BOOST_AUTO_TEST_CASE(paper_schedule_alternates_and_matches_46_47) {
  const ilc::ReferenceSchedule s = ilc::paper_reference_schedule();
  BOOST_CHECK(s.kind == ilc::ReferenceSchedule::Kind::kAlternating);
  BOOST_REQUIRE_EQUAL(s.sets.size(), 2u);
  std::mt19937_64 gen(207);
  Vec q(2), dq(2), ddq(2);
  const double pi = std::acos(-1.0);
  // Closed forms evaluated independently: a few roundings of values up to pi^2/2 ~ 5: 64 eps mixed.
  const double tol = 64 * kEps;
  for (int k = 0; k < 10; ++k) {
    const ilc::ReferenceSet& set = s.set_for(k);
    BOOST_REQUIRE_EQUAL(set.size(), 2u);
    for (int i = 0; i < 50; ++i) {
      const double t = i == 0 ? 0.0 : (i == 1 ? kT : uniform(gen, 0.0, kT));
      ilc::eval_reference(set, t, q, dq, ddq);
      double e[2][3];
      if (k % 2 == 0) {  // (46)-(47), even k: q1d = 0.5 cos(pi t), q2d = cos(2t)
        e[0][0] = 0.5 * std::cos(pi * t);
        e[0][1] = -0.5 * pi * std::sin(pi * t);
        e[0][2] = -0.5 * pi * pi * std::cos(pi * t);
        e[1][0] = std::cos(2 * t);
        e[1][1] = -2 * std::sin(2 * t);
        e[1][2] = -4 * std::cos(2 * t);
      } else {  // odd k: q1d = 1.2 + t^2/10 - 2t/5, q2d = 1 + 2t/5 - t^2/10
        e[0][0] = 1.2 + t * t / 10 - 2 * t / 5;
        e[0][1] = t / 5 - 2.0 / 5;
        e[0][2] = 1.0 / 5;
        e[1][0] = 1 + 2 * t / 5 - t * t / 10;
        e[1][1] = 2.0 / 5 - t / 5;
        e[1][2] = -1.0 / 5;
      }
      for (int j = 0; j < 2; ++j) {
        ILC_CHECK_MIXED("k " << k << " t " << t << " q" << j + 1 << "d", q[j], e[j][0], tol);
        ILC_CHECK_MIXED("k " << k << " t " << t << " dq" << j + 1 << "d", dq[j], e[j][1], tol);
        ILC_CHECK_MIXED("k " << k << " t " << t << " ddq" << j + 1 << "d", ddq[j], e[j][2], tol);
      }
    }
  }
}

// ------------------------------------------------------------ rectified reference (49)-(52)

namespace {

// p(t), p'(t), p''(t) of the quintic sum_i A_i t^i, and the scales of their terms,
// sum_i |A_i| t^i, sum_i i |A_i| t^(i-1), sum_i i (i-1) |A_i| t^(i-2) (the rounding scale of each).
struct Quintic {
  double p = 0, dp = 0, ddp = 0, s0 = 0, s1 = 0, s2 = 0;
};
Quintic quintic_at(const std::vector<double>& a, double t) {
  Quintic r;
  for (int i = 0; i < 6; ++i) {
    const double ai = a[static_cast<size_t>(i)];
    r.p += ai * std::pow(t, i);
    r.s0 += std::abs(ai) * std::pow(t, i);
    if (i >= 1) {
      r.dp += i * ai * std::pow(t, i - 1);
      r.s1 += i * std::abs(ai) * std::pow(t, i - 1);
    }
    if (i >= 2) {
      r.ddp += i * (i - 1) * ai * std::pow(t, i - 2);
      r.s2 += i * (i - 1) * std::abs(ai) * std::pow(t, i - 2);
    }
  }
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rectified_reference_boundary_conditions) {
  const ilc::ReferenceSchedule sched = ilc::paper_reference_schedule();
  std::mt19937_64 gen(208);
  Vec qr(2), dqr(2), ddqr(2), qd(2), dqd(2), ddqd(2);
  for (int c = 0; c < 400; ++c) {
    const ilc::ReferenceSet& set = sched.set_for(c);
    const double th = c % 4 < 2 ? kTh : uniform(gen, 0.2, 1.5);
    // Half the cases inside the paper's ranges of (45), half far from the reference.
    const Vec q0 = c % 3 == 0 ? random_vec(gen, 2, -1.5, 1.5)
                              : Vec{{0.8 + 0.1 * uniform(gen, 0, 1), 0.82 + 0.1 * uniform(gen, 0, 1)}};
    const Vec dq0 = c % 3 == 0 ? random_vec(gen, 2, -2, 2)
                               : Vec{{0.05 + 0.05 * uniform(gen, 0, 1), 0.05 * uniform(gen, 0, 1)}};
    const ilc::RectifiedReference rr(set, th, q0, dq0);

    // q_r(0) = q0, q_r'(0) = dq0, q_r''(0) = 2 A2 = 0: Horner at t = 0 returns A0, A1, 2 A2.
    rr.eval(0.0, qr, dqr, ddqr);
    for (int j = 0; j < 2; ++j) {
      ILC_CHECK_ABS("case " << c << " joint " << j << " q_r(0)", qr[j], q0[j], 0.0);
      ILC_CHECK_ABS("case " << c << " joint " << j << " q_r'(0)", dqr[j], dq0[j], 0.0);
      ILC_CHECK_ABS("case " << c << " joint " << j << " q_r''(0)", ddqr[j], 0.0, 0.0);
    }

    ilc::eval_reference(set, th, qd, dqd, ddqd);
    for (int j = 0; j < 2; ++j) {
      const std::vector<double>& a = rr.coefficients(j);
      BOOST_REQUIRE_EQUAL(a.size(), 6u);
      // (51): A0 = q(0), A1 = q'(0), A2 = 0, exactly.
      BOOST_CHECK_EQUAL(a[0], q0[j]);
      BOOST_CHECK_EQUAL(a[1], dq0[j]);
      BOOST_CHECK_EQUAL(a[2], 0.0);
      // A3..A5 solve [h^3 h^4 h^5; 3h^2 4h^3 5h^4; 6h 12h^2 20h^3] A = [rho1, rho2, rho3]
      // (the three conditions at t_h); an independent LU solve agrees to the system's
      // conditioning (~1e3 for these t_h) times eps, so 1e-11 relative to max |A_i|.
      Eigen::Matrix3d S;
      const double h = th;
      S << std::pow(h, 3), std::pow(h, 4), std::pow(h, 5), 3 * h * h, 4 * std::pow(h, 3),
          5 * std::pow(h, 4), 6 * h, 12 * h * h, 20 * std::pow(h, 3);
      const Eigen::Vector3d rho(qd[j] - dq0[j] * h - q0[j], dqd[j] - dq0[j], ddqd[j]);
      const Eigen::Vector3d A = S.fullPivLu().solve(rho);
      const double amax = A.cwiseAbs().maxCoeff();
      for (int i = 0; i < 3; ++i)
        ILC_CHECK_ABS("case " << c << " joint " << j << " A" << i + 3, a[static_cast<size_t>(i + 3)],
                      A[i], 1e-11 * (1.0 + amax));
      // Left limit at t_h = the quintic at t_h (from the coefficients) vs q_d, q_d', q_d''(t_h):
      // the terms A_i t_h^i cancel, so the rounding is ~eps times their sum: 1e-13 of that.
      const Quintic e = quintic_at(a, th);
      ILC_CHECK_ABS("case " << c << " joint " << j << " q_r(t_h-)", e.p, qd[j], 1e-13 * (1.0 + e.s0));
      ILC_CHECK_ABS("case " << c << " joint " << j << " q_r'(t_h-)", e.dp, dqd[j], 1e-13 * (1.0 + e.s1));
      ILC_CHECK_ABS("case " << c << " joint " << j << " q_r''(t_h-)", e.ddp, ddqd[j], 1e-13 * (1.0 + e.s2));
    }

    // eval on [0, t_h) is the quintic of coefficients(); on [t_h, T] it is q_d itself (exactly).
    for (int i = 0; i < 20; ++i) {
      const double t = uniform(gen, 0.0, th);
      rr.eval(t, qr, dqr, ddqr);
      for (int j = 0; j < 2; ++j) {
        const Quintic e = quintic_at(rr.coefficients(j), t);
        // Horner vs power sum of the same quintic: rounding ~ eps of the terms' sum.
        ILC_CHECK_ABS("case " << c << " t " << t << " joint " << j << " q_r", qr[j], e.p, 1e-13 * (1 + e.s0));
        ILC_CHECK_ABS("case " << c << " t " << t << " joint " << j << " q_r'", dqr[j], e.dp, 1e-13 * (1 + e.s1));
        ILC_CHECK_ABS("case " << c << " t " << t << " joint " << j << " q_r''", ddqr[j], e.ddp, 1e-13 * (1 + e.s2));
      }
      const double t2 = i == 0 ? th : uniform(gen, th, kT);
      rr.eval(t2, qr, dqr, ddqr);
      ilc::eval_reference(set, t2, qd, dqd, ddqd);
      for (int j = 0; j < 2; ++j) {
        ILC_CHECK_ABS("case " << c << " t " << t2 << " joint " << j << " q_r = q_d", qr[j], qd[j], 0.0);
        ILC_CHECK_ABS("case " << c << " t " << t2 << " joint " << j << " q_r' = q_d'", dqr[j], dqd[j], 0.0);
        ILC_CHECK_ABS("case " << c << " t " << t2 << " joint " << j << " q_r'' = q_d''", ddqr[j], ddqd[j], 0.0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(rectified_reference_derivatives_match_finite_differences) {
  const ilc::ReferenceSchedule sched = ilc::paper_reference_schedule();
  std::mt19937_64 gen(209);
  Vec q(2), dq(2), ddq(2), qp(2), dqp(2), ddqp(2), qm(2), dqm(2), ddqm(2);
  for (int c = 0; c < 1000; ++c) {
    const ilc::ReferenceSet& set = sched.set_for(c);
    const Vec q0 = random_vec(gen, 2, 0.5, 1.2), dq0 = random_vec(gen, 2, -0.5, 0.5);
    const ilc::RectifiedReference rr(set, kTh, q0, dq0);
    double t = uniform(gen, kH, kT - kH);
    if (std::abs(t - kTh) < 2 * kH) t += 4 * kH;  // keep the stencil on one piece
    rr.eval(t, q, dq, ddq);
    rr.eval(t + kH, qp, dqp, ddqp);
    rr.eval(t - kH, qm, dqm, ddqm);
    for (int j = 0; j < 2; ++j) {
      // The quintic's coefficients are O(10 / t_h^5 |rho|) ~ 1e2 here, so |q_r'''|, |q_r''''|
      // stay below ~1e4 (the references' below pi^4/2): FD error <= 1e-12/3 * 1e4 + rounding
      // 64 eps |q| / h ~ 3e-8; 1e-6 (1 + |expected|) covers both.
      const double tol = 1e-6;
      ILC_CHECK_MIXED("case " << c << " t " << t << " joint " << j << " q_r' vs FD", dq[j],
                      (qp[j] - qm[j]) / (2 * kH), tol);
      ILC_CHECK_MIXED("case " << c << " t " << t << " joint " << j << " q_r'' vs FD", ddq[j],
                      (dqp[j] - dqm[j]) / (2 * kH), tol);
    }
  }
}
