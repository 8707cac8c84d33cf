#include "ilc/trajectory/reference.hpp"

#include <cmath>

namespace ilc {

void JointReference::eval(double t, double& q, double& dq, double& ddq) const {
  if (kind == Kind::kSinusoid) {
    const double a = omega * t + phase;
    const double f = use_sin ? std::sin(a) : std::cos(a);
    const double df = use_sin ? std::cos(a) : -std::sin(a);
    q = offset + amplitude * f;
    dq = amplitude * omega * df;
    ddq = -amplitude * omega * omega * f;
    return;
  }
  // Horner for the value and both derivatives at once.
  q = dq = ddq = 0.0;
  for (auto it = coefficients.rbegin(); it != coefficients.rend(); ++it) {
    ddq = ddq * t + 2.0 * dq;
    dq = dq * t + q;
    q = q * t + *it;
  }
}

void eval_reference(const ReferenceSet& set, double t, Vec& q, Vec& dq, Vec& ddq) {
  for (size_t j = 0; j < set.size(); ++j) set[j].eval(t, q[j], dq[j], ddq[j]);
}

ReferenceSchedule paper_reference_schedule() {
  JointReference q1e, q2e, q1o, q2o;
  q1e.kind = q2e.kind = JointReference::Kind::kSinusoid;
  q1e.amplitude = 0.5;  // (46) even k: 0.5 cos(pi t)
  q1e.omega = M_PI;
  q2e.amplitude = 1.0;  // (47) even k: cos(2 t)
  q2e.omega = 2.0;
  q1o.coefficients = {1.2, -0.4, 0.1};  // (46) odd k: 1.2 + t^2/10 - 2t/5
  q2o.coefficients = {1.0, 0.4, -0.1};  // (47) odd k: 1 + 2t/5 - t^2/10
  ReferenceSchedule s;
  s.kind = ReferenceSchedule::Kind::kAlternating;
  s.sets = {{q1e, q2e}, {q1o, q2o}};
  return s;
}

}  // namespace ilc
