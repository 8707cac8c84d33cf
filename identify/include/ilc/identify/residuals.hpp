/// \file
/// \brief The Ceres residuals of the two methods, public so that tests can run Ceres's gradient
/// checker on them.
#pragma once

#include <ceres/cost_function.h>

#include <exception>

#include "ilc/identify/estimate.hpp"

namespace ilc::identify {

/// \brief One sample's inverse-dynamics residual tau_i - W_i theta (n residuals, one block theta).
///
/// Linear in theta: the Jacobian is -W_i.
class TorqueResidual final : public ceres::CostFunction {
 public:
  /// \brief The residual of one sample.
  /// \param W the sample's regressor W_i, n x m
  /// \param tau its torque tau_i, n
  TorqueResidual(Mat W, Vec tau);
  /// \brief Ceres's evaluation.
  /// \param p the parameter block theta
  /// \param[out] r the n residuals
  /// \param[out] J the Jacobian, when Ceres asks for it (null otherwise)
  /// \return true
  bool Evaluate(double const* const* p, double* r, double** J) const override;

 private:
  Mat W_;
  Vec tau_;
};

/// \brief The whole record's output error q_sim(t_i; theta) - q_meas(t_i), sample by sample, joint
/// by joint.
///
/// The Jacobian is the CVODES sensitivities dq(t_i)/dtheta. A failed simulation (e.g. an
/// unphysical theta) is a failed evaluation, which Ceres answers with a shorter step. Keeps
/// references: arm, m and o must outlive it.
class OutputResidual final : public ceres::CostFunction {
 public:
  /// \brief The residual of a whole record.
  /// \param arm the model
  /// \param m the record
  /// \param o the model's law, start and solver
  OutputResidual(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o);
  /// \brief Ceres's evaluation.
  /// \param p the parameter block theta
  /// \param[out] r the residuals
  /// \param[out] J the Jacobian, when Ceres asks for it (null otherwise)
  /// \return false for a failed evaluation (a SolverError, or another exception, kept for error())
  bool Evaluate(double const* const* p, double* r, double** J) const override;
  /// \brief An exception other than SolverError met during an evaluation. \return it (null: none)
  const std::exception_ptr& error() const { return error_; }

 private:
  const Manipulator& arm_;
  const Measurement& m_;
  const OutputErrorOptions& o_;
  Vec x0_;  // o.x0, or the filtered record's first state
  mutable std::exception_ptr error_;
};

/// \brief Multiple shooting: one segment [first, first + count) simulated from its own initial
/// state, residuals q_sim - q_meas.
///
/// Two parameter blocks, theta (m) and the segment's x0 (2n), whose Jacobians come from the
/// sensitivities (dx/dx0 with S(t_first) = I). Keeps references: arm, m and o must outlive it.
class SegmentResidual final : public ceres::CostFunction {
 public:
  /// \brief The residual of one segment.
  /// \param arm the model
  /// \param m the record
  /// \param o the model's law and solver
  /// \param first the segment's first sample
  /// \param count its number of samples
  SegmentResidual(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o, int first,
                  int count);
  /// \brief Ceres's evaluation.
  /// \param p the parameter blocks theta and x0
  /// \param[out] r the residuals
  /// \param[out] J the Jacobians, when Ceres asks for them (null otherwise)
  /// \return false for a failed evaluation (a SolverError, or another exception, kept for error())
  bool Evaluate(double const* const* p, double* r, double** J) const override;
  /// \brief An exception other than SolverError met during an evaluation. \return it (null: none)
  const std::exception_ptr& error() const { return error_; }

 private:
  const Manipulator& arm_;
  const Measurement& m_;
  const OutputErrorOptions& o_;
  int first_, count_;
  mutable std::exception_ptr error_;
};

}  // namespace ilc::identify
