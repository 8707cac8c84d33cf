// Are the paper run's results converged? Reruns the paper scenario with rtol (and atol) ten
// times tighter, and with half the grid spacing, and prints the relative change of every
// final-iteration metric per scheme. The README's "Convergence" table comes from here.
//   build/bench/bench_convergence [scenario.yaml]
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario_yaml.hpp"

using namespace ilc;

namespace {

struct Metrics {
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<double> tau_peak_time;  // per joint, where max |tau_j| sits
};

Metrics final_metrics(const Scenario& s, Scheme scheme, const Draws& d) {
  Scenario t = s;
  t.store = {s.iterations - 1};
  const RunResult r = run_scheme(t, scheme, d);
  const IterationRecord& f = r.records.back();
  Metrics m;
  m.names.push_back("J");
  m.values.push_back(f.J);
  for (int j = 0; j < s.dof(); ++j) {
    const std::string js = std::to_string(j + 1);
    m.names.push_back("max|q~_" + js + "|");
    m.values.push_back(f.max_abs_q_err[j]);
    m.names.push_back("max|dq~_" + js + "|");
    m.values.push_back(f.max_abs_dq_err[j]);
    m.names.push_back("max|tau_" + js + "|");
    m.values.push_back(f.max_abs_tau[j]);
    const SignalTable& sig = *f.signals;
    Eigen::Index at = 0;
    sig.data.col(sig.column("tau_" + js)).cwiseAbs().maxCoeff(&at);
    m.tau_peak_time.push_back(sig.data(at, 0));
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const Scenario base = argc > 1 ? load_scenario_file(argv[1]) : paper_scenario();
  Scenario tight = base;
  tight.solver.rtol /= 10;
  tight.solver.atol /= 10;
  Scenario fine = base;
  fine.time.grid_step /= 2;
  validate(tight);
  validate(fine);
  const Draws d = draw_uniform(base.dof(), base.iterations, base.seed);
  std::printf("scenario %s, final iteration k = %d; base rtol %.0e atol %.0e grid %.1e s\n",
              base.name.c_str(), base.iterations - 1, base.solver.rtol, base.solver.atol,
              base.time.grid_step);
  double worst = 0.0;
  for (Scheme sc : {Scheme::kErrorTracking, Scheme::kInitialRectifying}) {
    const Metrics a = final_metrics(base, sc, d), b = final_metrics(tight, sc, d),
                  c = final_metrics(fine, sc, d);
    std::printf("\n%s\n%-14s %14s %14s %12s %14s %12s\n", to_string(sc).c_str(), "metric", "base",
                "rtol/10", "change", "grid/2", "change");
    for (size_t i = 0; i < a.values.size(); ++i) {
      const double e1 = std::abs(b.values[i] - a.values[i]) / std::abs(b.values[i]);
      const double e2 = std::abs(c.values[i] - a.values[i]) / std::abs(c.values[i]);
      worst = std::max({worst, e1, e2});
      std::printf("%-14s %14.6e %14.6e %11.3f%% %14.6e %11.3f%%\n", a.names[i].c_str(), a.values[i],
                  b.values[i], 100 * e1, c.values[i], 100 * e2);
    }
    for (size_t j = 0; j < a.tau_peak_time.size(); ++j)
      std::printf("peak |tau_%zu| at t = %g s (base), %g s (rtol/10), %g s (grid/2)\n", j + 1,
                  a.tau_peak_time[j], b.tau_peak_time[j], c.tau_peak_time[j]);
  }
  std::printf("\nworst relative change: %.3f%% (criterion: < 1%%)\n", 100 * worst);
  return worst < 0.01 ? 0 : 1;
}
