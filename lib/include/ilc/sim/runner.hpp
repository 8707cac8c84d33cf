/// \file
/// \brief The iteration loop.
///
/// One iteration is a pure function of (scenario, learned signals of k-1, draws of k); run_scheme
/// loops it for k = 0..K-1.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ilc/control/closed_loop.hpp"
#include "ilc/plant/cvodes_plant.hpp"
#include "ilc/sim/draws.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc {

/// \brief Signals of one iteration on the grid, one row per grid point.
struct SignalTable {
  std::vector<std::string> columns;  ///< the columns' names
  Mat data;  ///< grid points x columns
  /// \brief The index of a column; throws std::out_of_range if absent.
  /// \param name the column's name
  /// \return its index
  int column(const std::string& name) const;
};

/// \brief The pieces of the Lyapunov functional L_k = V_k + theta_err_integral / (2 gamma1) +
/// dbar_err_integral / (2 gamma2) (21), one entry per grid point.
///
/// The integrals are NaN without quadratures.
struct LyapunovTrace {
  Vec V;                   ///< V_k = 1/2 s_phi^T M s_phi (12)
  Vec theta_err_integral;  ///< int_0^t |theta_k - theta|^2, the parameter term of (21)
  Vec dbar_err_integral;   ///< int_0^t sum_j (d_{j,m} - dhat_{j,k})^2, the disturbance term of (21)
  Vec s_phi_sq_integral;   ///< int_0^t s_phi^T s_phi
  Vec s_phi_sq;            ///< s_phi^T s_phi, whose sum over j < k bounds L_k in (28)
  Vec min_eig_M;           ///< the smallest eigenvalue of M(q): lambda_m of (28) is their minimum

  /// \brief Whether the trace holds nothing. \return true when empty
  bool empty() const { return V.size() == 0; }
  /// \brief Every field, uninitialised. \param points the number of grid points
  void resize(Eigen::Index points);
  /// \brief Every field, zero. \param points the number of grid points
  void setZero(Eigen::Index points);
};

/// \brief What one iteration of one scheme gives: its metrics, solver statistics and, when kept,
/// its Lyapunov trace and signals.
struct IterationRecord {
  Scheme scheme = Scheme::kErrorTracking;  ///< the scheme
  int k = 0;                       ///< the iteration
  Vec draws;                       ///< r1..r{3n} of this iteration
  ///@{
  Vec q0, dq0;                     ///< its initial state
  ///@}
  double J = 0.0;                  ///< max_t |s_phi_k(t)| (Euclidean), on the grid
  ///@{
  Vec max_abs_q_err, max_abs_dq_err;  ///< per joint, max |q~|, |dq~| on [t_h, T]
  ///@}
  Vec max_abs_s;                   ///< per joint, max |s| on [0, T] (claim (35))
  Vec max_abs_tau;                 ///< per joint, max |tau| on [0, T], over the grid points
  /// per joint, max |tau| over the grid points, the learned signals' t = 0+ layer nodes and the
  /// ends of the solver's steps shorter than the node interval they end in: the peak a grid
  /// misses in a fast transient (what limits.torque is checked against)
  Vec peak_abs_tau;
  ///@{
  Vec rms_q_err, rms_dq_err;       ///< per joint, RMS of q~, dq~ over the grid points in [t_h, T]
  ///@}
  double max_norm_q_err = 0.0;     ///< max ||q~(t)|| (Euclidean) on [t_h, T]
  double max_norm_dq_err = 0.0;    ///< max ||dq~(t)|| on [t_h, T]
  Vec rms_tau;                     ///< per joint, RMS of tau over the grid points in [0, T]
  Vec max_tau_rate;                ///< per joint, max |tau(t_i+1) - tau(t_i)| / grid step (N m/s)
  double max_abs_theta = 0.0;      ///< max_{t,i} |theta_k,i(t)|
  double max_dhat = 0.0;           ///< max_{t,j} dhat_{j,k}(t)
  double ise_q = 0.0;              ///< int_0^T |q~|^2 dt (CVODES quadrature; NaN when off)
  SolverStats stats;               ///< the plant's counters over the iteration
  double wall_seconds = 0.0;       ///< the iteration's wall time
  /// Empty unless RunOptions::keep_lyapunov.
  LyapunovTrace lyapunov;
  std::shared_ptr<const SignalTable> signals;  ///< only for stored iterations
};

