#include "ilc/verify/verify.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ilc/io/results.hpp"
#include "ilc/sim/draws.hpp"

namespace ilc::verify {
namespace {

RunResult simulate(const Scenario& s) {
  RunOptions opt;
  opt.quadratures = true;
  opt.keep_lyapunov = true;
  return run_scheme(s, Scheme::kErrorTracking, draw_uniform(s.dof(), s.iterations, s.seed), {}, opt);
}

// A violation is real only if it survives refined numerics (rtol/10, atol/10, grid/2).
std::string classify(double base, double refined) {
  if (refined >= 0 || std::abs(refined) <= 0.1 * std::abs(base)) return "numerical artefact";
  if (std::abs(refined) >= 0.5 * std::abs(base)) return "real";
  std::ostringstream os;
  os.precision(3);
  os << "inconclusive (the violation shrank by a factor " << std::abs(base / refined)
     << " with the refined numerics)";
  return os.str();
}

}  // namespace

Report run(const Scenario& scenario, const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  Report rep;
  rep.scenario = scenario;
  Scenario& s = rep.scenario;
  // Every iteration's signals, so Properties 1 and 2 are checked along the whole run.
  s.store.clear();
  if (s.iterations <= 200)
    for (int k = 0; k < s.iterations; ++k) s.store.push_back(k);
  validate(s);

  const RunResult base = simulate(s);
  std::vector<const SignalTable*> along;
  for (const auto& r : base.records)
    if (r.signals) along.push_back(r.signals.get());
  rep.claims = check_properties(*make_arm(s.arm), s.seed, o.property_points, along);
  for (Claim& c : check_run(s, base)) rep.claims.push_back(c);

  bool any = false;
  for (const Claim& c : rep.claims) any = any || (!c.holds && c.id.rfind("property", 0) != 0);
  if (any) {  // rerun once with refined numerics and classify every violation of claims 2-5
    Scenario fine = refined(s);
    fine.store = {fine.iterations - 1};
    const std::vector<Claim> again = check_run(fine, simulate(fine));
    for (Claim& c : rep.claims) {
      if (c.holds) continue;
      for (const Claim& a : again)
        if (a.id == c.id) {
          c.refined_margin = a.margin;
          c.classification = classify(c.margin, a.margin);
        }
    }
  }
  for (const Claim& c : rep.claims) rep.all_hold = rep.all_hold && c.holds;
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

std::string report_json(const Report& r, const std::string& command_line) {
  using json = nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json claims = json::array();
  for (const Claim& c : r.claims) {
    json per = json::array();
    for (double m : c.per_iteration) per.push_back(num(m));
    claims.push_back({{"id", c.id},
                      {"statement", c.statement},
                      {"status", c.holds ? "holds" : "violated"},
                      {"margin", num(c.margin)},
                      {"relative_margin", num(c.margin / c.scale)},
                      {"unit", c.unit},
                      {"worst_at", c.worst_at},
                      {"margin_per_iteration", per},
                      {"first_holding_iteration", c.first_holding_iteration},
                      {"refined_margin", num(c.refined_margin)},
                      {"classification", c.classification},
                      {"note", c.note}});
  }
  const Scenario& s = r.scenario;
  json j = {{"tool", "ilc verify"},
            {"scheme", "error-tracking"},
            {"all_hold", r.all_hold},
            {"command_line", command_line},
            {"seed", s.seed},
            {"iterations", s.iterations},
            {"tolerances", {{"rtol", s.solver.rtol}, {"atol", s.solver.atol}, {"grid_step", s.time.grid_step}}},
            {"refined_numerics", "violations rerun with rtol/10, atol/10, grid_step/2"},
            {"versions", json::parse(versions_json_text())},
            {"wall_seconds", r.wall_seconds},
            {"claims", claims},
            {"scenario", json::parse(scenario_json_text(s))}};
  return j.dump(2) + "\n";
}

}  // namespace ilc::verify
