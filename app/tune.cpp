#include "tune.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "ilc/front/scenario_file.hpp"
#include "ilc/front/tune_run.hpp"
#include "steps.hpp"

namespace ilc::app {
namespace {

// The scenario file with the command's options applied (to its tuning section and seed);
// InputError if bad.
ScenarioFile read_setup(const TuneOptions& o) {
  ScenarioFile f = o.scenario.empty() ? paper_scenario_file() : load_scenario_file(o.scenario);
  Scenario& s = f.scenario;
  tuner::TuningSpec& t = f.tuning;
  if (o.algorithm) t.algorithm = *o.algorithm;
  if (o.objective)
    t.objective = *o.objective == "tracking" ? tuner::TuningObjective::kTracking : tuner::TuningObjective::kBoundRatio;
  if (o.max_evals) t.max_evals = *o.max_evals;
  if (o.draws) t.draws = *o.draws;
  if (o.max_seconds) t.max_seconds = *o.max_seconds;
  if (o.seed && !s.draws.empty())
    throw InputError("--seed: the scenario gives its random numbers explicitly (run.draws)");
  if (o.seed) s.seed = static_cast<std::uint64_t>(*o.seed);
  validate(s);
  tuner::validate(t, s);
  return f;
}

// Gains, objectives, checks and counts on stdout.
void print_result(const tuner::TuningSpec& t, const tuner::TuneResult& r) {
  const Gains& g = r.tuned.controller.gains;
  std::printf("%-8s %14s %14s\n", "gain", "start", "tuned");
  for (size_t i = 0; i < t.parameters.size(); ++i)
    std::printf("%-8s %14.6g %14.6g\n", t.parameters[i].name.c_str(), r.start_x[static_cast<Eigen::Index>(i)],
                r.best_x[static_cast<Eigen::Index>(i)]);
  // A failed baseline or held-out evaluation is reported as failed with its reason, never as a
  // number, and makes the exit code 1.
  using Status = tuner::CandidateResult::Status;
  const auto figure = [](const tuner::CandidateResult& c) {
    char b[64];
    std::snprintf(b, sizeof b, "%.4g", c.objective);
    return c.status == Status::kFailed ? std::string("failed") : std::string(b);
  };
  const auto factor = [](const tuner::CandidateResult& a, const tuner::CandidateResult& b) {
    if (a.status == Status::kFailed || b.status == Status::kFailed) return std::string();
    char f[64];
    std::snprintf(f, sizeof f, " (factor %.4g)", a.objective / b.objective);
    return std::string(f);
  };
  std::printf("objective (%s) on %d training draws: start %s, tuned %s%s\n", to_string(t.objective).c_str(),
              t.draws, figure(r.start).c_str(), figure(r.best).c_str(), factor(r.start, r.best).c_str());
  if (r.holdout_best)
    std::printf("objective on %d held-out draws:      start %s, tuned %s%s\n", t.holdout_draws,
                figure(*r.holdout_start).c_str(), figure(*r.holdout_best).c_str(),
                factor(*r.holdout_start, *r.holdout_best).c_str());
  if (r.start.status == Status::kFailed)
    std::printf("the scenario's own gains fail on the training draws: %s\n", r.start.reason.c_str());
  if (r.start.status == Status::kInfeasible)
    std::printf("the scenario's own gains break a limit on the training draws (the start is infeasible): %s\n",
                r.start.reason.c_str());
  if (r.holdout_start && r.holdout_start->status == Status::kFailed)
    std::printf("the scenario's own gains fail on the held-out draws: %s\n", r.holdout_start->reason.c_str());
  for (const auto& c : r.checks)
    if (std::isfinite(c.change))
      std::printf("tolerance check: rtol %g -> %g moves the objective by %.2f%% (%s)\n", c.rtol, c.rtol_check,
                  100 * c.change, c.passed ? "accepted" : "refined");
    else
      std::printf("tolerance check: rtol %g -> %g: the point fails there (refined)\n", c.rtol, c.rtol_check);
  std::printf("bounds of Theorem 1 at the tuned gains: phi/alpha = %.4g rad, 2 phi = %.4g rad/s\n",
              g.phi / g.alpha, 2 * g.phi);
  std::printf("%d evaluations (%d in the search; %d failed, %d over a limit), %s, %.1f s\n", r.evaluations,
              r.search_evaluations, r.failed, r.infeasible, r.stop_reason.c_str(), r.wall_seconds);
  if (!r.feasible) std::printf("no evaluated point meets every limit: %s\n", r.best.reason.c_str());
  // Gains that fail or break a limit on draws the search never saw are not usable as they are.
  if (r.holdout_best && r.holdout_best->status != Status::kOk)
    std::printf("the tuned gains %s on the held-out draws: %s\n",
                r.holdout_best->status == tuner::CandidateResult::Status::kFailed ? "fail" : "break a limit",
                r.holdout_best->reason.c_str());
}

// Where each tuned gain sits in its box, on the console: at or near a bound (within 2% of the
// box's width, on its scale), or exactly at the box's centre, where DIRECT starts and which a
// search that never moved the gain returns; and how many values of each the search tried.
void print_placement(const tuner::TuningSpec& t, const tuner::TuneResult& r) {
  const bool direct = t.algorithm.rfind("GN_DIRECT", 0) == 0;  // which samples the centre first
  std::string tried;
  for (size_t i = 0; i < t.parameters.size(); ++i) {
    const tuner::TunedParameter& p = t.parameters[i];
    const double x = r.best_x[static_cast<Eigen::Index>(i)];
    const auto scaled = [&](double v) { return p.log_scale ? std::log(v) : v; };
    const double u = (scaled(x) - scaled(p.lower)) / (scaled(p.upper) - scaled(p.lower));
    const char* where = u <= 1e-6 ? "at its lower bound" : u >= 1 - 1e-6 ? "at its upper bound"
                        : u < 0.02 ? "near its lower bound" : u > 0.98 ? "near its upper bound" : nullptr;
    if (where)
      std::printf("%s ends %s (%g in [%g, %g]): the optimum may lie beyond; widen the box there to see\n",
                  p.name.c_str(), where, x, p.lower, p.upper);
    else if (direct && std::abs(u - 0.5) < 1e-9)
      std::printf("%s ends exactly at its box's centre (%g), where DIRECT-L starts: the search did not resolve it; its "
                  "value is not a result (more evaluations, or fewer gains)\n", p.name.c_str(), x);
    if (i < r.distinct_values.size())
      tried += (tried.empty() ? "" : ", ") + p.name + " " + std::to_string(r.distinct_values[i]);
  }
  if (!tried.empty()) std::printf("distinct values tried (the start's among them): %s\n", tried.c_str());
}

// Before the search: a budget too small to resolve the gains. 20 evaluations a gain is this
// tool's threshold: an even grid of N points in d gains has N^(1/d) values a gain.
void warn_budget(const tuner::TuningSpec& t) {
  const int d = static_cast<int>(t.parameters.size());
  if (t.max_evals >= 20 * d) return;
  const bool direct = t.algorithm.rfind("GN_DIRECT", 0) == 0;
  std::fprintf(stderr, "ilc tune: warning: %d evaluations for %d gains: an even grid of that size has %.1f values a gain; "
               "%s under 20 evaluations a gain leaves gains near where it started (%s): give --max-evals %d or more, "
               "or search fewer gains\n", t.max_evals, d, std::pow(t.max_evals, 1.0 / d),
               direct ? "DIRECT-L refines where it finds improvement, but" : "a search",
               direct ? "the box's centre" : "the scenario's gains", 20 * d);
}

// 0 when the tuned gains meet every limit on the training and the held-out draws and the
// baseline ran; else 1 (the reasons are printed).
int exit_code(const tuner::TuneResult& r) {
  using Status = tuner::CandidateResult::Status;
  const bool baseline_ok = r.start.status != Status::kFailed &&
                           !(r.holdout_start && r.holdout_start->status == Status::kFailed);
  const bool holdout_ok = !r.holdout_best || r.holdout_best->status == Status::kOk;
  return r.feasible && holdout_ok && baseline_ok ? 0 : 1;
}

}  // namespace


int tune(const TuneOptions& o) {
  ScenarioFile f;
  if (const auto code = attempt({"tune"}, [&] { f = read_setup(o); })) return *code;
  const Scenario& s = f.scenario;
  for (const std::string& w : broken_assumptions(s)) std::cerr << "ilc tune: warning: " << w << "\n";
  if (s.limits.torque.size() == 0)
    std::cerr << "ilc tune: warning: the scenario sets no limits.torque: nothing stops the search at "
                 "gains no actuator can follow\n";
  warn_budget(f.tuning);
  TuneRunOptions to;
  to.out = o.out.empty() ? "results/" + s.name + "_tune_" + to_string(f.tuning.objective) : o.out;
  to.resume = o.resume;
  to.threads = o.threads;
  to.plots = o.plots;
  to.command_line = o.command_line;
  tuner::TuneResult r;
  std::optional<std::string> stopped;  // tuning.max_seconds passed: resumable, exit 3
  if (const auto code = attempt({"tune"}, [&] {
        try {
          r = tune_in_folder(f, to);
        } catch (const tuner::TimeLimitReached& e) {
          stopped = e.what();
        }
      }))
    return *code;
  if (stopped) {
    std::cerr << "\nilc tune: stopped: " << *stopped
              << ". history.csv keeps every finished evaluation: the same command with --resume continues it\n";
    return 3;
  }
  print_result(f.tuning, r);
  print_placement(f.tuning, r);
  std::printf("tuned scenario in %s\n",
              std::filesystem::absolute(std::filesystem::path(to.out) / "tuned.yaml").string().c_str());
  return exit_code(r);
}

}  // namespace ilc::app
