/// \file
/// \brief The desired error trajectory of the error-tracking scheme, (3)-(6) with Remark 1.
#pragma once

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief chi(t) = 10 u^3 - 15 u^4 + 6 u^5, u = (t_h - t)/t_h, on [0, t_h); 0 on [t_h, T]
/// (below (6)), with its derivatives and integral.
struct Chi {
  ///@{
  double value = 0.0, dot = 0.0, ddot = 0.0;  ///< chi(t), chi'(t), chi''(t)
  ///@}
  double integral = 0.0;  ///< X(t) = int_0^t chi
};
/// \brief chi and X at t.
/// \param t time, s
/// \param t_h the end of the initial interval, s
/// \return chi(t), its derivatives and X(t)
Chi chi(double t, double t_h);

/// \brief q~*_k(t) from the initial errors e0 = q~_k(0), de0 = dq~_k(0) of iteration k.
class DesiredErrorTrajectory {
 public:
  /// \brief No trajectory.
  DesiredErrorTrajectory() = default;
  /// \brief The trajectory of one iteration.
  /// \param t_h the end of the initial interval, s
  /// \param e0 q~_k(0), n
  /// \param de0 dq~_k(0), n
  DesiredErrorTrajectory(double t_h, const Vec& e0, const Vec& de0);

  /// \brief (5) qs = (e0 + de0 X) chi; (6) dqs = e0 chi' + de0 chi^2 + de0 X chi';
  /// Remark 1: ddqs = e0 chi'' + 3 de0 chi chi' + de0 X chi''.
  ///
  /// The paper prints the last term of Remark 1 as "chi(tau) chi'(t)"; it is chi(t) chi'(t), so
  /// 2 chi chi' + chi chi' = 3 chi chi'.
  /// \param t time, s
  /// \param[out] qs q~*_k(t), n
  /// \param[out] dqs its derivative, n
  /// \param[out] ddqs its second derivative, n
  void eval(double t, Vec& qs, Vec& dqs, Vec& ddqs) const;

 private:
  double t_h_ = 0.0;
  Vec e0_, de0_;
};

}  // namespace ilc
