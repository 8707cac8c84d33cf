// The Ceres residuals of the two methods, public so that tests can run Ceres's gradient checker
// on them.
#pragma once

#include <ceres/cost_function.h>

#include <exception>

#include "ilc/identify/estimate.hpp"

namespace ilc::identify {

// One sample's inverse-dynamics residual tau_i - W_i theta (n residuals, one block theta),
// linear in theta: the Jacobian is -W_i.
class TorqueResidual final : public ceres::CostFunction {
 public:
  TorqueResidual(Mat W, Vec tau);
  bool Evaluate(double const* const* p, double* r, double** J) const override;

 private:
  Mat W_;
  Vec tau_;
};

// The whole record's output error q_sim(t_i; theta) - q_meas(t_i), sample by sample, joint by
// joint; the Jacobian is the CVODES sensitivities dq(t_i)/dtheta. A failed simulation (e.g. an
// unphysical theta) is a failed evaluation, which Ceres answers with a shorter step. Keeps
// references: arm, m and o must outlive it.
class OutputResidual final : public ceres::CostFunction {
 public:
  OutputResidual(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o);
  bool Evaluate(double const* const* p, double* r, double** J) const override;
  // An exception other than SolverError met during an evaluation (null: none).
  const std::exception_ptr& error() const { return error_; }

 private:
  const Manipulator& arm_;
  const Measurement& m_;
  const OutputErrorOptions& o_;
  Vec x0_;  // o.x0, or the filtered record's first state
  mutable std::exception_ptr error_;
};

// Multiple shooting: one segment [first, first + count) simulated from its own initial state,
// residuals q_sim - q_meas; two parameter blocks, theta (m) and the segment's x0 (2n), whose
// Jacobians come from the sensitivities (dx/dx0 with S(t_first) = I).
class SegmentResidual final : public ceres::CostFunction {
 public:
  SegmentResidual(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o, int first,
                  int count);
  bool Evaluate(double const* const* p, double* r, double** J) const override;
  const std::exception_ptr& error() const { return error_; }

 private:
  const Manipulator& arm_;
  const Measurement& m_;
  const OutputErrorOptions& o_;
  int first_, count_;
  mutable std::exception_ptr error_;
};

}  // namespace ilc::identify
