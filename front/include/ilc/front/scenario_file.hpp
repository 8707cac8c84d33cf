// Scenario files (YAML). Unknown keys, missing fields, wrong types and values that break a
// rule are refused with an InputError naming the field; see examples/paper_2link/scenario.yaml
// for every key with its meaning.
#pragma once

#include <string>

#include "ilc/identify/spec.hpp"
#include "ilc/sim/draws.hpp"
#include "ilc/sim/paper_scenario.hpp"
#include "ilc/sim/scenario.hpp"
#include "ilc/tuner/spec.hpp"

namespace ilc {

// One scenario file: the scenario, and the sections the tuner and the identifier own (each
// ignored by the other commands). A file without a tuning section has tuning.parameters empty.
struct ScenarioFile {
  Scenario scenario;
  tuner::TuningSpec tuning;
  identify::IdentificationSpec identification;
};

// Parses and validates every section. `source` names the file in messages.
ScenarioFile parse_scenario_file(const std::string& yaml_text, const std::string& source);
// The scenario alone, for callers that need no other section (the others are still validated).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
ScenarioFile load_scenario_file(const std::string& path);

// Writes a scenario file as YAML that parse_scenario_file() reads back to the same content (every
// double in its shortest exact text); `comment` lines go first, as YAML comments.
std::string scenario_to_yaml(const ScenarioFile& f, const std::string& comment = "");
// The same with each key's meaning (from its field table) as a comment above it: a file to edit.
std::string scenario_to_commented_yaml(const ScenarioFile& f, const std::string& comment = "");

// The key reference, markdown: every key of every section from the field tables the reader and
// the writer use (docs/guide/scenario-keys.md is this text).
std::string scenario_key_reference();

// The paper's Section V, the text of examples/paper_2link/scenario.yaml compiled in, and the file
// it reads to (its scenario equals the core's paper_scenario(), ilc/sim/paper_scenario.hpp).
const std::string& paper_scenario_yaml();
ScenarioFile paper_scenario_file();

}  // namespace ilc
