#include "ilc/plant/disturbance.hpp"

#include <algorithm>
#include <cmath>

namespace ilc {

void DisturbanceModel::eval(double t, const Vec& r, Vec& d) const {
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& J = joints[j];
    const double a = J.omega * t + J.phase;
    d[j] = J.amplitude * r[j] * (J.use_sin ? std::sin(a) : std::cos(a));
  }
}

void DisturbanceModel::eval_shape(double t, const Mat& w, double T, Vec& d) const {
  const double x = std::clamp(t / T, 0.0, 1.0) * static_cast<double>(w.cols() - 1);
  const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), w.cols() - 2);
  const double a = x - static_cast<double>(i);
  for (Eigen::Index j = 0; j < w.rows(); ++j) d[j] = bound[j] * ((1 - a) * w(j, i) + a * w(j, i + 1));
}

DisturbanceModel paper_disturbance() {
  DisturbanceModel m;
  m.joints = {{0.5, 1.0, 0.0, false}, {0.5, 1.0, 0.0, true}};
  m.bound = Vec::Constant(2, 0.5);
  return m;
}

}  // namespace ilc
