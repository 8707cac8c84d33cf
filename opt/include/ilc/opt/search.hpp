// Bounded derivative-free minimisation with NLopt, by algorithm name, with evaluation and time
// budgets and a reproducible random seed. An objective that throws ends the search cleanly.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "ilc/core/types.hpp"

namespace ilc::opt {

struct SearchOptions {
  std::string algorithm = "LN_SBPLX";  // any NLopt name without the NLOPT_ prefix
  int max_evaluations = 200;
  double max_seconds = 0.0;            // 0: no limit
  double stop_at = -HUGE_VAL;          // stop once f <= stop_at (NLopt's stopval)
  std::uint64_t seed = 1;              // for the stochastic algorithms
};

struct SearchResult {
  Vec x;               // best point
  double f = HUGE_VAL; // its value
  int evaluations = 0;
  std::string stop_reason;
};

// Minimises f over [lower, upper] from x0. Throws InputError for an unknown algorithm name or
// inconsistent bounds.
SearchResult minimize(const std::function<double(const Vec&)>& f, const Vec& lower,
                      const Vec& upper, const Vec& x0, const SearchOptions& o);

}  // namespace ilc::opt
