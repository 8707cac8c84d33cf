// The arm (1) without disturbance under a known torque law, parametrised by its regressor
// parameters theta (Property 2) and the law's gains, with forward sensitivities: the plant of
// output-error identification, and a way to test the sensitivities open- and closed-loop.
//   tau = tau_ff(t) + Kp (q_d(t) - q) + Kd (q_d'(t) - q'),   Kp = diag(kp), Kd = diag(kd)
//   W(q, q', q', q'') theta = tau                                   (Property 2 solved for q'')
// State x = [q, q']; parameters p = [theta (m), kp (n), kd (n)].
#pragma once

#include <Eigen/Cholesky>
#include <functional>

#include "ilc/model/manipulator.hpp"
#include "ilc/plant/ode_system.hpp"

namespace ilc {

// A signal sampled every dt from t0 (rows), linearly interpolated, held at the ends.
struct SampledSignal {
  double t0 = 0.0, dt = 1.0;
  Mat values;  // samples x n, at least one row; an empty signal means zero (ArmOde)
  void at(double t, double* out) const;
};

class ArmOde final : public OdeSystem {
 public:
  using Reference = std::function<void(double t, double* qd, double* dqd)>;
  // Which parameters get sensitivities: none, theta only, all of p = [theta, kp, kd], or theta
  // and the initial state x0 (multiple shooting: S = dx/d[theta, x0], S(t0) = [0 | I]).
  enum class Sensitivities { kNone, kTheta, kAll, kThetaAndInitialState };

  // ref may be empty when kp = kd = 0 (open loop).
  ArmOde(const Manipulator& arm, Vec theta, Vec kp, Vec kd, Reference ref, SampledSignal ff,
         Sensitivities sens = Sensitivities::kNone);

  int state_dim() const override { return 2 * n_; }
  int sens_dim() const override {
    return sens_ == Sensitivities::kNone ? 0 : sens_ == Sensitivities::kTheta ? m_ : m_ + 2 * n_;
  }
  void sens_init(double* S0) const override;
  int rhs(double t, const double* x, double* xdot) override;
  int sens_rhs(double t, const double* x, const double* xdot, const double* const* S,
               double* const* Sdot) override;

  // The torque law at (t, x), n entries.
  void torque(double t, const double* x, double* tau) const;
  Vec params() const;  // p = [theta, kp, kd]

 private:
  // M(q; theta) and h = C(q, q'; theta) q' + G(q; theta), both from the regressor alone.
  void mass_and_bias(const double* x);
  void torque_law(double t, const double* x, double* qd, double* dqd, double* tau) const;

  const Manipulator& arm_;
  int n_, m_;
  Vec theta_, kp_, kd_;
  Reference ref_;
  SampledSignal ff_;
  Sensitivities sens_;
  // work buffers, sized once
  Vec q_, dq_, zero_, e_, qd_, dqd_, tau_, h_, a_, y_, y0_, r_;
  Mat M_, W_, Yq_, Ydq_, Yv_, Ydv_;
  Eigen::LLT<Mat> llt_;
};

}  // namespace ilc
