// The top level of a scenario file: its sections, each read and written by its own table
// (ilc/sim/scenario_fields.hpp, ilc/tuner/spec_fields.hpp, ilc/identify/spec_fields.hpp).
#pragma once

#include "ilc/core/fields.hpp"
#include "ilc/front/scenario_file.hpp"

namespace ilc {

template <class V, class F>
void describe_scenario_file(V&& v, F& file) {
  using fields::Need;
  v.text("name", file.scenario.name, Need::kOptional,
         "names the output folder: letters, digits, '_', '-', '.' (not first)");
  v.structured("arm", Need::kRequired, "mapping with a type", "the manipulator (arm, by its type)");
  v.structured("references", Need::kRequired, "mapping", "the desired trajectory of every iteration");
  v.structured("initial_state", Need::kRequired, "mapping", "the random initial states (45)");
  v.structured("disturbance", Need::kRequired, "mapping", "the random disturbances and their bound");
  v.structured("controller", Need::kRequired, "mapping", "the gains and the readings of the laws (17)-(19)");
  v.structured("time", Need::kRequired, "mapping", "the trial and its grid");
  v.structured("solver", Need::kOptional, "mapping", "the plant's integrator");
  v.structured("run", Need::kRequired, "mapping", "iterations, seed and what is stored");
  v.structured("limits", Need::kOptional, "mapping", "what the arm's actuators can do (`ilc tune`'s constraints)");
  v.structured("tuning", Need::kOptional, "mapping", "what `ilc tune` searches; the other commands ignore it");
  v.structured("identification", Need::kOptional, "mapping", "what `ilc identify` does; the others ignore it");
}

}  // namespace ilc
