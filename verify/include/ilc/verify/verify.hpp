// The verifier's entry point: run the scenario's error-tracking scheme, check every claim, and
// rerun any violated claim with refined numerics to tell a real violation from an artefact.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ilc/sim/scenario.hpp"
#include "ilc/verify/claims.hpp"

namespace ilc::verify {

struct Options {
  int property_points = 2000;  // random states for Properties 1 and 2
  int draws = 1;               // Monte Carlo draws: seeds seed, seed + 1, ..., seed + draws - 1
  int threads = 0;             // 0: all cores; the results do not depend on it
};

// Over the draws, for one claim.
struct MonteCarloClaim {
  std::string id;
  int holds = 0;            // draws in which it holds
  double worst_margin = 0;  // and the seed of that draw
  std::uint64_t worst_seed = 0;
  double median_margin = 0;
  // The worst draw's violation rerun with refined numerics (empty when it holds).
  std::string classification;
  double refined_margin = std::numeric_limits<double>::quiet_NaN();
};

struct Report {
  Scenario scenario;
  std::vector<Claim> claims;  // in full for the scenario's own seed (draw 0)
  int draws = 1;
  std::vector<MonteCarloClaim> monte_carlo;  // when draws > 1
  bool all_hold = true;       // in every draw
  double wall_seconds = 0.0;
  // For the page: L_k(t) of draw 0 for a few k on the grid, and draw 0's last signals.
  std::vector<double> grid;
  std::vector<std::pair<int, Vec>> lyapunov_curves;
  std::shared_ptr<const SignalTable> last_signals;
};

Report run(const Scenario& s, const Options& o);

// report.json: every claim, status, margins, worst cases, seed, tolerances, versions.
std::string report_json(const Report& r, const std::string& command_line);

// report.html: one self-contained page (inline SVG plots made with gnuplot in scratch_dir):
// the claims table, the Monte Carlo table, margins against iteration, L_k(t) for several k, the
// worst case's signals and the commands that replay it.
std::string report_html(const Report& r, const std::string& command_line,
                        const std::string& scenario_arg, const std::string& scratch_dir);

}  // namespace ilc::verify
