// The learned signals of an iteration, sat(thetahat_k)(t) and sat(d*_k)(t), stored on a uniform
// time grid and read back by the next iteration with linear interpolation.
//
// Why linear: it never overshoots, so an interpolated value stays within [-thetabar, thetabar]
// (resp. [-dbar, dbar]) like the samples, and the projection inequalities (24), (26) still hold
// between samples. The price is a kink at every sample; its effect is measured by rerunning
// with half the grid spacing (README, "Convergence").
#pragma once

#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

class LearnedSignals {
 public:
  LearnedSignals() = default;
  // Zero signals (thetahat_{-1} = 0, d*_{-1} = 0) on the grid t_i = i T / N, i = 0..N.
  LearnedSignals(double T, int N, int m, int n);

  int num_samples() const { return N_ + 1; }
  double time(int i) const { return T_ * i / N_; }
  int m() const { return m_; }
  int n() const { return n_; }

  // Stores sample i.
  void set(int i, const Vec& theta, const Vec& dhat);
  // Sets every sample's theta to theta0 (a warm start instead of thetahat_{-1} = 0).
  void fill_theta(const Vec& theta0);

  // Linear interpolation at t (clamped to [0, T]).
  void interpolate(double t, Vec& theta, Vec& dhat) const;

  const double* theta_sample(int i) const { return &theta_[static_cast<size_t>(i) * m_]; }
  const double* d_sample(int i) const { return &d_[static_cast<size_t>(i) * n_]; }

 private:
  double T_ = 0.0;
  int N_ = 1, m_ = 0, n_ = 0;
  std::vector<double> theta_, d_;  // row-major, one row per sample
};

}  // namespace ilc
