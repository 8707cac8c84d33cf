/// \file
/// \brief The two identification methods of ilc identify, both solved by Ceres, and what each
/// reports.
///
///  1. Inverse-dynamics least squares: tau_i = W(q_i, q'_i, q'_i, q''_i) theta at every sample,
///     q' and q'' from estimate_kinematics (zero-phase filter, differentiation).
///  2. Output error: the simulated closed loop (ArmOde with theta) fitted to the measured q, the
///     Jacobian being CVODES's forward sensitivities dq(t_i)/dtheta (no numeric differentiation).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ilc/identify/measurement.hpp"
#include "ilc/identify/synthetic.hpp"
#include "ilc/model/manipulator.hpp"
#include "ilc/plant/cvodes_plant.hpp"

namespace ilc::identify {

/// \brief One method's estimate and what Ceres reported.
struct Estimate {
  std::string method;        ///< "least-squares" | "output-error"
  Vec theta;                 ///< m
  Vec std_error;             ///< m, sqrt of the covariance's diagonal
  /// m x m. Output error: Ceres's (J^T J)^-1 scaled by the residual variance (white position
  /// noise: the right one). Least squares: the same bread with a Newey-West (Bartlett) meat over
  /// 4 / cutoff seconds of lags, since the filtered residuals are correlated (Ceres's white-residual
  /// figure, `covariance_white`, was measured 2 to 3 times too small); with a robust loss, Ceres's
  /// white figure. NaN when the Jacobian cannot be evaluated or is rank deficient.
  Mat covariance;
  Mat covariance_white;      ///< Ceres's covariance scaled by the residual variance, for both methods
  Mat segment_states;        ///< multiple-shooting output error: the fitted x0 of each segment (2n x S)
  int hac_lags = 0;          ///< least squares: the Newey-West lags (0: the white covariance is used)
  double jacobian_condition = 0.0;  ///< of the residuals' Jacobian at theta (NaN: not evaluable)
  double residual_rms = 0.0; ///< of the fitted residuals (N m or rad)
  int residuals = 0;         ///< the number of residuals
  int iterations = 0;        ///< Ceres's
  double seconds = 0.0;      ///< Ceres's total time
  std::string termination;   ///< Ceres's report
  bool converged = false;    ///< Ceres converged
};

/// \brief Ceres's robust losses for least squares.
enum class RobustLoss {
  kNone,   ///< plain squares
  kHuber,  ///< Huber
  kCauchy  ///< Cauchy
};

/// \brief How least squares runs: the filter and the loss.
struct LeastSquaresOptions {
  FilterOptions filter;  ///< the zero-phase filter of q and tau
  RobustLoss loss = RobustLoss::kNone;  ///< the robust loss
  double loss_scale = 1.0;    ///< N m: where the robust loss starts to down-weight
  /// \brief InputError naming `least_squares.<field>`.
  void validate() const;
};

/// \brief Samples dropped at each end of the filtered record: 4 / cutoff_hz seconds (and at least
/// twice the padding).
///
/// There the odd reflection distorts q'' (it continues q and q', not q'') and the filter's
/// transient has not died out. Measured on noiseless data at a 20 Hz cutoff: the estimates' error
/// falls from 2e-4 (padding only) to 2e-6 (4 / cutoff).
/// \param f the filter
/// \param dt the sample step, s
/// \return the samples dropped at each end
int trimmed_samples(const FilterOptions& f, double dt);

/// \brief The measured torque through the same zero-phase filter as q ("parallel filtering").
///
/// The filter's small passband distortion then enters both sides of tau = W theta alike
/// (measured: without it a 2 Hz cutoff biases noiseless estimates by 0.3%).
/// \param m the record
/// \param f the filter
/// \return the filtered torque, samples x n
Mat filtered_torque(const Measurement& m, const FilterOptions& f);

/// \brief Inverse-dynamics least squares from theta0.
/// \param arm the model
/// \param m the record
/// \param o the filter and the loss
/// \param theta0 the start (the problem is linear: theta0 only matters with a robust loss)
/// \return the estimate
Estimate least_squares(const Manipulator& arm, const Measurement& m, const LeastSquaresOptions& o,
                       const Vec& theta0);

/// \brief The output-error model: the law that produced the record, its start and its solver.
struct OutputErrorOptions {
  /// The law that produced the record: PD tracking `reference` (closed loop, synthetic data), or
  /// with pd empty the measured torque applied open loop (a user's log).
  PdLaw pd;
  ArmOde::Reference reference;  ///< the reference the PD law tracks
  Vec x0;                 ///< initial state [q, q']; empty: from the filtered record's first sample
  /// > 0: multiple shooting: the record is cut into segments of this length, each simulated from
  /// its own initial state, estimated with theta (starting from the filtered record). For open
  /// loop: the open-loop arm is unstable, and one simulation of a whole log was measured to drift
  /// into a wrong minimum; fixing the starts at the filtered states biased theta by up to 25
  /// standard errors. 0: one simulation from x0.
  double segment_seconds = 0.0;
  FilterOptions filter;   ///< for that x0 only
  SolverOptions solver;   ///< of each simulation
  int max_iterations = 50;  ///< Ceres's
  /// \brief The defaults, with the solver at rtol 1e-8, atol 1e-10.
  OutputErrorOptions() {
    solver.rtol = 1e-8;
    solver.atol = 1e-10;
  }
};

/// \brief Output-error identification from theta0.
/// \param arm the model
/// \param m the record
/// \param o the model's law, start and solver
/// \param theta0 the start (e.g. the least-squares estimate)
/// \return the estimate
Estimate output_error(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o,
                      const Vec& theta0);

/// \brief The segments of a record for segment_seconds; one segment when 0.
///
/// Neighbouring segments share no sample; a last segment shorter than 2 samples joins the previous.
/// \param m the record
/// \param segment_seconds the segments' length, s
/// \return (first sample, sample count) of each segment
std::vector<std::pair<int, int>> segments_of(const Measurement& m, double segment_seconds);

/// \brief One simulation of the output-error model over samples [first, first + count) from x0,
/// with theta.
///
/// The Jacobians are those of vec(q) (sample by sample, joint by joint), from the sensitivities.
/// \param arm the model
/// \param m the record
/// \param o the model's law and solver
/// \param theta the parameters
/// \param x0 the state at sample `first`
/// \param first the first sample
/// \param count the number of samples
/// \param[out] d_theta when not null: the Jacobian with respect to theta, (count n) x m
/// \param[out] d_x0 when not null: the Jacobian with respect to x0, (count n) x 2n
/// \return q, count x n
Mat simulate_segment(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o,
                     const Vec& theta, const Vec& x0, int first, int count, Mat* d_theta, Mat* d_x0);

/// \brief The whole record's simulated q at theta: from o.x0 (or the filtered first state), or
/// segment by segment from `segment_states`.
/// \param arm the model
/// \param m the record
/// \param o the model's law, start and solver
/// \param theta the parameters
/// \param segment_states 2n x segments; empty: the filtered states
/// \return q, samples x n
Mat simulate_output(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o,
                    const Vec& theta, const Mat& segment_states = Mat());

/// \brief Torque prediction error W theta - filtered tau on a record (samples with the trimmed ends
/// dropped), per joint RMS.
/// \param arm the model
/// \param m the record
/// \param f the filter
/// \param theta the parameters
/// \return the RMS per joint
Vec torque_rmse(const Manipulator& arm, const Measurement& m, const FilterOptions& f,
                const Vec& theta);

}  // namespace ilc::identify
