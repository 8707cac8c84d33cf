/// \file
/// \brief The arm (1) without disturbance under a known torque law, with forward sensitivities.
///
/// Parametrised by its regressor parameters theta (Property 2) and the law's gains: the plant of
/// output-error identification, and a way to test the sensitivities open- and closed-loop.
///
///     tau = tau_ff(t) + Kp (q_d(t) - q) + Kd (q_d'(t) - q'),   Kp = diag(kp), Kd = diag(kd)
///     W(q, q', q', q'') theta = tau                                   (Property 2 solved for q'')
///
/// State x = [q, q']; parameters p = [theta (m), kp (n), kd (n)].
#pragma once

#include <Eigen/Cholesky>
#include <functional>

#include "ilc/model/manipulator.hpp"
#include "ilc/plant/ode_system.hpp"

namespace ilc {

/// \brief A signal sampled every dt from t0 (rows), linearly interpolated, held at the ends.
struct SampledSignal {
  ///@{
  double t0 = 0.0, dt = 1.0;  ///< the first sample's time and the step, s
  ///@}
  Mat values;  ///< samples x n, at least one row; an empty signal means zero (ArmOde)
  /// \brief The signal at t.
  /// \param t time, s
  /// \param[out] out its n entries
  void at(double t, double* out) const;
};

/// \brief The arm under tau = tau_ff + Kp (q_d - q) + Kd (q_d' - q'), parametrised by theta and the
/// gains.
class ArmOde final : public OdeSystem {
 public:
  /// The reference: writes q_d(t) and q_d'(t), n entries each.
  using Reference = std::function<void(double t, double* qd, double* dqd)>;
  /// \brief Which parameters get sensitivities.
  enum class Sensitivities {
    kNone,                 ///< none
    kTheta,                ///< theta only
    kAll,                  ///< all of p = [theta, kp, kd]
    kThetaAndInitialState  ///< theta and the initial state x0 (multiple shooting:
                           ///< S = dx/d[theta, x0], S(t0) = [0 | I])
  };

  /// \brief The arm's equations with parameters theta under the law.
  /// \param arm the model whose regressor W gives M and C q' + G
  /// \param theta its parameters, m entries
  /// \param kp the law's position gains, n entries
  /// \param kd its velocity gains, n entries
  /// \param ref q_d and q_d'; may be empty when kp = kd = 0 (open loop)
  /// \param ff the feedforward torque tau_ff(t) (empty: zero)
  /// \param sens which parameters get sensitivities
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

  /// \brief The torque law at (t, x).
  /// \param t time, s
  /// \param x the state [q, q']
  /// \param[out] tau the torque, n entries
  void torque(double t, const double* x, double* tau) const;
  /// \brief The parameters. \return p = [theta, kp, kd]
  Vec params() const;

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
