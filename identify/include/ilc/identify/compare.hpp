/// \file
/// \brief What the adaptive law learns against what identification gives.
///
/// The error-tracking ILC's theta_k(t) per iteration (time average and spread on [t_h, T]), and
/// the ILC run twice, from thetahat_{-1} = 0 as in the paper and warm-started from an identified
/// theta, over several sequences of draws (one sequence is too noisy to rank the two: J_k jumps by
/// 2x between neighbouring iterations).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc::identify {

/// \brief The theta the adaptive law learned in iteration k.
struct LearnedTheta {
  int k = 0;  ///< the iteration
  ///@{
  Vec mean, spread;  ///< per component: mean and standard deviation of theta_k(t_i), t_i in [t_h, T]
  ///@}
};

/// \brief One ILC run: the learned theta and the record of every iteration.
struct IlcHistory {
  std::vector<LearnedTheta> learned;     ///< per iteration
  std::vector<IterationRecord> records;  ///< per iteration
};

/// \brief Runs the scenario's error-tracking scheme with its draws (run.seed), recording the
/// learned theta of every iteration.
/// \param s the scenario
/// \param theta_init thetahat_{-1} (empty: the paper's 0)
/// \param options as for run_scheme
/// \return the run
IlcHistory run_learning(const Scenario& s, const Vec& theta_init, const RunOptions& options = {});

/// \brief Per sequence of draws, warm over cold.
struct WarmStartRatios {
  ///@{
  double J_first = 0, J_last = 0;    ///< J_0 and J_{K-1}
  ///@}
  double J_mean_second_half = 0;     ///< mean of J_k over k >= K / 2
  double max_q_err_last = 0;         ///< max over joints of max|q~| at k = K - 1
};

/// \brief The cold and the warm-started run on one sequence of draws.
struct DrawComparison {
  std::uint64_t seed = 0;  ///< the sequence's seed
  ///@{
  IlcHistory cold, warm;  ///< from thetahat_{-1} = 0, and warm-started
  ///@}
  WarmStartRatios ratios;  ///< warm over cold
};

/// \brief The comparison over several sequences of draws.
struct Comparison {
  Vec warm_theta;                      ///< the identified theta the warm runs start from
  std::string warm_from;               ///< the method that gave it
  std::vector<std::string> parameter_names;  ///< of theta, the arm's
  std::vector<DrawComparison> draws;   ///< seeds run.seed, run.seed + 1, ...
  WarmStartRatios median;              ///< medians over the draws
  ///@{
  std::vector<double> J_median_cold, J_median_warm;  ///< per iteration k: J_k's median over the draws
  ///@}
};

/// \brief The comparison on `draws` sequences of draws (seeds s.seed .. s.seed + draws - 1).
/// \param s the scenario
/// \param theta the identified theta to warm-start from
/// \param from the method that gave it
/// \param draws the number of sequences
/// \param options as for run_scheme
/// \return the comparison
Comparison compare_warm_start(const Scenario& s, const Vec& theta, const std::string& from, int draws,
                              const RunOptions& options = {});

}  // namespace ilc::identify
