// Reference trajectories q_d, q_d', q_d'' per joint, and the iteration schedule that picks
// the reference set of iteration k (the paper's (46)-(47) alternate with the parity of k).
#pragma once

#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

// One joint's reference. Two forms, enough for the paper and the usual test trajectories:
//   sinusoid:   offset + amplitude * f(omega t + phase), f = cos or sin
//   polynomial: sum_i c_i t^i
struct JointReference {
  enum class Kind { kSinusoid, kPolynomial };
  Kind kind = Kind::kPolynomial;
  double offset = 0.0, amplitude = 0.0, omega = 0.0, phase = 0.0;
  bool use_sin = false;
  std::vector<double> coefficients;  // c_0, c_1, ... for a polynomial

  // Writes q_d(t), q_d'(t), q_d''(t).
  void eval(double t, double& q, double& dq, double& ddq) const;
};

using ReferenceSet = std::vector<JointReference>;  // one entry per joint

struct ReferenceSchedule {
  enum class Kind { kSame, kAlternating, kCycle };
  Kind kind = Kind::kSame;
  std::vector<ReferenceSet> sets;  // same: 1 set; alternating: 2 (even k, odd k); cycle: any

  const ReferenceSet& set_for(int k) const { return sets[static_cast<size_t>(k) % sets.size()]; }
};

// Evaluates every joint of a set at t into q, dq, ddq (each of length n).
void eval_reference(const ReferenceSet& set, double t, Vec& q, Vec& dq, Vec& ddq);

// The paper's alternating schedule (46)-(47).
ReferenceSchedule paper_reference_schedule();

}  // namespace ilc
