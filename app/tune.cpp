#include "tune.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "ilc/sim/scenario_yaml.hpp"
#include "ilc/tuner/tune.hpp"

namespace ilc::app {

int tune(const TuneOptions& o) {
  Scenario s;
  try {
    s = o.scenario.empty() ? paper_scenario() : load_scenario_file(o.scenario);
    if (o.algorithm) s.tuning.algorithm = *o.algorithm;
    if (o.objective)
      s.tuning.objective = *o.objective == "tracking" ? TuningObjective::kTracking : TuningObjective::kBoundRatio;
    if (o.max_evals) s.tuning.max_evals = *o.max_evals;
    if (o.draws) s.tuning.draws = *o.draws;
    if (o.max_seconds) s.tuning.max_seconds = *o.max_seconds;
    if (o.seed && !s.draws.empty())
      throw InputError("--seed: the scenario gives its random numbers explicitly (run.draws)");
    if (o.seed) s.seed = static_cast<std::uint64_t>(*o.seed);
    validate(s);
  } catch (const InputError& e) {
    std::cerr << "ilc tune: " << e.what() << "\n";
    return 2;
  }
  for (const std::string& w : broken_assumptions(s)) std::cerr << "ilc tune: warning: " << w << "\n";
  if (s.limits.torque.size() == 0)
    std::cerr << "ilc tune: warning: the scenario sets no limits.torque: nothing stops the search at "
                 "gains no actuator can follow\n";
  tuner::TuneOptions to;
  to.out = o.out.empty() ? "results/" + s.name + "_tune_" + to_string(s.tuning.objective) : o.out;
  to.resume = o.resume;
  to.threads = o.threads;
  to.plots = o.plots;
  to.command_line = o.command_line;
  tuner::TuneResult r;
  try {
    r = tuner::tune(s, to);
  } catch (const InputError& e) {
    std::cerr << "ilc tune: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ilc tune: could not complete: " << e.what() << "\n";
    return 3;
  }
  const Gains& g = r.tuned.controller.gains;
  std::printf("%-8s %14s %14s\n", "gain", "start", "tuned");
  for (size_t i = 0; i < s.tuning.parameters.size(); ++i)
    std::printf("%-8s %14.6g %14.6g\n", s.tuning.parameters[i].name.c_str(), r.start_x[static_cast<Eigen::Index>(i)],
                r.best_x[static_cast<Eigen::Index>(i)]);
  std::printf("objective (%s) on %d training draws: start %.4g, tuned %.4g (factor %.4g)\n",
              to_string(s.tuning.objective).c_str(), s.tuning.draws, r.start.objective, r.best.objective,
              r.start.objective / r.best.objective);
  if (r.holdout_best)
    std::printf("objective on %d held-out draws:      start %.4g, tuned %.4g (factor %.4g)\n",
                s.tuning.holdout_draws, r.holdout_start->objective, r.holdout_best->objective,
                r.holdout_start->objective / r.holdout_best->objective);
  for (const auto& c : r.checks)
    std::printf("tolerance check: rtol %g -> %g moves the objective by %.2f%% (%s)\n", c.rtol, c.rtol_check,
                100 * c.change, c.passed ? "accepted" : "refined");
  std::printf("bounds of Theorem 1 at the tuned gains: phi/alpha = %.4g rad, 2 phi = %.4g rad/s\n",
              g.phi / g.alpha, 2 * g.phi);
  std::printf("%d evaluations (%d in the search; %d failed, %d over a limit), %s, %.1f s\n", r.evaluations,
              r.search_evaluations, r.failed, r.infeasible, r.stop_reason.c_str(), r.wall_seconds);
  if (!r.feasible) std::printf("no evaluated point meets every limit: %s\n", r.best.reason.c_str());
  // Gains that fail or break a limit on draws the search never saw are not usable as they are.
  const bool holdout_ok = !r.holdout_best || r.holdout_best->status == tuner::CandidateResult::Status::kOk;
  if (!holdout_ok)
    std::printf("the tuned gains %s on the held-out draws: %s\n",
                r.holdout_best->status == tuner::CandidateResult::Status::kFailed ? "fail" : "break a limit",
                r.holdout_best->reason.c_str());
  std::printf("tuned scenario in %s\n",
              std::filesystem::absolute(std::filesystem::path(to.out) / "tuned.yaml").string().c_str());
  return r.feasible && holdout_ok ? 0 : 1;
}

}  // namespace ilc::app
