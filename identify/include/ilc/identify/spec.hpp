/// \file
/// \brief A scenario file's `identification` section: what `ilc identify` does on synthetic data,
/// as plain data.
///
/// The identifier's own, so the core knows nothing of it; the front end reads and writes it next
/// to the scenario. Every key is optional; see examples/paper_2link/scenario.yaml.
#pragma once

#include "ilc/sim/scenario.hpp"

namespace ilc::identify {

/// \brief The `identification` section.
///
/// The excitation: a Fourier series per joint, designed within these joint limits. The synthetic
/// experiment: the true arm under a PD law, sampled, with noise. Then preprocessing and output
/// error.
struct IdentificationSpec {
  int harmonics = 5;  ///< of the excitation's Fourier series per joint
  double period = 10.0;      ///< s, of the excitation
  ///@{
  /// \brief the joint limits the excitation is designed within, rad, rad, rad/s, one per joint;
  /// empty: a URDF arm's limits (less 5%), else -1.5, 1.5, 3
  Vec q_min, q_max, dq_max;
  ///@}
  int design_evals = 3000;   ///< NLopt evaluations of the design
  ///@{
  /// \brief the synthetic experiment's PD gains, one per joint; empty: 400 and 40 for every joint
  Vec kp, kd;
  ///@}
  double sample_step = 0.002;  ///< s
  double duration = 0.0;       ///< s; 0: one period
  double q_noise = 1e-4;       ///< rad (standard deviation); `ilc identify --noise` overrides
  double tau_noise = 1e-2;     ///< N m; `--torque-noise` overrides
  /// Hz, of the preprocessing filter; 0: 10 x the top harmonic (synthetic), 20 Hz (a log);
  /// `--cutoff` overrides.
  double cutoff_hz = 0.0;
  int filter_order = 4;        ///< of the filter; even, 2..8
  double segment_seconds = 0.5;  ///< output error on a log: open-loop segments of this length
};

/// \brief InputError "scenario: identification.FIELD ..." for the first rule I breaks for the arm
/// of s (the per-joint lists need one entry per joint).
/// \param I the section
/// \param s the scenario
void validate(const IdentificationSpec& I, const Scenario& s);

}  // namespace ilc::identify
