/// \file
/// \brief A scenario file's `tuning` section: what `ilc tune` searches and minimises, as plain
/// data.
///
/// The tuner's own, so the core knows nothing of it; the front end reads and writes it next to
/// the scenario (ilc/front/scenario_file.hpp). See examples/paper_2link/scenario.yaml for every
/// key.
#pragma once

#include <string>
#include <vector>

#include "ilc/sim/scenario.hpp"

namespace ilc::tuner {

/// \brief One searched gain: a tunable row of kGainFields (mu, gamma1, gamma2, alpha, phi), with
/// its bounds.
struct TunedParameter {
  std::string name;  ///< the gain's key
  ///@{
  double lower = 0.0, upper = 0.0;  ///< the search box
  ///@}
  bool log_scale = true;  ///< searched as log(x): the gains are positive and span decades
};

/// \brief What the search minimises.
enum class TuningObjective {
  kTracking,   ///< the final iteration's tracking error e (TuningSpec::measure)
  kBoundRatio  ///< the worst ratio of max|q~|, max|dq~| on [t_h, T] to Theorem 1's bounds
};
/// \brief The measure of |q~| (and |dq~|) on [t_h, T].
enum class ErrorMeasure {
  kMax,  ///< the maximum
  kRms   ///< the RMS
};
/// \brief How the joints' errors combine.
enum class JointCombination {
  kWorst,     ///< the worst joint
  kEuclidean  ///< the Euclidean norm over the joints
};
/// \brief How the draws' values combine.
enum class DrawAggregate {
  kMean,     ///< their mean
  kWorst,    ///< the worst
  kQuantile  ///< a quantile (TuningSpec::quantile)
};

/// \brief The `tuning` section.
struct TuningSpec {
  std::vector<TunedParameter> parameters;  ///< empty: the scenario has no tuning section
  TuningObjective objective = TuningObjective::kTracking;  ///< what the search minimises
  /// kTracking: e = measure(q~) + velocity_weight * measure(dq~) at the final iteration, where
  /// measure is the max or RMS over [t_h, T] of the worst joint or of the Euclidean norm.
  ErrorMeasure measure = ErrorMeasure::kMax;
  JointCombination joints = JointCombination::kWorst;  ///< the worst joint or the Euclidean norm
  double velocity_weight = 0.0;  ///< s
  DrawAggregate aggregate = DrawAggregate::kMean;  ///< over the draws (kBoundRatio: always worst)
  double quantile = 0.9;         ///< for kQuantile, in (0, 1]
  int draws = 4;                 ///< common random numbers: seeds S..S+draws-1 for every candidate
  int holdout_draws = 8;         ///< seeds S+draws..S+draws+holdout-1, never seen by the search
  std::string algorithm = "GN_DIRECT_L+LN_SBPLX";  ///< NLopt names; GLOBAL+LOCAL: polish after
  /// Evaluations of the search (the tolerance check and held-out runs come on top).
  int max_evals = 300;
  /// Wall time of one invocation, s; 0: none. It stops the run (resumable), never decides a result:
  /// a candidate fails only by solver.max_steps, solver.min_step or a solver error.
  double max_seconds = 0.0;
  double local_fraction = 0.3;   ///< share of max_evals given to the local polish of GLOBAL+LOCAL
};

/// \brief The scenario file's word for an objective.
/// \param o the objective
/// \return tracking | bound-ratio
std::string to_string(TuningObjective o);

/// \brief InputError "scenario: tuning.FIELD ..." for the first rule t breaks (in field order), as
/// ilc::validate does for the scenario's own sections.
/// \param t the section
/// \param s the scenario t tunes: no rule depends on it yet, but a spec is only valid for a
/// scenario
void validate(const TuningSpec& t, const Scenario& s);

}  // namespace ilc::tuner
