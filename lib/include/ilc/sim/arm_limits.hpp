/// \file
/// \brief The scenario's `limits` section: what the arm can do.
///
/// The tuner searches within them and `ilc simulate` reports them; see
/// examples/paper_2link/scenario.yaml for every key.
#pragma once

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief Limits checked over every iteration k = 0..K-1 of every draw: a real arm must survive
/// each trial, not only the last.
///
/// An empty vector is no limit.
struct ArmLimits {
  Vec torque;       ///< peak |tau_j| on [0, T], N m
  Vec torque_rate;  ///< max |tau_j(t_i+1) - tau_j(t_i)| / grid step, N m/s (chattering)
  Vec torque_rms;   ///< RMS of tau_j over one iteration's grid, N m (motor heating)
  /// Default of torque_rate when the scenario gives a peak torque but no torque_rate: the slope of
  /// a full-scale sinusoid at 50 Hz, 2 pi 50 Hz x torque, about what a current-controlled servo
  /// with a 50 Hz torque bandwidth can follow. `torque_rate: off` removes it.
  static constexpr double kDefaultRateBandwidthHz = 50.0;
};

}  // namespace ilc
