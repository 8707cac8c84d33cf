/// \file
/// \brief Bounded derivative-free minimisation with NLopt, by algorithm name.
///
/// With inequality constraints, log-scaled dimensions, an optional global-then-local polish,
/// evaluation and time budgets and a reproducible random seed. Shared by the falsifier and the
/// tuner.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc::opt {

/// \brief One evaluation: the objective f and the constraints g (feasible when every g_i <= 0).
///
/// A non-finite f marks a failed evaluation (infeasible, worse than any violation).
struct Evaluation {
  double f = HUGE_VAL;  ///< the objective
  Vec g;  ///< the constraints, feasible when every g_i <= 0
};

/// \brief The algorithm and the budgets of a search.
struct SearchOptions {
  /// An NLopt name without the NLOPT_ prefix, or GLOBAL+LOCAL (such as GN_DIRECT_L+LN_SBPLX): the
  /// local algorithm polishes from the global stage's best point.
  std::string algorithm = "LN_SBPLX";
  int max_evaluations = 200;     ///< of both stages together
  double local_fraction = 0.3;   ///< GLOBAL+LOCAL: the local stage's share of max_evaluations
  double max_seconds = 0.0;      ///< 0: no limit
  double stop_at = -HUGE_VAL;    ///< stop once f <= stop_at at a feasible point (NLopt's stopval)
  /// Local stages stop when a step moves every coordinate less than this: in log x on log-scaled
  /// dimensions, as a fraction of upper - lower on linear ones. 0: no such stop.
  double xtol_abs = 0.0;
  std::uint64_t seed = 1;        ///< for the stochastic algorithms
  std::vector<bool> log_scale;   ///< per dimension: search log(x) (positive bounds); empty: all linear
  /// Algorithms without native constraint support (and every algorithm for a failed point) see
  /// F = infeasible_base + min(sum of violations, infeasible_base) for an infeasible point and
  /// 3 infeasible_base for a failed one, so the objective must stay below infeasible_base where
  /// feasible. LN_COBYLA, GN_ISRES, GN_ORIG_DIRECT(_L) get the constraints natively.
  double infeasible_base = 1e3;
  std::function<void(const std::string&)> on_stage;  ///< called with "global" or "local" at each start
};

/// \brief What a search found.
struct SearchResult {
  Vec x;               ///< best point: the feasible one with the least f, else the least violation
  Evaluation best;     ///< its evaluation
  double f = HUGE_VAL; ///< its penalised value (= best.f when feasible)
  bool feasible = false;  ///< whether x is feasible
  int evaluations = 0;    ///< evaluations of f made
  std::string stop_reason;  ///< why the search stopped
};

/// \brief Penalised value of an evaluation, as the search ranks it.
/// \param e the evaluation
/// \param infeasible_base SearchOptions::infeasible_base
/// \return f when feasible, else the penalty above
double penalized(const Evaluation& e, double infeasible_base);

/// \brief Throws InputError naming `field` when `name` is not a derivative-free NLopt algorithm or
/// a GLOBAL+LOCAL pair of them.
/// \param name the algorithm's name
/// \param field names the setting in the message
void check_algorithm(const std::string& name, const std::string& field);

/// \brief Minimises f over [lower, upper] from x0 subject to g(x) <= 0.
///
/// Throws InputError for an unknown algorithm or inconsistent bounds; exceptions thrown by f end
/// the search and propagate.
/// \param f the objective and constraints at a point
/// \param num_constraints the length of Evaluation::g
/// \param lower the lower bounds
/// \param upper the upper bounds
/// \param x0 the start
/// \param o the algorithm and the budgets
/// \return the best point
SearchResult minimize(const std::function<Evaluation(const Vec&)>& f, int num_constraints,
                      const Vec& lower, const Vec& upper, const Vec& x0, const SearchOptions& o);

/// \brief Unconstrained: a non-finite f is the worst value.
/// \param f the objective
/// \param lower the lower bounds
/// \param upper the upper bounds
/// \param x0 the start
/// \param o the algorithm and the budgets
/// \return the best point
SearchResult minimize(const std::function<double(const Vec&)>& f, const Vec& lower,
                      const Vec& upper, const Vec& x0, const SearchOptions& o);

}  // namespace ilc::opt
