#include "ilc/trajectory/rectified_reference.hpp"

namespace ilc {

void quintic_coefficients(double t_h, double q0, double dq0, double qd_h, double dqd_h,
                          double ddqd_h, double a[6]) {
  const double rho1 = qd_h - dq0 * t_h - q0;
  const double rho2 = dqd_h - dq0;
  const double rho3 = ddqd_h;
  const double h2 = t_h * t_h, h3 = h2 * t_h, h4 = h3 * t_h, h5 = h4 * t_h;
  a[0] = q0;   // (51): A0 = q(0)
  a[1] = dq0;  //        A1 = q'(0)
  a[2] = 0.0;  //        A2 = 0
  a[3] = 10.0 / h3 * rho1 - 4.0 / h2 * rho2 + 0.5 / t_h * rho3;  // (52)
  a[4] = -15.0 / h4 * rho1 + 7.0 / h3 * rho2 - 1.0 / h2 * rho3;
  a[5] = 6.0 / h5 * rho1 - 3.0 / h4 * rho2 + 0.5 / h3 * rho3;
}

RectifiedReference::RectifiedReference(const ReferenceSet& ref, double t_h, const Vec& q0,
                                       const Vec& dq0)
    : ref_(&ref), t_h_(t_h), a_(ref.size(), std::vector<double>(6)) {
  for (size_t i = 0; i < ref.size(); ++i) {
    double qd, dqd, ddqd;
    ref[i].eval(t_h, qd, dqd, ddqd);
    quintic_coefficients(t_h, q0[i], dq0[i], qd, dqd, ddqd, a_[i].data());
  }
}

void RectifiedReference::eval(double t, Vec& qr, Vec& dqr, Vec& ddqr) const {
  if (t >= t_h_) {  // (50): xi = 0
    eval_reference(*ref_, t, qr, dqr, ddqr);
    return;
  }
  for (size_t i = 0; i < a_.size(); ++i) {  // (50): xi = 1, the quintic (51)
    const auto& a = a_[i];
    qr[i] = a[0] + t * (a[1] + t * (a[2] + t * (a[3] + t * (a[4] + t * a[5]))));
    dqr[i] = a[1] + t * (2 * a[2] + t * (3 * a[3] + t * (4 * a[4] + t * 5 * a[5])));
    ddqr[i] = 2 * a[2] + t * (6 * a[3] + t * (12 * a[4] + t * 20 * a[5]));
  }
}

}  // namespace ilc
