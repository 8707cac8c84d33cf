/// \file
/// \brief The claims of the paper that `ilc verify` checks.
///
/// Each as a Claim with a status, a margin (>= 0 exactly when the claim holds, in the claim's
/// unit) and where the worst case sits.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ilc/model/manipulator.hpp"
#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc::verify {

/// \brief One claim checked on a run: whether it holds, by what margin, and where the worst case is.
struct Claim {
  std::string id;         ///< e.g. "bound_q"
  std::string statement;  ///< the claim with its equation number
  bool holds = true;      ///< whether it holds
  bool checked = true;    ///< false: the run could not decide it (e.g. K < 2); then holds is false too
  double margin = 0.0;    ///< >= 0 iff holds; a non-finite margin is a violation
  double scale = 1.0;     ///< what the margin is measured against (margin / scale is relative)
  std::string unit;       ///< the margin's unit
  std::string worst_at;   ///< "k = 20, t = 1.954 s, joint 2": where margin / scale is smallest
  std::vector<double> per_iteration;  ///< margin of each iteration, where the claim is per iteration
  int first_holding_iteration = -1;   ///< from which the claim holds through the last; -1 never
  /// For a violation: the same claim rerun with tolerances ten times tighter and half the grid.
  double refined_margin = std::numeric_limits<double>::quiet_NaN();
  std::string classification;  ///< "", "real", "numerical artefact", "inconclusive"
  std::string note;            ///< a remark on the result (e.g. why it was not checked, the trend over k)
};

/// \brief Claim 1. Property 1, x^T (Mdot - 2C) x = 0, and Property 2, W theta = M v' + C v + G.
///
/// Tolerance 1e-10 relative: exact identities, so only rounding may remain.
/// \param model the arm
/// \param seed of the random states
/// \param points the number of random states
/// \param along signal tables whose every grid state is checked too
/// \return the claims
std::vector<Claim> check_properties(const Manipulator& model, std::uint64_t seed, int points,
                                    const std::vector<const SignalTable*>& along);

/// \brief Claims 2-5 on one run of the error-tracking scheme.
///
/// Characteristics (a)-(c) and V_k(0) = 0; the bounds (36) and (35) per iteration; the decrease
/// (21)/(27), the sum bound (28) and the bound on L_0 (Part B); and the boundedness of the
/// signals.
/// \param s the scenario run
/// \param run its records, recorded with RunOptions::keep_lyapunov and the quadratures on
/// \return the claims
std::vector<Claim> check_run(const Scenario& s, const RunResult& run);

/// \brief What check_run returns when the run itself failed (a non-finite state, a solver failure).
///
/// The same claims in the same order, "bounded" violated with the reason, the others not checked.
/// \param why the failure
/// \return the claims
std::vector<Claim> failed_run_claims(const std::string& why);

/// \brief L_k(t_i) of (21) from a record's Lyapunov trace.
/// \param s the scenario (its gains)
/// \param r the record, with its Lyapunov trace
/// \return L_k at every grid point
Vec lyapunov_functional(const Scenario& s, const IterationRecord& r);

}  // namespace ilc::verify
