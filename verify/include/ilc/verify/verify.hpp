/// \file
/// \brief The verifier's entry point: run the scenario's error-tracking scheme, check every claim,
/// and rerun any violated claim with refined numerics to tell a real violation from an artefact.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ilc/sim/scenario.hpp"
#include "ilc/verify/claims.hpp"

namespace ilc::verify {

/// \brief What `ilc verify` runs: the property points, the Monte Carlo draws, the threads.
struct Options {
  int property_points = 2000;  ///< random states for Properties 1 and 2
  int draws = 1;               ///< Monte Carlo draws: seeds seed, seed + 1, ..., seed + draws - 1
  int threads = 0;             ///< 0: all cores; the results do not depend on it
  /// \brief InputError naming the option (--draws, --property-points, --threads) that is not valid.
  void validate() const;
};

/// \brief --falsify: an adversarial search (NLopt) over the scenario's uncertainty for the case
/// that minimises one claim's relative margin.
///
/// The search covers every iteration's initial-state draws of (45) within their ranges and, with
/// shape_knots M > 0, every iteration's disturbance shape within its bound (M knots per joint in
/// [-1, 1] times d_{j,m}, linear between them); with M = 0 the disturbance keeps its model and
/// only its scale draws are searched.
struct FalsifyOptions {
  std::string claim = "lyapunov_decrease";  ///< a claim of check_run
  int budget = 200;                         ///< simulations
  std::string algorithm = "LN_SBPLX";       ///< an NLopt algorithm (ilc::opt::SearchOptions::algorithm)
  std::uint64_t seed = 1;                   ///< for stochastic algorithms
  int shape_knots = 9;                      ///< 0: search the model's disturbance scales instead
  /// \brief InputError naming the option (--claim, --algorithm, --budget, --shape-knots) that is not
  /// valid: checked before any simulation.
  void validate() const;
};

/// \brief What the falsifier found.
struct FalsifyResult {
  ///@{
  std::string claim, algorithm, stop_reason;  ///< the claim searched, the algorithm, why it stopped
  ///@}
  double start_margin = 0;   ///< relative margin at the start: the scenario's own draws (with shapes,
                             ///< its disturbance sampled at the knots)
  double worst_margin = 0;   ///< relative margin of the worst case found
  int simulations = 0;       ///< simulations made
  int failed_simulations = 0;  ///< candidates the solver could not simulate (reported, not scored)
  int first_violation = -1;  ///< simulations until the first violation; -1: none found
  Scenario worst;            ///< the worst case, with explicit run.draws
  std::shared_ptr<const SignalTable> worst_signals;  ///< its last iteration
};

/// \brief Over the draws, for one claim.
struct MonteCarloClaim {
  std::string id;           ///< the claim (Claim::id)
  int holds = 0;            ///< draws in which it holds
  int unchecked = 0;        ///< draws that could not decide it (their simulation failed)
  double worst_margin = 0;  ///< the smallest relative margin (margin / scale) over the draws
  std::uint64_t worst_seed = 0;  ///< the seed of the draw with worst_margin
  double median_margin = 0;  ///< relative
  /// The worst draw's violation rerun with refined numerics (empty when it holds).
  std::string classification;
  /// The refined rerun's margin (NaN when the claim holds).
  double refined_margin = std::numeric_limits<double>::quiet_NaN();
};

/// \brief Everything `ilc verify` found: the claims, the Monte Carlo table, the page's curves.
struct Report {
  Scenario scenario;          ///< the scenario verified
  std::vector<Claim> claims;  ///< in full for the scenario's own seed (draw 0)
  int draws = 1;              ///< the number of draws
  std::vector<MonteCarloClaim> monte_carlo;  ///< when draws > 1
  bool all_hold = true;       ///< in every draw
  double wall_seconds = 0.0;  ///< the verification's wall time
  /// For the page: the grid of draw 0's L_k(t) curves.
  std::vector<double> grid;
  std::vector<std::pair<int, Vec>> lyapunov_curves;  ///< (k, L_k(t) on the grid) of draw 0 for a few k
  std::shared_ptr<const SignalTable> last_signals;  ///< of the draw with the largest position error
  std::uint64_t last_signals_seed = 0;  ///< that draw's seed
  std::optional<FalsifyResult> falsified;  ///< with --falsify
};

/// \brief Runs the scenario's error-tracking scheme on every draw and checks every claim.
/// \param s the scenario
/// \param o property points, draws, threads
/// \return the report
Report run(const Scenario& s, const Options& o);

/// \brief The adversarial search of FalsifyOptions.
/// \param s the scenario
/// \param o the claim, the budget and the search
/// \return the worst case found
FalsifyResult falsify(const Scenario& s, const FalsifyOptions& o);

}  // namespace ilc::verify
