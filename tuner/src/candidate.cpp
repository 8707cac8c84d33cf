#include "ilc/tuner/candidate.hpp"

#include "ilc/core/interrupt.hpp"
#include "ilc/core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <numeric>

#include "ilc/io/csv.hpp"

namespace ilc::tuner {
namespace {

double& gain_ref(Gains& g, const std::string& name) {
  if (double* v = tunable_gain(g, name)) return *v;
  throw InputError("tuning.parameters." + name + ": unknown parameter");
}

struct DrawOutcome {
  bool ok = false;
  std::string reason;
  double objective = 0.0;
  Vec peak, rate, rms;
};

DrawOutcome run_draw(const Scenario& s, const TuningSpec& t, const Draws& draws, bool quadratures) {
  DrawOutcome out;
  const int n = s.dof();
  out.peak.setZero(n);
  out.rate.setZero(n);
  out.rms.setZero(n);
  RunOptions ro;
  // Without them about a quarter faster (bench_paper), but CVODES's steps then differ from
  // ilc simulate's (its error test covers the quadratures), and the metrics slightly.
  ro.quadratures = quadratures;
  try {
    SchemeRunner runner(s, Scheme::kErrorTracking, ro);
    IterationRecord rec;
    for (int k = 0; k < s.iterations; ++k) {
      rec = runner.run_iteration(k, draws.r[static_cast<size_t>(k)], false);
      // The torque limit holds for the peak: the grid points, the layer nodes and the solver's
      // steps finer than them (converged where the 1 ms grid is not: docs/results/puma560.md).
      out.peak = out.peak.cwiseMax(rec.peak_abs_tau);
      out.rate = out.rate.cwiseMax(rec.max_tau_rate);
      out.rms = out.rms.cwiseMax(rec.rms_tau);
    }
    out.objective = draw_objective(t, s.controller.gains, rec);
    if (!std::isfinite(out.objective) || !out.peak.allFinite() || !out.rate.allFinite() || !out.rms.allFinite())
      out.reason = "a metric of the final iteration is not finite";
    else
      out.ok = true;
  } catch (const SolverError& e) {
    out.reason = e.what();
    std::replace(out.reason.begin(), out.reason.end(), '\n', ' ');  // one line in history.csv
  }
  return out;
}

}  // namespace

Scenario with_gains(const Scenario& s, const TuningSpec& t, const Vec& x) {
  Scenario c = s;
  for (size_t i = 0; i < t.parameters.size(); ++i)
    gain_ref(c.controller.gains, t.parameters[i].name) = x[static_cast<Eigen::Index>(i)];
  return c;
}

Vec gains_of(const Scenario& s, const TuningSpec& t) {
  Vec x(static_cast<Eigen::Index>(t.parameters.size()));
  Gains g = s.controller.gains;
  for (size_t i = 0; i < t.parameters.size(); ++i)
    x[static_cast<Eigen::Index>(i)] = gain_ref(g, t.parameters[i].name);
  return x;
}

double draw_objective(const TuningSpec& t, const Gains& g, const IterationRecord& last) {
  if (t.objective == TuningObjective::kBoundRatio) {
    // Theorem 1 on [t_h, T]: |q~_j| <= phi / alpha, |dq~_j| <= 2 phi.
    const double q = last.max_abs_q_err.maxCoeff() / (g.phi / g.alpha);
    const double dq = last.max_abs_dq_err.maxCoeff() / (2 * g.phi);
    return std::max(q, dq);
  }
  auto measure = [&](const Vec& max_abs, const Vec& rms, double max_norm) {
    if (t.measure == ErrorMeasure::kMax)
      return t.joints == JointCombination::kWorst ? max_abs.maxCoeff() : max_norm;
    return t.joints == JointCombination::kWorst ? rms.maxCoeff() : rms.norm();
  };
  double e = measure(last.max_abs_q_err, last.rms_q_err, last.max_norm_q_err);
  if (t.velocity_weight > 0)
    e += t.velocity_weight * measure(last.max_abs_dq_err, last.rms_dq_err, last.max_norm_dq_err);
  return e;
}

double aggregate(const TuningSpec& t, std::vector<double> v) {
  if (v.empty()) return HUGE_VAL;
  if (t.objective == TuningObjective::kBoundRatio || t.aggregate == DrawAggregate::kWorst)
    return *std::max_element(v.begin(), v.end());
  if (t.aggregate == DrawAggregate::kMean)
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  std::sort(v.begin(), v.end());
  // ceil(p N) without the rounding of p N (0.14 * 50 = 7.000000000000001)
  const auto rank = static_cast<size_t>(std::ceil(t.quantile * static_cast<double>(v.size()) * (1 - 1e-12)));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

std::string to_string(CandidateResult::Status s) {
  switch (s) {
    case CandidateResult::Status::kOk: return "ok";
    case CandidateResult::Status::kInfeasible: return "infeasible";
    default: return "failed";
  }
}

int num_constraints(const ArmLimits& l) {
  return static_cast<int>(l.torque.size() + l.torque_rate.size() + l.torque_rms.size());
}

Vec constraints(const ArmLimits& l, const CandidateResult& r) {
  Vec g(num_constraints(l));
  Eigen::Index i = 0;
  for (const auto& [lim, val] : {std::pair{&l.torque, &r.peak_torque}, {&l.torque_rate, &r.torque_rate},
                                 {&l.torque_rms, &r.torque_rms}})
    for (Eigen::Index j = 0; j < lim->size(); ++j)
      g[i++] = val->size() > j ? (*val)[j] / (*lim)[j] - 1.0 : std::nan("");
  return g;
}

std::vector<std::string> constraint_names(const ArmLimits& l) {
  std::vector<std::string> names;
  for (const auto& [lim, name] : {std::pair{&l.torque, "torque_"}, {&l.torque_rate, "torque_rate_"},
                                  {&l.torque_rms, "torque_rms_"}})
    for (Eigen::Index j = 0; j < lim->size(); ++j) names.push_back(name + std::to_string(j + 1));
  return names;
}

namespace {

// Every draw of the set, on up to threads threads (0: one per core), in draw order; rethrows the
// first exception a draw threw, after a stop asked for.
std::vector<DrawOutcome> run_draws(const Scenario& s, const TuningSpec& t, const DrawSet& set, int threads,
                                   bool quadratures) {
  std::vector<DrawOutcome> out(static_cast<size_t>(set.count));
  parallel_for(static_cast<size_t>(set.count), threads, [&](size_t i) {
    const int d = static_cast<int>(i);
    Scenario sd = s;
    sd.seed = set.first_seed + static_cast<std::uint64_t>(d);
    if (!(d == 0 && set.scenario_draws_first)) {
      sd.draws.clear();  // explicit draws and shapes belong to the scenario's own draw
      sd.disturbance_shapes.clear();
    }
    out[i] = run_draw(sd, t, scenario_draws(sd), quadratures);
  });
  return out;
}

// The draws' outcomes combined: the first failed draw fails the candidate, else the aggregate
// objective and the peaks over the draws, infeasible when they exceed the scenario's limits.
CandidateResult combine(const Scenario& s, const TuningSpec& t, const DrawSet& set,
                        const std::vector<DrawOutcome>& out) {
  CandidateResult r;
  const int n = s.dof();
  r.peak_torque.setZero(n);
  r.torque_rate.setZero(n);
  r.torque_rms.setZero(n);
  for (int d = 0; d < set.count; ++d) {  // in draw order, whatever the threads did
    const DrawOutcome& o = out[static_cast<size_t>(d)];
    if (!o.ok) {
      r.status = CandidateResult::Status::kFailed;
      r.reason = "draw " + std::to_string(d) + " (seed " + std::to_string(set.first_seed + d) + "): " + o.reason;
      r.objective = HUGE_VAL;
      r.per_draw.clear();
      break;
    }
    r.per_draw.push_back(o.objective);
    r.peak_torque = r.peak_torque.cwiseMax(o.peak);
    r.torque_rate = r.torque_rate.cwiseMax(o.rate);
    r.torque_rms = r.torque_rms.cwiseMax(o.rms);
  }
  if (r.status != CandidateResult::Status::kFailed) {
    r.objective = aggregate(t, r.per_draw);
    const Vec g = constraints(s.limits, r);
    const std::vector<std::string> names = constraint_names(s.limits);
    for (Eigen::Index i = 0; i < g.size(); ++i)
      if (g[i] > 0) {
        if (r.reason.empty()) r.reason = "exceeds limits:";
        std::string v;
        append_number(v, 100 * g[i]);
        r.reason += " " + names[static_cast<size_t>(i)] + " by " + v.substr(0, 6) + "%";
        r.status = CandidateResult::Status::kInfeasible;
      }
  }
  return r;
}

}  // namespace

CandidateResult evaluate_candidate(const Scenario& s, const TuningSpec& t, const DrawSet& set, int threads,
                                   bool as_simulate) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<DrawOutcome> out = run_draws(s, t, set, threads, as_simulate);
  CandidateResult r = combine(s, t, set, out);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace ilc::tuner
