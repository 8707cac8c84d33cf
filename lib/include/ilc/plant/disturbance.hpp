/// \file
/// \brief The disturbance d_k(t) of (1): per joint d_j = amplitude_j r_j(k) f_j(omega_j t + phase_j).
///
/// f = cos or sin, r_j(k) drawn on [0, 1] per iteration; the paper's Section V has
/// d1 = 0.5 r1 cos t, d2 = 0.5 r2 sin t. Its bound d_{j,m} is |amplitude_j|.
#pragma once

#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief The disturbance model d_j = amplitude_j r_j(k) f_j(omega_j t + phase_j) and its bound.
struct DisturbanceModel {
  /// \brief One joint's term.
  struct Joint {
    ///@{
    double amplitude = 0.0, omega = 0.0, phase = 0.0;  ///< N m, rad/s, rad
    ///@}
    bool use_sin = false;  ///< f = sin; false: cos
  };
  std::vector<Joint> joints;  ///< one per joint
  Vec bound;  ///< d_{j,m}, the bound (20)-(21) use; at least |amplitude_j|

  /// \brief d_k(t) of the model.
  /// \param t time, s
  /// \param r the iteration's scales r_j(k), one per joint
  /// \param[out] d the disturbance, one per joint
  void eval(double t, const Vec& r, Vec& d) const;
  /// \brief An explicit shape instead of the model: d_j = bound_j w_j(t).
  /// \param t time, s
  /// \param w n x M, linear between M equally spaced knots on [0, T], values in [-1, 1]
  /// \param T the trial length, s
  /// \param[out] d the disturbance, one per joint
  void eval_shape(double t, const Mat& w, double T, Vec& d) const;
};

/// \brief The paper's Section V disturbance: d1 = 0.5 r1 cos t, d2 = 0.5 r2 sin t.
/// \return the model
DisturbanceModel paper_disturbance();

}  // namespace ilc
