// The disturbance d_k(t) of (1): per joint d_j = amplitude_j r_j(k) f_j(omega_j t + phase_j),
// f = cos or sin, r_j(k) drawn on [0, 1] per iteration; the paper's Section V has
// d1 = 0.5 r1 cos t, d2 = 0.5 r2 sin t. Its bound d_{j,m} is |amplitude_j|.
#pragma once

#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

struct DisturbanceModel {
  struct Joint {
    double amplitude = 0.0, omega = 0.0, phase = 0.0;
    bool use_sin = false;
  };
  std::vector<Joint> joints;
  Vec bound;  // d_{j,m}, the bound (20)-(21) use; at least |amplitude_j|

  void eval(double t, const Vec& r, Vec& d) const;
  // An explicit shape instead of the model: d_j = bound_j w_j(t), w (n x M) linear between M
  // equally spaced knots on [0, T], values in [-1, 1].
  void eval_shape(double t, const Mat& w, double T, Vec& d) const;
};

DisturbanceModel paper_disturbance();

}  // namespace ilc
