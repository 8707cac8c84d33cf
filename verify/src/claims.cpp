// Claims 2-5 on one recorded run of the error-tracking scheme.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "ilc/trajectory/desired_error.hpp"
#include "ilc/verify/claims.hpp"

namespace ilc::verify {
namespace {

std::string at(int k, double t, int joint = -1) {
  std::ostringstream os;
  os << "k = " << k;
  if (!std::isnan(t)) os << ", t = " << t << " s";
  if (joint >= 0) os << ", joint " << joint + 1;
  return os.str();
}

// Per-iteration margins -> status at the last iteration, first iteration from which it holds.
void finish_per_iteration(Claim& c) {
  c.margin = c.per_iteration.back();
  c.holds = c.margin >= 0;
  c.first_holding_iteration = -1;
  for (int k = static_cast<int>(c.per_iteration.size()) - 1; k >= 0 && c.per_iteration[k] >= 0; --k)
    c.first_holding_iteration = k;
}

// Trend of a positive error over the second half of the run: the geometric mean factor per
// iteration of a least-squares line through log(error).
std::string trend(const std::vector<double>& err) {
  const size_t K = err.size(), k0 = K / 2;
  if (K - k0 < 3) return "too few iterations for a trend";
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (size_t k = k0; k < K; ++k) {
    if (!(err[k] > 0)) continue;
    const double x = static_cast<double>(k), y = std::log(err[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, m += 1;
  }
  if (m < 3) return "too few nonzero errors for a trend";
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  std::ostringstream os;
  os.precision(3);
  os << "over k = " << k0 << ".." << K - 1 << " the error changes by a factor " << std::exp(slope)
     << " per iteration (least squares on its logarithm)";
  return os.str();
}

// Claim 3: one bound per joint and iteration; err(r, j) is the quantity bounded.
template <class F>
Claim bound_claim(const RunResult& run, int n, double bound, F err, Claim c) {
  std::vector<double> worst_err;
  for (const auto& r : run.records) {
    double e = 0;
    for (int j = 0; j < n; ++j) e = std::max(e, err(r, j));
    c.per_iteration.push_back(bound - e);
    worst_err.push_back(e);
  }
  finish_per_iteration(c);
  const IterationRecord& last = run.records.back();
  int jw = 0;
  for (int j = 1; j < n; ++j)
    if (err(last, j) > err(last, jw)) jw = j;
  c.worst_at = at(last.k, std::nan(""), jw) + " (largest at the last iteration)";
  c.scale = bound;
  c.note = trend(worst_err) + ". Theorem 1 promises the bound only as k grows; a bound that does "
           "not hold at the last iteration is reported as not holding.";
  return c;
}

// Claim 4, pointwise in t over k >= 1: margin(k, i, scale) >= 0. The worst case is where the
// relative margin margin/scale is smallest (an absolute ranking would always pick t near 0, where
// every L_k is small). t = 0 is left out: there every L_k is 0 by (a), checked as V_k(0) = 0.
// Any non-finite margin makes the claim violated.
template <class F>
Claim pointwise_claim(const RunResult& run, const std::vector<double>& grid, F margin, Claim c) {
  double worst_rel = std::numeric_limits<double>::infinity();
  bool finite = true;
  c.per_iteration.push_back(std::numeric_limits<double>::quiet_NaN());  // k = 0: no k - 1
  for (size_t k = 1; k < run.records.size(); ++k) {
    double mk = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < grid.size(); ++i) {
      double scale = 1.0;
      const double m = margin(k, i, scale);
      if (!std::isfinite(m) || !std::isfinite(scale)) {
        finite = false;
        continue;
      }
      mk = std::min(mk, m / scale);
      if (m / scale < worst_rel) {
        worst_rel = m / scale;
        c.margin = m;
        c.scale = scale;
        c.worst_at = at(static_cast<int>(k), grid[i]);
      }
    }
    c.per_iteration.push_back(mk);  // the smallest relative margin of iteration k
  }
  if (run.records.size() < 2) {
    c.checked = c.holds = false;
    c.margin = std::numeric_limits<double>::quiet_NaN();
    c.note = "not checked: needs at least two iterations";
    return c;
  }
  c.holds = finite && c.margin >= 0;
  if (!finite) c.note = "non-finite values of L: reported as violated";
  for (int k = static_cast<int>(c.per_iteration.size()) - 1; k >= 1 && c.per_iteration[k] >= 0; --k)
    c.first_holding_iteration = k;
  return c;
}

}  // namespace

std::vector<Claim> failed_run_claims(const std::string& why) {
  std::vector<Claim> out;
  for (const char* id : {"desired_error", "V0_zero", "bound_q", "bound_dq", "bound_s", "lyapunov_decrease",
                         "lyapunov_27", "lyapunov_28", "lyapunov_L0_bounded", "bounded"}) {
    Claim c;
    c.id = id;
    c.statement = id;
    c.holds = false;
    c.checked = false;
    c.margin = std::numeric_limits<double>::quiet_NaN();
    c.note = "not checked: the simulation failed";
    out.push_back(c);
  }
  Claim& b = out.back();
  b.statement = "Every signal bounded (q, q', tau, theta_k, dhat_k): finite on every iteration";
  b.checked = true;
  b.margin = -1.0;
  b.note = "the simulation failed (a diverging state or a solver failure): " + why;
  return out;
}

Vec lyapunov_functional(const Scenario& s, const IterationRecord& r) {
  const Gains& g = s.controller.gains;
  return r.lyapunov.col(0) + r.lyapunov.col(1) / (2 * g.gamma1) + r.lyapunov.col(2) / (2 * g.gamma2);
}

std::vector<Claim> check_run(const Scenario& s, const RunResult& run) {
  if (run.scheme != Scheme::kErrorTracking)
    throw std::invalid_argument("check_run: Theorem 1 is about the error-tracking scheme");
  for (const auto& r : run.records)
    if (r.lyapunov.cols() != 6 || r.lyapunov.col(1).hasNaN())
      throw std::invalid_argument("check_run: records need keep_lyapunov and the quadratures");
  const int n = s.dof();
  const Gains& g = s.controller.gains;
  const int N = s.time.num_intervals();
  std::vector<double> grid(static_cast<size_t>(N) + 1);
  for (int i = 0; i <= N; ++i) grid[static_cast<size_t>(i)] = s.time.T * i / N;
  std::vector<Claim> out;

  // Claim 2: characteristics (a)-(c) of q~*_k, rebuilt from each iteration's initial errors, and
  // V_k(0) = 0 from the run.
  {
    Claim c;
    c.id = "desired_error";
    c.statement = "Characteristics (a)-(c) of the desired error trajectories";
    c.unit = "relative defect below tolerance 1e-12";
    c.scale = 1e-12;
    double worst = 0.0;
    Vec qd(n), dqd(n), ddqd(n), qs(n), dqs(n), ddqs(n), qs2(n), dqs2(n), ddqs2(n);
    for (const auto& r : run.records) {
      eval_reference(s.references.set_for(r.k), 0.0, qd, dqd, ddqd);
      const Vec e0 = r.q0 - qd, de0 = r.dq0 - dqd;
      const double size = 1.0 + e0.cwiseAbs().maxCoeff() + de0.cwiseAbs().maxCoeff();
      const DesiredErrorTrajectory d(s.time.t_h, e0, de0);
      auto note = [&](double defect, const std::string& what, double t) {
        if (defect / size > worst) {
          worst = defect / size;
          c.worst_at = at(r.k, t) + ": " + what;
        }
      };
      d.eval(0.0, qs, dqs, ddqs);  // (a)
      note(std::max((qs - e0).cwiseAbs().maxCoeff(), (dqs - de0).cwiseAbs().maxCoeff()), "(a)", 0.0);
      for (double t : grid)  // (b)
        if (t >= s.time.t_h) {
          d.eval(t, qs, dqs, ddqs);
          note(std::max(qs.cwiseAbs().maxCoeff(), dqs.cwiseAbs().maxCoeff()), "(b)", t);
        }
      // (c) continuity (here C2) at t_h: at the largest double below t_h the polynomial branch
      // must already give the value 0 of [t_h, T], for q~*, t_h dq~*/dt and t_h^2 d2q~*/dt2
      // (scaled so all three are in the units of q~*).
      const double th = s.time.t_h, tl = std::nextafter(th, 0.0);
      d.eval(tl, qs2, dqs2, ddqs2);
      note(std::max({qs2.cwiseAbs().maxCoeff(), th * dqs2.cwiseAbs().maxCoeff(),
                     th * th * ddqs2.cwiseAbs().maxCoeff()}), "(c) left limit at t_h", tl);
      // And what the run used, where its signals were kept: (a) and (b) on the recorded q~*.
      if (r.signals) {
        const SignalTable& t = *r.signals;
        for (int j = 1; j <= n; ++j) {
          const std::string js = std::to_string(j);
          const int qe = t.column("q_err_" + js), qes = t.column("q_err_star_" + js);
          const int de = t.column("dq_err_" + js), des = t.column("dq_err_star_" + js);
          note(std::max(std::abs(t.data(0, qes) - t.data(0, qe)), std::abs(t.data(0, des) - t.data(0, de))),
               "(a) in the run, joint " + js, 0.0);
          for (Eigen::Index i = 0; i < t.data.rows(); ++i)
            if (t.data(i, 0) >= s.time.t_h)
              note(std::max(std::abs(t.data(i, qes)), std::abs(t.data(i, des))), "(b) in the run, joint " + js,
                   t.data(i, 0));
        }
      }
    }
    c.margin = c.scale - worst;
    c.holds = c.margin >= 0;
    c.note = "q~* rebuilt by (5)-(6) from each iteration's q~(0), dq~(0), and (a), (b) on the q~* the "
             "run recorded (every iteration of the scenario's own draw)";
    out.push_back(c);

    // V_k(0) = 0 in the run: s_k(0) = 0 by (a), so s_phi_k(0) = 0 exactly; 1e-20 J allows rounding.
    Claim v;
    v.id = "V0_zero";
    v.statement = "V_k(0) = 0 for every k (from characteristic (a); used by (27))";
    v.unit = "J";
    v.scale = 1e-20;
    double worst_v = 0.0;
    for (const auto& r : run.records) {
      v.per_iteration.push_back(v.scale - r.lyapunov(0, 0));
      if (r.lyapunov(0, 0) >= worst_v) {
        worst_v = r.lyapunov(0, 0);
        v.worst_at = at(r.k, 0.0) + ": V_k(0) = " + std::to_string(worst_v) + " J";
      }
    }
    finish_per_iteration(v);
    v.margin = v.scale - worst_v;  // every iteration must have it, not only the last
    v.holds = v.margin >= 0;
    out.push_back(v);
  }

  // Claim 3: (36) and (35), per iteration.
  {
    Claim c;
    c.id = "bound_q";
    c.statement = "(36) |q~_j| <= phi/alpha on [t_h, T]";
    c.unit = "rad";
    out.push_back(bound_claim(run, n, g.phi / g.alpha,
                              [](const IterationRecord& r, int j) { return r.max_abs_q_err[j]; }, c));
    c.id = "bound_dq";
    c.statement = "(36) |dq~_j| <= 2 phi on [t_h, T]";
    c.unit = "rad/s";
    out.push_back(bound_claim(run, n, 2 * g.phi,
                              [](const IterationRecord& r, int j) { return r.max_abs_dq_err[j]; }, c));
    c.id = "bound_s";
    c.statement = "(35) |s_j| <= phi on [0, T] (what (39) needs for (36))";
    c.unit = "rad/s";
    out.push_back(bound_claim(run, n, g.phi,
                              [](const IterationRecord& r, int j) { return r.max_abs_s[j]; }, c));
  }

  // Claim 4: the Lyapunov functional (21).
  {
    std::vector<Vec> L;
    double lambda_m = std::numeric_limits<double>::infinity();
    for (const auto& r : run.records) {
      L.push_back(lyapunov_functional(s, r));
      lambda_m = std::min(lambda_m, r.lyapunov.col(5).minCoeff());
    }
    const auto V = [&](size_t k, size_t i) { return run.records[k].lyapunov(static_cast<Eigen::Index>(i), 0); };
    double Lmax = 0;
    for (const Vec& l : L) Lmax = std::max(Lmax, l.cwiseAbs().maxCoeff());
    const double floor = 1e-9 * Lmax + 1e-300;  // relative margins never divide by ~0
    const auto Lk = [&](size_t k, size_t i) { return L[k][static_cast<Eigen::Index>(i)]; };
    Claim c;
    c.unit = "units of L (J s)";
    c.id = "lyapunov_decrease";
    c.statement = "(21)-(27) L_k(t) <= L_{k-1}(t) for all t, k >= 1";
    out.push_back(pointwise_claim(run, grid, [&](size_t k, size_t i, double& scale) {
      scale = std::max(std::abs(Lk(k - 1, i)), floor);
      return Lk(k - 1, i) - Lk(k, i);
    }, c));
    c.id = "lyapunov_27";
    c.statement = "(27) L_k(t) - L_{k-1}(t) <= -V_{k-1}(t) for all t, k >= 1";
    out.push_back(pointwise_claim(run, grid, [&](size_t k, size_t i, double& scale) {
      scale = std::max(std::abs(Lk(k - 1, i)), floor);
      return -V(k - 1, i) - (Lk(k, i) - Lk(k - 1, i));
    }, c));
    // (28): L_k <= L_0 - (lambda_m / 2) sum_{j<k} s_phi_j^T s_phi_j, lambda_m the smallest
    // eigenvalue of M met along the run.
    std::vector<Vec> S(run.records.size(), Vec::Zero(static_cast<Eigen::Index>(grid.size())));
    for (size_t k = 1; k < run.records.size(); ++k) S[k] = S[k - 1] + run.records[k - 1].lyapunov.col(4);
    c.id = "lyapunov_28";
    c.statement = "(28) L_k(t) <= L_0(t) - (lambda_m/2) sum_{j<k} s_phi_j^T s_phi_j";
    out.push_back(pointwise_claim(run, grid, [&](size_t k, size_t i, double& scale) {
      scale = std::max(std::abs(Lk(0, i)), floor);
      return Lk(0, i) - 0.5 * lambda_m * S[k][static_cast<Eigen::Index>(i)] - Lk(k, i);
    }, c));
    out.back().note = "lambda_m = " + std::to_string(lambda_m) + " (smallest eigenvalue of M along the run)";
    // Part B: L_0(t) <= V_0(0) + t (|theta|^2 / (2 gamma1) + sum_j d_{j,m}^2 / (2 gamma2)), from
    // the last inequality of Part B with the non-positive terms dropped.
    const Vec theta = make_arm(s.arm)->theta();
    const double rate = theta.squaredNorm() / (2 * g.gamma1) +
                        s.disturbance.bound.squaredNorm() / (2 * g.gamma2);
    Claim b;
    b.id = "lyapunov_L0_bounded";
    b.statement = "Part B: L_0(t) <= V_0(0) + t (|theta|^2/(2 gamma1) + sum d_m^2/(2 gamma2))";
    b.unit = c.unit;
    double worst_rel = std::numeric_limits<double>::infinity();
    bool finite = true;
    for (size_t i = 1; i < grid.size(); ++i) {
      const double bound = V(0, 0) + grid[i] * rate;
      const double m = bound - Lk(0, i);
      if (!std::isfinite(m)) finite = false;
      else if (m / bound < worst_rel) {
        worst_rel = m / bound;
        b.margin = m;
        b.scale = bound;
        b.worst_at = at(0, grid[i]);
      }
    }
    b.holds = finite && b.margin >= 0;
    out.push_back(b);
  }

  // Claim 5: boundedness of every signal.
  {
    Claim c;
    c.id = "bounded";
    c.statement = "Every signal bounded (q, q', tau, theta_k, dhat_k): finite on every iteration";
    c.unit = "1 if every recorded signal is finite";
    double tau = 0, theta = 0, dhat = 0;
    bool finite = true;
    for (const auto& r : run.records) {
      finite = finite && std::isfinite(r.J) && r.max_abs_tau.allFinite() && std::isfinite(r.max_abs_theta);
      tau = std::max(tau, r.max_abs_tau.maxCoeff());
      theta = std::max(theta, r.max_abs_theta);
      dhat = std::max(dhat, r.max_dhat);
    }
    c.holds = finite;
    c.margin = finite ? 1.0 : -1.0;
    std::ostringstream os;
    os << "over all iterations: max |tau| = " << tau << " N m, max |theta_k| = " << theta
       << " (thetabar " << g.thetabar << "), max dhat = " << dhat << " (dbar " << g.dbar
       << "); a finite run cannot show unboundedness, only its absence within K";
    c.note = os.str();
    out.push_back(c);
  }
  return out;
}

}  // namespace ilc::verify
