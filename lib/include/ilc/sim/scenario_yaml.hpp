// Scenario files (YAML). Unknown keys, missing fields, wrong types and values that break a
// rule are refused with an InputError naming the field; see examples/paper_2link/scenario.yaml
// for every key with its meaning.
#pragma once

#include <string>

#include "ilc/sim/scenario.hpp"

namespace ilc {

// Parses and validates. `source` names the file in messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
Scenario load_scenario_file(const std::string& path);

// The paper's Section V, the text of examples/paper_2link/scenario.yaml compiled in.
const std::string& paper_scenario_yaml();
Scenario paper_scenario();

}  // namespace ilc
