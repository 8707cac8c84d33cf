#include "ilc/tuner/spec.hpp"

#include "ilc/sim/field_checks.hpp"
#include "ilc/tuner/spec_fields.hpp"

namespace ilc::tuner {

using checks::fail;

std::string to_string(TuningObjective o) {
  return o == TuningObjective::kTracking ? "tracking" : "bound-ratio";
}

namespace {

void validate_parameters(const std::vector<TunedParameter>& ps) {
  for (size_t i = 0; i < ps.size(); ++i) {
    const TunedParameter& p = ps[i];
    const std::string f = "tuning.parameters." + p.name;
    if (!is_tunable_gain(p.name))
      throw InputError("scenario: " + f + ": unknown parameter (tunable: " + tunable_gain_names() + ")");
    for (size_t j = 0; j < i; ++j)
      if (ps[j].name == p.name) throw InputError("scenario: " + f + ": given twice");
    fields::describe_tuned_parameter(checks::FieldValidator(f + ".", 0), p);
    if (!(p.lower < p.upper)) fail(f + ".lower", p.lower, "must be < " + f + ".upper");
  }
}

}  // namespace

void validate(const TuningSpec& T, const Scenario& s) {
  validate_parameters(T.parameters);
  if (T.parameters.empty()) return;  // no tuning section: the defaults are not the user's
  fields::describe_tuning(checks::FieldValidator("tuning.", s.dof()), T);
  if (T.algorithm.empty()) throw InputError("scenario: tuning.algorithm: must name an NLopt algorithm");
}

}  // namespace ilc::tuner
