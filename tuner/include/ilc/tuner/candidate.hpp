/// \file
/// \brief One candidate of the tuner: the scenario with some gains replaced, simulated on a fixed
/// set of draws (common random numbers), scored by the tuning objective and checked against the
/// arm's limits.
///
/// A deterministic function of the gains and the solver tolerance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"
#include "ilc/tuner/spec.hpp"

namespace ilc::tuner {

/// \brief The scenario with the searched gains set to x.
/// \param s the scenario
/// \param t the tuning spec (its parameters)
/// \param x the gains, in the order of t.parameters
/// \return s with those gains
Scenario with_gains(const Scenario& s, const TuningSpec& t, const Vec& x);
/// \brief The searched gains' current values in s.
/// \param s the scenario
/// \param t the tuning spec (its parameters)
/// \return the gains, in the order of t.parameters
Vec gains_of(const Scenario& s, const TuningSpec& t);

/// \brief The objective of one draw, from its final iteration (TuningSpec's definitions).
/// \param t the tuning spec (its objective)
/// \param g the candidate's gains
/// \param last the draw's final iteration
/// \return the draw's objective
double draw_objective(const TuningSpec& t, const Gains& g, const IterationRecord& last);
/// \brief Mean, worst, or the nearest-rank quantile: the smallest value with at least ceil(p N)
/// draws at or below it.
/// \param t the tuning spec (its aggregate)
/// \param per_draw the N draws' objectives
/// \return the aggregate
double aggregate(const TuningSpec& t, std::vector<double> per_draw);

/// \brief One candidate's score and what the limits constrain.
struct CandidateResult {
  /// \brief How the candidate came out.
  enum class Status {
    kOk,          ///< simulated, within every limit
    kInfeasible,  ///< simulated, beyond a limit
    kFailed       ///< not simulated to the end (the solver failed, a non-finite metric)
  } status = Status::kOk;  ///< how the candidate came out
  std::string reason;            ///< why infeasible or failed
  double objective = HUGE_VAL;   ///< aggregated over the draws; HUGE_VAL when failed
  std::vector<double> per_draw;  ///< each draw's objective
  ///@{
  /// \brief Max over draws and iterations k = 0..K-1, per joint: what the limits constrain.
  Vec peak_torque, torque_rate, torque_rms;
  ///@}
  double wall_seconds = 0.0;  ///< the candidate's wall time
};
/// \brief The status's name. \param s the status \return "ok", "infeasible" or "failed"
std::string to_string(CandidateResult::Status s);

/// \brief The number of constraints: one per joint of every limit the scenario gives.
/// \param l the limits
/// \return the number of constraints
int num_constraints(const ArmLimits& l);
/// \brief The limits as constraints g_i = value / limit - 1 <= 0, in the order torque,
/// torque_rate, torque_rms, joint by joint, over the limits the scenario gives.
/// \param l the limits
/// \param r the candidate
/// \return g
Vec constraints(const ArmLimits& l, const CandidateResult& r);
/// \brief The constraint names in that order, such as torque_2.
/// \param l the limits
/// \return the names
std::vector<std::string> constraint_names(const ArmLimits& l);

/// \brief The draws of a candidate: draw d runs with seed base + d.
///
/// Draw 0 of the training set uses the scenario's own explicit draws when it has them (as
/// `ilc verify` does).
struct DrawSet {
  std::uint64_t first_seed = 0;  ///< the seed of draw 0 (the base)
  int count = 1;                 ///< the number of draws
  bool scenario_draws_first = true;  ///< draw 0 uses the scenario's explicit draws when it has them
};

/// \brief Simulates the error-tracking scheme of s on the draws, scored by t's objective.
///
/// The result does not depend on the thread count or the machine. A solver failure (more than
/// solver.max_steps steps in an iteration, a step below solver.min_step, CVODES giving up) or a
/// non-finite metric gives kFailed with its reason, never an exception; SIGINT/SIGTERM throw
/// ilc::Interrupted.
/// \param s the scenario with the candidate's gains
/// \param t the tuning spec (objective, aggregate)
/// \param draws the draws
/// \param threads in parallel on this many threads (0: all cores)
/// \param as_simulate with the Lyapunov quadratures, as `ilc simulate` and `ilc verify` run, so
/// that the figures are theirs bit for bit; false: without, about a quarter faster, the metrics
/// differing slightly (CVODES's error test covers the quadratures, so its steps differ)
/// \return the candidate's score and limits
CandidateResult evaluate_candidate(const Scenario& s, const TuningSpec& t, const DrawSet& draws, int threads,
                                   bool as_simulate);

}  // namespace ilc::tuner
