/// \file
/// \brief Reference trajectories q_d, q_d', q_d'' per joint, and the iteration schedule that picks
/// the reference set of iteration k (the paper's (46)-(47) alternate with the parity of k).
#pragma once

#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief One joint's reference.
///
/// Two forms, enough for the paper and the usual test trajectories:
///
///     sinusoid:   offset + amplitude * f(omega t + phase), f = cos or sin
///     polynomial: sum_i c_i t^i
struct JointReference {
  /// \brief The form.
  enum class Kind {
    kSinusoid,   ///< offset + amplitude * f(omega t + phase)
    kPolynomial  ///< sum_i c_i t^i
  };
  Kind kind = Kind::kPolynomial;  ///< the form
  ///@{
  /// \brief A sinusoid's offset, amplitude, omega (rad/s) and phase (rad).
  double offset = 0.0, amplitude = 0.0, omega = 0.0, phase = 0.0;
  ///@}
  bool use_sin = false;  ///< a sinusoid's f = sin; false: cos
  std::vector<double> coefficients;  ///< c_0, c_1, ... for a polynomial

  /// \brief Writes q_d(t), q_d'(t), q_d''(t).
  /// \param t time, s
  /// \param[out] q q_d(t)
  /// \param[out] dq q_d'(t)
  /// \param[out] ddq q_d''(t)
  void eval(double t, double& q, double& dq, double& ddq) const;
};

using ReferenceSet = std::vector<JointReference>;  ///< one entry per joint

/// \brief Which reference set iteration k tracks.
struct ReferenceSchedule {
  /// \brief How the sets follow each other.
  enum class Kind {
    kSame,         ///< one set for every k
    kAlternating,  ///< two sets: even k, odd k
    kCycle         ///< any number of sets, k mod the number of sets
  };
  Kind kind = Kind::kSame;  ///< how the sets follow each other
  std::vector<ReferenceSet> sets;  ///< same: 1 set; alternating: 2 (even k, odd k); cycle: any

  /// \brief The set of iteration k. \param k the iteration \return sets[k mod sets.size()]
  const ReferenceSet& set_for(int k) const { return sets[static_cast<size_t>(k) % sets.size()]; }
};

/// \brief Evaluates every joint of a set at t into q, dq, ddq (each of length n).
/// \param set the references, one per joint
/// \param t time, s
/// \param[out] q q_d(t)
/// \param[out] dq q_d'(t)
/// \param[out] ddq q_d''(t)
void eval_reference(const ReferenceSet& set, double t, Vec& q, Vec& dq, Vec& ddq);

/// \brief The paper's alternating schedule (46)-(47). \return it
ReferenceSchedule paper_reference_schedule();

}  // namespace ilc
