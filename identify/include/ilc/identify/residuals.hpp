// The Ceres residuals of the two methods, public so that tests can run Ceres's gradient checker
// on them.
#pragma once

#include <ceres/cost_function.h>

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

 private:
  const Manipulator& arm_;
  const Measurement& m_;
  const OutputErrorOptions& o_;
};

}  // namespace ilc::identify
