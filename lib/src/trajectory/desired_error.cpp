#include "ilc/trajectory/desired_error.hpp"

namespace ilc {

Chi chi(double t, double t_h) {
  Chi c;
  if (t >= t_h) {
    c.integral = 0.5 * t_h;  // X(t_h); unused by (5)-(6) since chi = 0 there
    return c;
  }
  const double u = (t_h - t) / t_h;
  const double u2 = u * u, u3 = u2 * u;
  c.value = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  // d/dt = -(1/t_h) d/du
  c.dot = -(30.0 * u2 - 60.0 * u3 + 30.0 * u2 * u2) / t_h;
  c.ddot = (60.0 * u - 180.0 * u2 + 120.0 * u3) / (t_h * t_h);
  // X(t) = t_h (F(1) - F(u)), F(u) = 2.5 u^4 - 3 u^5 + u^6, F(1) = 1/2
  c.integral = t_h * (0.5 - u2 * u2 * (2.5 - 3.0 * u + u2));
  return c;
}

DesiredErrorTrajectory::DesiredErrorTrajectory(double t_h, const Vec& e0, const Vec& de0)
    : t_h_(t_h), e0_(e0), de0_(de0) {}

void DesiredErrorTrajectory::eval(double t, Vec& qs, Vec& dqs, Vec& ddqs) const {
  const Chi c = chi(t, t_h_);
  qs = (e0_ + de0_ * c.integral) * c.value;                               // (5)
  dqs = e0_ * c.dot + de0_ * (c.value * c.value + c.integral * c.dot);    // (6)
  ddqs = e0_ * c.ddot + de0_ * (3.0 * c.value * c.dot + c.integral * c.ddot);  // Remark 1
}

}  // namespace ilc
