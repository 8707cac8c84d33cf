// The initial-rectifying scheme's reference (49)-(52): a quintic from the initial state to the
// reference on [0, t_h), the reference itself on [t_h, T].
#pragma once

#include <vector>

#include "ilc/core/types.hpp"
#include "ilc/trajectory/reference.hpp"

namespace ilc {

class RectifiedReference {
 public:
  RectifiedReference() = default;
  // q0, dq0: the iteration's initial state; the quintic (51) meets q_d, q_d', q_d'' at t_h.
  RectifiedReference(const ReferenceSet& ref, double t_h, const Vec& q0, const Vec& dq0);

  // (49)-(50): q_r = q^r (51) on [0, t_h), q_d on [t_h, T].
  void eval(double t, Vec& qr, Vec& dqr, Vec& ddqr) const;

  // A_{i,0..5} of joint i, for tests.
  const std::vector<double>& coefficients(int i) const { return a_[static_cast<size_t>(i)]; }

 private:
  const ReferenceSet* ref_ = nullptr;
  double t_h_ = 0.0;
  std::vector<std::vector<double>> a_;
};

// (52): A3..A5 from rho1 = q_d(t_h) - q'(0) t_h - q(0), rho2 = q_d'(t_h) - q'(0), rho3 = q_d''(t_h).
void quintic_coefficients(double t_h, double q0, double dq0, double qd_h, double dqd_h,
                          double ddqd_h, double a[6]);

}  // namespace ilc
