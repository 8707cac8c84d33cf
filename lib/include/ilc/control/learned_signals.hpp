/// \file
/// \brief The learned signals of an iteration, sat(thetahat_k)(t) and sat(d*_k)(t), stored at nodes
/// in time and read back by the next iteration with monotone cubic (PCHIP) interpolation.
///
/// Nodes: t = 0, then h 2^-L, ..., h/4, h/2 (L = layer_levels), then the grid i h, i = 1..N.
/// Why the graded nodes: s_phi_k(0) = 0 by characteristic (a), so nothing is learned at t = 0
/// (theta_k(0), dhat_k(0) stay at their start, 0 from thetahat_{-1} = 0) while just after t = 0
/// they hold what was learned; with grid nodes only, the next iteration ramps over the whole first
/// interval and its t = 0+ torque depends on h.
///
/// Why PCHIP (Fritsch-Carlson slopes): on each interval it is monotone, so a value stays within
/// its two samples like linear interpolation does, and within [-thetabar, thetabar] (resp.
/// [-dbar, dbar]); the projection inequalities (24), (26) still hold between samples. Unlike
/// linear interpolation it has no slope kink at every node, which costs solver steps.
#pragma once

#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief sat(thetahat_k)(t) and sat(d*_k)(t) at nodes in time, PCHIP-interpolated between them.
class LearnedSignals {
 public:
  /// \brief No nodes.
  LearnedSignals() = default;
  /// \brief Zero signals (thetahat_{-1} = 0, d*_{-1} = 0) on the nodes above, h = T / N.
  /// \param T the trial length, s
  /// \param N the number of grid intervals
  /// \param m the length of theta
  /// \param n the number of joints (the length of dhat)
  /// \param layer_levels L, the number of layer nodes h 2^-L, ..., h/2 after t = 0
  LearnedSignals(double T, int N, int m, int n, int layer_levels = 0);

  /// \brief The number of nodes. \return 1 + L + N
  int num_samples() const { return static_cast<int>(t_.size()); }
  /// \brief The time of node i. \param i the node \return t_i, s
  double time(int i) const { return t_[static_cast<size_t>(i)]; }
  /// \brief The times of every node. \return t_0, t_1, ..., s
  const std::vector<double>& times() const { return t_; }
  /// \brief The grid index of node i (node i is t = grid_index(i) h).
  /// \param i the node
  /// \return the grid index, or -1 for a layer node
  int grid_index(int i) const { return i == 0 ? 0 : (i <= L_ ? -1 : i - L_); }
  /// \brief The length of theta. \return m
  int m() const { return m_; }
  /// \brief The number of joints. \return n
  int n() const { return n_; }

  /// \brief Stores sample i. finish() must follow the last set() before the next interpolate().
  /// \param i the node
  /// \param theta sat(thetahat_k)(t_i), m entries
  /// \param dhat sat(d*_k)(t_i), n entries
  void set(int i, const Vec& theta, const Vec& dhat);
  /// \brief Sets every sample's theta to theta0 (a warm start instead of thetahat_{-1} = 0).
  /// \param theta0 the start, m entries
  void fill_theta(const Vec& theta0);
  /// \brief Computes the interpolant's slopes from the samples.
  void finish();

  /// \brief The interpolant at t (clamped to [0, T]).
  ///
  /// Throws std::logic_error after a set() without finish().
  /// \param t time, s
  /// \param[out] theta sat(thetahat_k)(t), m entries
  /// \param[out] dhat sat(d*_k)(t), n entries
  void interpolate(double t, Vec& theta, Vec& dhat) const;

  /// \brief Sample i's theta. \param i the node \return its m entries
  const double* theta_sample(int i) const { return &theta_[static_cast<size_t>(i) * m_]; }
  /// \brief Sample i's dhat. \param i the node \return its n entries
  const double* d_sample(int i) const { return &d_[static_cast<size_t>(i) * n_]; }

 private:
  int interval(double t) const;  // i with t_i <= t <= t_{i+1}

  double h_ = 1.0;
  int N_ = 1, L_ = 0, m_ = 0, n_ = 0;
  std::vector<double> t_;
  std::vector<double> theta_, d_;    // row-major, one row per node
  std::vector<double> dtheta_, dd_;  // the interpolant's slopes dy/dt at the nodes
  bool finished_ = true;
};

}  // namespace ilc
