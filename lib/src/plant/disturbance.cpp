#include "ilc/plant/disturbance.hpp"

#include <cmath>

namespace ilc {

void DisturbanceModel::eval(double t, const Vec& r, Vec& d) const {
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& J = joints[j];
    const double a = J.omega * t + J.phase;
    d[j] = J.amplitude * r[j] * (J.use_sin ? std::sin(a) : std::cos(a));
  }
}

DisturbanceModel paper_disturbance() {
  DisturbanceModel m;
  m.joints = {{0.5, 1.0, 0.0, false}, {0.5, 1.0, 0.0, true}};
  m.bound = Vec::Constant(2, 0.5);
  return m;
}

}  // namespace ilc
