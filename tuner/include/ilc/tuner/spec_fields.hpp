/// \file
/// \brief The tuner's section of a scenario file, `tuning`, as a field table (ilc/core/fields.hpp):
/// the reader, the writer, validate() and the key reference all visit it.
#pragma once

#include "ilc/core/fields.hpp"
#include "ilc/tuner/spec.hpp"

namespace ilc::tuner::fields {

using ilc::fields::Choice;
using ilc::fields::Need;
using ilc::fields::Rule;

/// \brief The words of tuning.parameters.GAIN.scale.
inline constexpr Choice<bool> kScales[] = {{"log", true}, {"linear", false}};

/// \brief tuning.parameters.GAIN: one searched gain's bounds.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam P TunedParameter, const or not
/// \param v the visitor
/// \param p the section
template <class V, class P>
void describe_tuned_parameter(V&& v, P& p) {
  v.number("lower", p.lower, Need::kRequired, Rule::kPositive, "the search box's lower bound; must be < upper");
  v.number("upper", p.upper, Need::kRequired, Rule::kPositive, "the search box's upper bound");
  v.choice("scale", p.log_scale, kScales, Need::kOptional, "searched as log(x) (the gains span decades) or as x");
}

/// \brief The words of tuning.objective.
inline constexpr Choice<TuningObjective> kObjectives[] = {{"tracking", TuningObjective::kTracking},
                                                          {"bound-ratio", TuningObjective::kBoundRatio}};
/// \brief The words of tuning.error.measure.
inline constexpr Choice<ErrorMeasure> kMeasures[] = {{"max", ErrorMeasure::kMax}, {"rms", ErrorMeasure::kRms}};
/// \brief The words of tuning.error.joints.
inline constexpr Choice<JointCombination> kJoints[] = {{"worst", JointCombination::kWorst},
                                                       {"euclidean", JointCombination::kEuclidean}};
/// \brief The words of tuning.aggregate.
inline constexpr Choice<DrawAggregate> kAggregates[] = {
    {"mean", DrawAggregate::kMean}, {"worst", DrawAggregate::kWorst}, {"quantile", DrawAggregate::kQuantile}};

/// \brief `tuning`: the search, its objective, the draws and the budgets (each searched gain's
/// bounds by describe_tuned_parameter()).
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam T TuningSpec, const or not
/// \param v the visitor
/// \param t the section
template <class V, class T>
void describe_tuning(V&& v, T& t) {
  v.structured("parameters", Need::kRequired, "mapping of gain to {lower, upper, scale}",
               "the gains searched (any of mu, gamma1, gamma2, alpha, phi), each with its bounds "
               "(tuning.parameters.GAIN); the others keep their controller values");
  v.choice("objective", t.objective, kObjectives, Need::kOptional,
           "tracking: the final iteration's error; bound-ratio: the worst ratio of max|q~|, max|dq~| on "
           "[t_h, T] to Theorem 1's bounds phi/alpha, 2 phi (always the worst draw)");
  v.section("error", Need::kOptional, "the tracking objective's error", [&](auto& w) {
    w.choice("measure", t.measure, kMeasures, Need::kOptional, "of |q~| (and |dq~|) on [t_h, T]");
    w.choice("joints", t.joints, kJoints, Need::kOptional, "the worst joint, or the Euclidean norm over joints");
    w.number("velocity_weight", t.velocity_weight, Need::kOptional, Rule::kNonNegative,
             "s: e = measure(q~) + this x measure(dq~)");
  });
  v.choice("aggregate", t.aggregate, kAggregates, Need::kOptional, "over the training draws");
  v.number("quantile", t.quantile, Need::kOptional, Rule::kHalfOpenUnit, "for aggregate: quantile");
  v.integer("draws", t.draws, 1, 100000, Need::kOptional,
            "training draws, seeds run.seed .. run.seed + draws - 1, the same for every candidate");
  v.integer("holdout_draws", t.holdout_draws, 0, 100000, Need::kOptional,
            "held-out draws after them, never seen by the search, that the tuned gains must pass");
  v.text("algorithm", t.algorithm, Need::kOptional,
         "NLopt algorithm names; GLOBAL+LOCAL polishes the global search's best point locally");
  v.integer("max_evals", t.max_evals, 1, 100000000L, Need::kOptional,
            "evaluations of the search (the tolerance check and the held-out runs come on top)");
  v.number("max_seconds", t.max_seconds, Need::kOptional, Rule::kNonNegative,
           "s of wall time for one invocation, which then stops resumably; 0: none. It never decides a result");
  v.number("local_fraction", t.local_fraction, Need::kOptional, Rule::kOpenUnit,
           "share of max_evals for the local polish of GLOBAL+LOCAL");
}

}  // namespace ilc::tuner::fields
