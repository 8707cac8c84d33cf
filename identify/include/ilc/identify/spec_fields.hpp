/// \file
/// \brief The identifier's section of a scenario file, `identification`, as a field table
/// (ilc/core/fields.hpp): the reader, the writer, validate() and the key reference all visit it.
#pragma once

#include "ilc/core/fields.hpp"
#include "ilc/identify/spec.hpp"

namespace ilc::identify::fields {

using ilc::fields::Need;
using ilc::fields::Rule;
using ilc::fields::Size;

/// \brief `identification`: the excitation, the synthetic experiment, the preprocessing and the
/// output error; every key is optional.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam I IdentificationSpec, const or not
/// \param v the visitor
/// \param s the section
template <class V, class I>
void describe_identification(V&& v, I& s) {
  v.integer("harmonics", s.harmonics, 1, 50, Need::kOptional, "of the excitation's Fourier series per joint");
  v.number("period", s.period, Need::kOptional, Rule::kPositive, "s, of the excitation");
  v.vector("q_min", s.q_min, Size::kPerJoint, Rule::kFinite, Need::kOptional,
           "rad, one per joint, the excitation's lower joint limits (give with q_max, q_min < q_max); absent: a "
           "URDF arm's limits less 5%, else -1.5");
  v.vector("q_max", s.q_max, Size::kPerJoint, Rule::kFinite, Need::kOptional,
           "rad, the upper joint limits; absent: as q_min, else 1.5");
  v.vector("dq_max", s.dq_max, Size::kPerJoint, Rule::kPositive, Need::kOptional,
           "rad/s, the velocity limits; absent: a URDF arm's velocity limits, else 3");
  v.integer("design_evals", s.design_evals, 1, 100000000L, Need::kOptional, "NLopt evaluations of the design");
  v.vector("kp", s.kp, Size::kPerJoint, Rule::kPositive, Need::kOptional,
           "the synthetic experiment's PD law, one per joint; absent: 400 for every joint");
  v.vector("kd", s.kd, Size::kPerJoint, Rule::kPositive, Need::kOptional, "absent: 40 for every joint");
  v.number("sample_step", s.sample_step, Need::kOptional, Rule::kPositive,
           "s; the record must have 200 .. 1e7 samples");
  v.number("duration", s.duration, Need::kOptional, Rule::kNonNegative, "s of the record; 0: one period");
  v.number("q_noise", s.q_noise, Need::kOptional, Rule::kNonNegative,
           "rad, standard deviation of the measured q (ilc identify --noise overrides)");
  v.number("tau_noise", s.tau_noise, Need::kOptional, Rule::kNonNegative,
           "N m, of the measured torque (--torque-noise overrides)");
  v.number("cutoff_hz", s.cutoff_hz, Need::kOptional, Rule::kNonNegative,
           "Hz, of the preprocessing filter, below Nyquist; 0: 10 x the top harmonic (synthetic), 20 Hz (a log)");
  v.integer("filter_order", s.filter_order, 2, 8, Need::kOptional, "of the filter; even");
  v.number("segment_seconds", s.segment_seconds, Need::kOptional, Rule::kPositive,
           "s, open-loop segments of the output error on a log");
}

}  // namespace ilc::identify::fields
