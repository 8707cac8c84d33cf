/// \file
/// \brief The tuner: NLopt search of the gains a TuningSpec names (a scenario file's tuning
/// section).
///
/// It minimises the final-iteration error over common random draws under the arm's limits, then
/// makes a tolerance check and a held-out comparison (docs/guide/tune.md).
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ilc/sim/scenario.hpp"
#include "ilc/tuner/candidate.hpp"

namespace ilc::tuner {

/// \brief How the tuner runs (what does not change its result).
struct TuneOptions {
  int threads = 0;  ///< per candidate's draws; 0: all cores. Results do not depend on it.
  /// \brief InputError naming the option that is not valid.
  void validate() const;
};

/// \brief One evaluation of the run, numbered over the whole run (what history.csv holds, one row
/// each).
struct HistoryRow {
  int eval = 0;          ///< 1, 2, ... over the whole run
  std::string stage;     ///< start, global, local, check, polish, final, holdout-start, holdout-tuned
  ///@{
  double rtol = 0.0, atol = 0.0;  ///< the solver tolerances it was simulated with
  ///@}
  Vec x;                 ///< the searched gains, in TuningSpec::parameters order
  double search_value = 0.0;  ///< what the search minimised: log10(objective), penalised if infeasible
  CandidateResult result;     ///< the candidate's result
};

/// The search value of an infeasible point starts here: log10 of any objective is far below.
constexpr double kInfeasibleSearchBase = 1e3;

/// \brief The best point re-evaluated with rtol and atol ten times tighter.
struct ToleranceCheck {
  ///@{
  double rtol = 0.0, rtol_check = 0.0, atol_check = 0.0;  ///< the tolerance checked, and the tighter pair
  ///@}
  ///@{
  double objective = 0.0, objective_check = 0.0;  ///< the objective at rtol and at the tighter tolerances
  ///@}
  double change = 0.0;  ///< |check - objective| / objective
  bool status_changed = false;  ///< ok / infeasible / failed differs between the two tolerances
  bool passed = false;  ///< change <= 5% and the same status
};

/// \brief What a tuning run found.
struct TuneResult {
  Scenario tuned;                     ///< the input with the best gains, as tuned.yaml holds it (with the spec)
  ///@{
  Vec start_x, best_x;                ///< the start's and the best point's gains
  ///@}
  ///@{
  CandidateResult start, best;        ///< on the training draws, at the final tolerance
  ///@}
  bool feasible = false;              ///< the best point meets every limit
  ///@{
  /// \brief evaluations of the search stages; of the whole run; failed ones; infeasible ones; repeats of
  /// a point already evaluated at the same tolerance and draws (its result reused)
  int search_evaluations = 0, evaluations = 0, failed = 0, infeasible = 0, reused = 0;
  ///@}
  std::string stop_reason;            ///< why the search stopped
  std::vector<ToleranceCheck> checks;  ///< the tolerance checks, in order
  ///@{
  /// \brief The start and the best point on the held-out draws.
  std::optional<CandidateResult> holdout_start, holdout_best;
  ///@}
  std::vector<std::pair<int, double>> best_so_far;  ///< (evaluation, best search value) of the search
  std::vector<int> distinct_values;   ///< per searched gain, the distinct values the start and the search tried
  ///@{
  DrawSet training, holdout;          ///< the draws of the search and of the held-out comparison
  ///@}
  double wall_seconds = 0.0;          ///< the run's wall time
};

/// \brief Thrown once tuning.max_seconds of wall time have passed in this invocation.
///
/// The run stops before its next evaluation, history.csv keeps every finished one, and --resume
/// continues to the result the uninterrupted run reaches (wall time never decides a result).
struct TimeLimitReached : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// \brief Where a run stands after an evaluation, for a progress line.
struct TuneProgress {
  bool replayed = false;        ///< the evaluation came from the replay, not simulated now
  int search_evaluations = 0;   ///< of the stages global and local, so far (the start is not counted)
  int search_budget = 0;        ///< tuning.max_evals
  /// Evaluations still to come, in training evaluations: the search's, a polish's once it begins,
  /// the tolerance check's, the final and the held-out runs (a held-out run counts holdout / training draws).
  double remaining_evaluations = 0.0;
  double best_search_value = HUGE_VAL;  ///< >= kInfeasibleSearchBase: none feasible yet
  int simulated = 0;            ///< evaluations simulated in this invocation
  double simulated_seconds = 0.0;  ///< their wall time
  double elapsed_seconds = 0.0;  ///< since the search began (a resumed run's re-checks excluded)
};

/// \brief What a tuning run reports as it goes; every method is called from the calling thread.
class TuneObserver {
 public:
  virtual ~TuneObserver() = default;
  /// \brief Every evaluation in order, replayed ones included: a history sink keeps the others.
  /// \param row the evaluation
  /// \param progress where the run stands
  virtual void evaluated(const HistoryRow& row, const TuneProgress& progress) { (void)row, (void)progress; }
  /// \brief A replayed evaluation is simulated again to check it.
  /// \param row the evaluation
  /// \param which the best so far, the last, ...
  virtual void rechecking(const HistoryRow& row, const std::string& which) { (void)row, (void)which; }
  /// \brief A tolerance check moved the objective (or the point's status): the search polishes again.
  /// \param check the check
  /// \param status_at_check the point's status at the tighter tolerances
  virtual void polishing(const ToleranceCheck& check, CandidateResult::Status status_at_check) {
    (void)check, (void)status_at_check;
  }
};

/// \brief InputError naming the field for a scenario and spec the tuner cannot run.
///
/// No tuning.parameters, the rk4 plant, an unknown algorithm, a start outside its bounds, or
/// anything either validate() refuses.
/// \param s the scenario
/// \param t the tuning spec
void check_setup(const Scenario& s, const TuningSpec& t);

/// \brief What the result depends on: s without the stored iterations, t without max_seconds,
/// which only stops a run.
///
/// A resumed run must have been started with the same setup.
struct TuneSetup {
  Scenario scenario;  ///< the scenario without the stored iterations
  TuningSpec tuning;  ///< the spec without max_seconds
};
/// \brief The setup of a run.
/// \param s the scenario
/// \param t the tuning spec
/// \return what the result depends on
TuneSetup setup_of(const Scenario& s, const TuningSpec& t);

/// \brief The search, the tolerance checks and the held-out comparison.
///
/// Throws InputError for a bad setup or a replay that does not follow, TimeLimitReached after
/// tuning.max_seconds, and ilc::Interrupted on SIGINT/SIGTERM. Writes nothing: the front end
/// keeps history.csv and the outputs (ilc/front/tune_run.hpp).
/// \param s the scenario
/// \param t the tuning spec
/// \param o the threads
/// \param replay the evaluations of an interrupted run with the same setup, in order: each is
///        checked against the point this run evaluates (and the best, the last and the reported
///        ones simulated again), then the run goes on from where it stopped, to the result the
///        uninterrupted run reaches
/// \param observer told of every evaluation; nullptr: none
/// \return what the run found
TuneResult tune(const Scenario& s, const TuningSpec& t, const TuneOptions& o,
                const std::vector<HistoryRow>& replay = {}, TuneObserver* observer = nullptr);

/// The fraction by which the objective may move at the tolerance check before the tuner refines.
constexpr double kToleranceCheckChange = 0.05;

}  // namespace ilc::tuner