/// Called after each iteration with its record and the run's number of iterations.
using ProgressFn = std::function<void(const IterationRecord&, int total)>;

/// \brief What a run computes beyond the metrics, and how it starts.
struct RunOptions {
  /// The Lyapunov integrals of (21) and the integral error as CVODES quadratures. The verifier
  /// needs them; they cost about a quarter of a run (measured, bench/bench_paper), so a caller
  /// that only needs the metrics (e.g. a tuner) can switch them off.
  bool quadratures = true;
  /// Keep the Lyapunov pieces of every grid point in each record (IterationRecord::lyapunov):
  /// 48 bytes per grid point and iteration, which the verifier needs and nothing else does.
  bool keep_lyapunov = false;
  /// thetahat_{-1}(t) for every t: empty is the paper's 0; an identified theta is a warm start.
  Vec theta_init;
  ProgressFn progress;  ///< run_scheme and run_schemes: after each iteration; empty: none
};

/// \brief Runs the iterations of one scheme, keeping the learned signals between them.
class SchemeRunner {
 public:
  /// \brief A runner before iteration 0 (thetahat_{-1} from options.theta_init).
  /// \param s the scenario
  /// \param scheme the scheme
  /// \param options quadratures, Lyapunov trace, warm start
  SchemeRunner(const Scenario& s, Scheme scheme, const RunOptions& options = {});

  /// \brief Iteration k with draws r_k, from the learned signals now held; afterwards learned()
  /// holds those of iteration k.
  /// \param k the iteration
  /// \param r_k its draws, 3n
  /// \param keep_signals store its signal table in the record (IterationRecord::signals)
  /// \return the iteration's record
  IterationRecord run_iteration(int k, const Vec& r_k, bool keep_signals);

  /// \brief The learned signals now held. \return those of the last iteration run
  const LearnedSignals& learned() const { return prev_; }

 private:
  IterationInputs inputs(int k, const Vec& r_k, const IterationRecord& rec) const;
  void learn(int node, const ClosedLoopPoint& p);  // the ILC memory: next_ at one node

  Scenario s_;
  RunOptions opt_;
  std::shared_ptr<const Manipulator> model_;
  ClosedLoop loop_;
  std::unique_ptr<Plant> plant_;
  LearnedSignals prev_, next_;
};

/// \brief The iterations of one scheme's run.
struct RunResult {
  Scheme scheme = Scheme::kErrorTracking;  ///< the scheme
  std::vector<IterationRecord> records;  ///< one per iteration, k = 0..K-1
  double wall_seconds = 0.0;  ///< the run's wall time
};

/// \brief Runs the iterations k = 0..K-1 of one scheme.
/// \param s the scenario
/// \param scheme the scheme
/// \param draws the run's random numbers (scenario_draws())
/// \param options quadratures, Lyapunov trace, warm start, progress
/// \return every iteration's record
RunResult run_scheme(const Scenario& s, Scheme scheme, const Draws& draws, const RunOptions& options = {});

/// \brief Several schemes on the same draws, each on its own thread.
///
/// They share nothing, so the results are those of run_scheme one after the other, bit for bit.
/// options.progress is called from the schemes' threads, one call at a time. The first failure
/// (in scheme order) is rethrown once every thread has finished.
/// \param s the scenario
/// \param schemes the schemes to run
/// \param draws the run's random numbers
/// \param options as for run_scheme
/// \param threads at most this many threads; 0: one per core
/// \return one result per scheme, in order
std::vector<RunResult> run_schemes(const Scenario& s, const std::vector<Scheme>& schemes, const Draws& draws,
                                   const RunOptions& options = {}, int threads = 0);

}  // namespace ilc
