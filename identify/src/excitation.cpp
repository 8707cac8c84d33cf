#include "ilc/identify/excitation.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <algorithm>
#include <random>

#include "ilc/opt/search.hpp"

namespace ilc::identify {

double FourierExcitation::period() const { return 2.0 * M_PI / omega; }

void FourierExcitation::at(double t, double* q, double* dq, double* ddq) const {
  const int n = dof(), L = harmonics();
  for (int j = 0; j < n; ++j) {
    double x = q0[j], v = 0.0, acc = 0.0;
    for (int l = 1; l <= L; ++l) {
      const double w = omega * l, s = std::sin(w * t), c = std::cos(w * t);
      const double aj = a(j, l - 1), bj = b(j, l - 1);
      x += (aj * s - bj * c) / w;
      v += aj * c + bj * s;
      acc += w * (-aj * s + bj * c);
    }
    q[j] = x;
    dq[j] = v;
    ddq[j] = acc;
  }
}

void ExcitationSpec::validate() const {
  const auto fail = [](const std::string& field, const std::string& rule) {
    throw InputError("excitation." + field + ": " + rule);
  };
  if (harmonics < 1 || harmonics > 50) fail("harmonics", "must be in 1..50, got " + std::to_string(harmonics));
  if (!(period > 0.0) || !std::isfinite(period)) fail("period", "must be a positive number of seconds");
  if (samples < 10) fail("samples", "must be at least 10, got " + std::to_string(samples));
  if (max_evaluations < 1) fail("max_evaluations", "must be at least 1");
  const Eigen::Index n = q_min.size();
  if (n == 0) fail("q_min", "must have one entry per joint");
  check_size("excitation.q_max", q_max.size(), n);
  check_size("excitation.dq_max", dq_max.size(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!std::isfinite(q_min[j]) || !std::isfinite(q_max[j]) || !(q_min[j] < q_max[j]))
      fail("q_min", "joint " + std::to_string(j + 1) + ": q_min < q_max, both finite, is required");
    if (!(dq_max[j] > 0.0) || !std::isfinite(dq_max[j]))
      fail("dq_max", "joint " + std::to_string(j + 1) + ": must be positive and finite");
  }
}

Mat stacked_regressor(const Manipulator& arm, const FourierExcitation& e, int samples) {
  const int n = arm.dof(), m = arm.num_params();
  Mat Wall(samples * n, m), W(n, m);
  Vec q(n), dq(n), ddq(n);
  for (int i = 0; i < samples; ++i) {
    e.at(e.period() * i / samples, q.data(), dq.data(), ddq.data());
    arm.regressor(q, dq, dq, ddq, W);
    Wall.middleRows(i * n, n) = W;
  }
  return Wall;
}

namespace {

double condition_number(const Mat& W) {
  const Eigen::JacobiSVD<Mat> svd(W);
  const Vec& s = svd.singularValues();
  return s[s.size() - 1] > 0.0 ? s[0] / s[s.size() - 1] : HUGE_VAL;
}

// x = [a, b (column-major n x L each), u (n)] -> a feasible excitation: each joint's
// coefficients are scaled down until its position range and peak speed on the evaluation points
// fit the limits, and u_j in [0, 1] places the range within the position limits. Every x is
// feasible, so the search is a bounded one without constraints (COBYLA on the raw limits was
// measured to end on infeasible points: the max over samples is not smooth).
FourierExcitation feasible_excitation(const Vec& x, const ExcitationSpec& s, double omega) {
  const int n = static_cast<int>(s.q_min.size()), L = s.harmonics;
  FourierExcitation e;
  e.omega = omega;
  e.a = Eigen::Map<const Mat>(x.data(), n, L);
  e.b = Eigen::Map<const Mat>(x.data() + n * L, n, L);
  e.q0 = Vec::Zero(n);
  Vec hi = Vec::Constant(n, -HUGE_VAL), lo = Vec::Constant(n, HUGE_VAL), vmax = Vec::Zero(n);
  Vec q(n), dq(n), ddq(n);
  for (int i = 0; i < s.samples; ++i) {
    e.at(e.period() * i / s.samples, q.data(), dq.data(), ddq.data());
    hi = hi.cwiseMax(q);
    lo = lo.cwiseMin(q);
    vmax = vmax.cwiseMax(dq.cwiseAbs());
  }
  for (int j = 0; j < n; ++j) {
    const double width = s.q_max[j] - s.q_min[j], span = hi[j] - lo[j];
    double scale = 1.0;
    if (span > width) scale = std::min(scale, width / span);
    if (vmax[j] > s.dq_max[j]) scale = std::min(scale, s.dq_max[j] / vmax[j]);
    e.a.row(j) *= scale;
    e.b.row(j) *= scale;
    const double u = std::clamp(x[2 * n * L + j], 0.0, 1.0);
    e.q0[j] = s.q_min[j] - scale * lo[j] + u * (width - scale * span);
  }
  return e;
}

}  // namespace

ExcitationDesign design_excitation(const Manipulator& arm, const ExcitationSpec& spec) {
  spec.validate();
  const int n = arm.dof(), L = spec.harmonics;
  check_size("excitation.q_min", spec.q_min.size(), n);
  const double omega = 2.0 * M_PI / spec.period;
  const int dim = 2 * n * L + n;
  Vec lower(dim), upper(dim), x0(dim);
  std::mt19937_64 gen(spec.seed);
  const auto uniform = [&gen] { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  for (int k = 0; k < 2 * n * L; ++k) {
    const double vmax = spec.dq_max[k % n];
    lower[k] = -vmax;
    upper[k] = vmax;
    x0[k] = (2.0 * uniform() - 1.0) * vmax / L;
  }
  for (int j = 0; j < n; ++j) {
    lower[2 * n * L + j] = 0.0;
    upper[2 * n * L + j] = 1.0;
    x0[2 * n * L + j] = 0.5;
  }
  const auto cond = [&](const Vec& x) {
    return std::log10(condition_number(stacked_regressor(arm, feasible_excitation(x, spec, omega), spec.samples)));
  };
  opt::SearchOptions o;
  o.algorithm = "LN_SBPLX";
  o.max_evaluations = spec.max_evaluations;
  o.seed = spec.seed;
  const opt::SearchResult r = opt::minimize(cond, lower, upper, x0, o);

  ExcitationDesign d;
  d.excitation = feasible_excitation(r.x, spec, omega);
  d.condition_number = std::pow(10.0, r.f);
  d.start_condition_number = std::pow(10.0, cond(x0));
  d.evaluations = r.evaluations;
  d.stop_reason = r.stop_reason;
  return d;
}

}  // namespace ilc::identify
