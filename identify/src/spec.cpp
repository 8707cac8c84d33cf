#include "ilc/identify/spec.hpp"

#include "ilc/identify/spec_fields.hpp"
#include "ilc/sim/field_checks.hpp"

namespace ilc::identify {

using checks::fail;

namespace {

// The joint limits: both or neither, q_min < q_max.
void validate_joint_limits(const IdentificationSpec& I, const std::string& p) {
  if ((I.q_min.size() > 0) != (I.q_max.size() > 0))
    throw InputError("scenario: identification.q_min and q_max: give both or neither");
  for (Eigen::Index j = 0; j < I.q_min.size(); ++j)
    if (!(I.q_min[j] < I.q_max[j]))
      fail(p + "q_min[" + std::to_string(j) + "]", I.q_min[j], "must be < q_max[" + std::to_string(j) + "]");
}

}  // namespace

void validate(const IdentificationSpec& I, const Scenario& s) {
  const std::string p = "identification.";
  fields::describe_identification(checks::FieldValidator(p, s.dof()), I);
  validate_joint_limits(I, p);
  const double length_s = I.duration > 0 ? I.duration : I.period;
  if (length_s / I.sample_step < 200)
    fail(p + "sample_step", I.sample_step, "gives fewer than 200 samples over the record (a quarter validates a log)");
  if (length_s / I.sample_step > 1e7) fail(p + "sample_step", I.sample_step, "gives more than 1e7 samples");
  if (I.cutoff_hz > 0 && !(I.cutoff_hz < 0.5 / I.sample_step))
    fail(p + "cutoff_hz", I.cutoff_hz, "must be below the Nyquist frequency 1 / (2 sample_step)");
  if (I.filter_order % 2) fail(p + "filter_order", I.filter_order, "must be even, in 2..8");
}

}  // namespace ilc::identify
