/// \file
/// \brief The files a simulation run writes (docs/guide/simulate.md): iterations.csv,
/// `signals_k<K>.csv`, draws.csv and summary.json.
///
/// Built from records, never from inside the solver.
#pragma once

#include <string>
#include <vector>

#include "ilc/sim/draws.hpp"
#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc {

/// \brief Where a run's inputs came from, for summary.json.
struct RunInfo {
  std::string scenario_source;  ///< file path or "embedded paper scenario"
  std::string draws_source;     ///< "seed" or the replayed file
  std::string command_line;     ///< the command that ran
  double wall_seconds = 0.0;    ///< the run's wall time
};

/// \brief iterations.csv: one row per iteration and scheme.
///
/// Columns scheme, k, J, `max_abs_q_err_<j>`, `max_abs_dq_err_<j>`, `max_abs_tau_<j>`, steps,
/// rhs_evals, then the rest of IterationRecord.
/// \param runs the schemes' runs
/// \param n joints
/// \return the file's text
std::string iterations_csv(const std::vector<RunResult>& runs, int n);
/// \brief `signals_k<K>.csv`: rows of every run that stored iteration k, with a leading scheme
/// column.
/// \param runs the schemes' runs
/// \param k the iteration
/// \return the file's text
std::string signals_csv(const std::vector<RunResult>& runs, int k);
/// \brief summary.json.
/// \param s the scenario
/// \param runs the schemes' runs
/// \param info where the inputs came from
/// \return the file's text
std::string summary_json(const Scenario& s, const std::vector<RunResult>& runs, const RunInfo& info);
/// \brief The scenario with every setting, as JSON text (summary.json's "scenario", other reports').
/// \param s the scenario
/// \return the JSON text
std::string scenario_json_text(const Scenario& s);
/// \brief Toolkit, SUNDIALS, Eigen and compiler versions, as JSON text. \return the JSON text
std::string versions_json_text();

/// \brief Writes all of the above into dir (which must exist), each file atomically.
///
/// Callers that need the whole set to appear at once write into a StagedOutput
/// (ilc/front/output_folder.hpp).
/// \param dir the folder
/// \param s the scenario
/// \param draws the run's draws
/// \param runs the schemes' runs
/// \param info where the inputs came from
/// \return the paths written
std::vector<std::string> write_results(const std::string& dir, const Scenario& s,
                                       const Draws& draws, const std::vector<RunResult>& runs,
                                       const RunInfo& info);

}  // namespace ilc
