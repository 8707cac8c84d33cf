/// \file
/// \brief The initial-rectifying scheme's reference (49)-(52): a quintic from the initial state to
/// the reference on [0, t_h), the reference itself on [t_h, T].
#pragma once

#include <vector>

#include "ilc/core/types.hpp"
#include "ilc/trajectory/reference.hpp"

namespace ilc {

/// \brief The reference q_r of one iteration of the initial-rectifying scheme.
class RectifiedReference {
 public:
  /// \brief No reference.
  RectifiedReference() = default;
  /// \brief The reference of one iteration; the quintic (51) meets q_d, q_d', q_d'' at t_h.
  /// \param ref q_d of the iteration; must outlive this object
  /// \param t_h the end of the initial interval, s
  /// \param q0 the iteration's initial positions, n
  /// \param dq0 its initial velocities, n
  RectifiedReference(const ReferenceSet& ref, double t_h, const Vec& q0, const Vec& dq0);

  /// \brief (49)-(50): q_r = q^r (51) on [0, t_h), q_d on [t_h, T].
  /// \param t time, s
  /// \param[out] qr q_r(t), n
  /// \param[out] dqr q_r'(t), n
  /// \param[out] ddqr q_r''(t), n
  void eval(double t, Vec& qr, Vec& dqr, Vec& ddqr) const;

  /// \brief The quintic's coefficients, for tests. \param i the joint \return A_{i,0..5}
  const std::vector<double>& coefficients(int i) const { return a_[static_cast<size_t>(i)]; }

 private:
  const ReferenceSet* ref_ = nullptr;
  double t_h_ = 0.0;
  std::vector<std::vector<double>> a_;
};

/// \brief (52): A3..A5 from rho1 = q_d(t_h) - q'(0) t_h - q(0), rho2 = q_d'(t_h) - q'(0),
/// rho3 = q_d''(t_h).
/// \param t_h the end of the initial interval, s
/// \param q0 q(0) of the joint
/// \param dq0 q'(0)
/// \param qd_h q_d(t_h)
/// \param dqd_h q_d'(t_h)
/// \param ddqd_h q_d''(t_h)
/// \param[out] a A0..A5
void quintic_coefficients(double t_h, double q0, double dq0, double qd_h, double dqd_h,
                          double ddqd_h, double a[6]);

}  // namespace ilc
