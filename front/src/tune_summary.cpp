#include "tune_summary.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ilc/front/plots.hpp"
#include "ilc/front/results.hpp"
#include "vec_json.hpp"

namespace ilc {
namespace {

using namespace tuner;

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

nlohmann::json result_json(const CandidateResult& r) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json per = nlohmann::json::array();
  for (double v : r.per_draw) per.push_back(num(v));
  return {{"status", to_string(r.status)}, {"reason", r.reason}, {"objective", num(r.objective)},
          {"per_draw", per}, {"peak_torque", vec_json(r.peak_torque)}, {"torque_rate", vec_json(r.torque_rate)},
          {"torque_rms", vec_json(r.torque_rms)}};
}

}  // namespace

std::string tune_summary_json(const Scenario& s, const TuningSpec& t, const TuneResult& r,
                              const std::string& command_line) {
  const DrawSet &train = r.training, &hold = r.holdout;
  using json = nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json gains = json::object(), start = json::object(), at_bound = json::array(), distinct = json::object();
  for (size_t i = 0; i < t.parameters.size(); ++i) {
    const auto& p = t.parameters[i];
    const double b = r.best_x[static_cast<Eigen::Index>(i)];
    gains[p.name] = b;
    start[p.name] = r.start_x[static_cast<Eigen::Index>(i)];
    if (i < r.distinct_values.size()) distinct[p.name] = r.distinct_values[i];
    if (std::abs(b - p.lower) <= 1e-6 * p.lower || std::abs(b - p.upper) <= 1e-6 * p.upper) at_bound.push_back(p.name);
  }
  json checks = json::array();
  for (const auto& c : r.checks)
    checks.push_back({{"rtol", c.rtol}, {"rtol_check", c.rtol_check}, {"atol_check", c.atol_check}, {"objective", num(c.objective)},
                      {"objective_check", num(c.objective_check)}, {"change", num(c.change)},
                      {"status_changed", c.status_changed},
                      {"passed", c.passed}});
  json limits = json::object();
  if (s.limits.torque.size()) limits["torque"] = vec_json(s.limits.torque);
  if (s.limits.torque_rate.size()) limits["torque_rate"] = vec_json(s.limits.torque_rate);
  if (s.limits.torque_rms.size()) limits["torque_rms"] = vec_json(s.limits.torque_rms);
  const Gains& g = r.tuned.controller.gains;
  json j = {
      {"tool", "ilc tune"},
      {"command_line", command_line},
      {"objective", to_string(t.objective)},
      {"algorithm", t.algorithm},
      {"seed", s.seed},
      {"training_draws", {{"first_seed", train.first_seed}, {"count", train.count}}},
      {"holdout_draws", {{"first_seed", hold.first_seed}, {"count", hold.count}}},
      {"best_gains", gains},
      {"start_gains", start},
      {"gains_at_a_bound", at_bound},
      {"distinct_values_tried", distinct},
      {"feasible", r.feasible},
      {"training", {{"start", result_json(r.start)}, {"tuned", result_json(r.best)},
                    {"factor", num(r.start.objective / r.best.objective)}}},
      {"limits", limits},
      {"tolerance_checks", checks},
      {"final_rtol", r.tuned.solver.rtol},
      {"final_atol", r.tuned.solver.atol},
      {"evaluations", {{"search", r.search_evaluations}, {"total", r.evaluations}, {"failed", r.failed},
                       {"infeasible", r.infeasible}, {"reused", r.reused}}},
      {"stop_reason", r.stop_reason},
      {"bounds_promised", {{"phi_over_alpha_rad", g.phi / g.alpha}, {"two_phi_rad_per_s", 2 * g.phi}}},
      {"wall_seconds", r.wall_seconds},
      {"scenario", json::parse(scenario_json_text(r.tuned))},
      {"versions", json::parse(versions_json_text())}};
  if (r.holdout_start && r.holdout_best)
    j["holdout"] = {{"start", result_json(*r.holdout_start)}, {"tuned", result_json(*r.holdout_best)},
                    {"factor", num(r.holdout_start->objective / r.holdout_best->objective)}};
  return j.dump(2) + "\n";
}

void tune_convergence_plot(const std::string& png, const TuneResult& r, const std::string& objective) {
  std::string data;
  for (const auto& [e, v] : r.best_so_far)
    if (v < kInfeasibleSearchBase) data += std::to_string(e) + " " + short_num(std::pow(10.0, v)) + "\n";
  if (data.empty()) return;
  gnuplot_png(png,
              "set title 'ilc tune: best feasible " + objective + " objective so far'\n"
              "set xlabel 'evaluation'\nset ylabel 'objective (training draws)'\nset logscale y\n"
              "set format y '10^{%L}'\nset grid\nset key off\n"
              "plot @best@ using 1:2 with steps lw 2 lc rgb '#1f5fbf'\n",
              {{"best", data}}, 1000, 650);
}


std::string tuned_yaml_comment(const Scenario& s, const TuningSpec& t, const TuneResult& r) {
  const DrawSet &train = r.training, &hold = r.holdout;
  const TuneResult& res = r;
  std::ostringstream head;
  head << "Tuned by ilc tune (" << t.algorithm << ", " << res.search_evaluations << " evaluations, objective "
       << to_string(t.objective) << ") from " << s.name << ".\n"
       << "Objective on the training draws (seeds " << train.first_seed << ".." << train.first_seed + train.count - 1
       << "): " << short_num(res.start.objective) << " at the start, " << short_num(res.best.objective) << " tuned";
  if (res.holdout_best)
    head << ";\non the held-out draws (seeds " << hold.first_seed << ".." << hold.first_seed + hold.count - 1
         << "): " << short_num(res.holdout_start->objective) << " at the start, "
         << short_num(res.holdout_best->objective) << " tuned";
  head << ".\nrun.seed is the first held-out seed: `ilc verify tuned.yaml --draws " << hold.count
       << "` checks exactly the held-out draws.\nsolver.rtol and atol are those of the last tolerance check ("
       << (res.checks.empty() ? "none ran" : res.checks.back().passed ? "passed" : "not passed: see summary.json")
       << "); every figure above is at them.";
  return head.str();
}

}  // namespace ilc
