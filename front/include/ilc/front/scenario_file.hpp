/// \file
/// \brief Scenario files (YAML).
///
/// Unknown keys, missing fields, wrong types and values that break a rule are refused with an
/// InputError naming the field; see examples/paper_2link/scenario.yaml for every key with its
/// meaning.
#pragma once

#include <string>

#include "ilc/identify/spec.hpp"
#include "ilc/sim/draws.hpp"
#include "ilc/sim/paper_scenario.hpp"
#include "ilc/sim/scenario.hpp"
#include "ilc/tuner/spec.hpp"

namespace ilc {

/// \brief One scenario file: the scenario, and the sections the tuner and the identifier own
/// (each ignored by the other commands).
///
/// A file without a tuning section has tuning.parameters empty.
struct ScenarioFile {
  Scenario scenario;  ///< the scenario
  tuner::TuningSpec tuning;  ///< the `tuning` section
  identify::IdentificationSpec identification;  ///< the `identification` section
};

/// \brief Parses and validates every section.
/// \param yaml_text the file's text
/// \param source names the file in messages
/// \return the file's content
ScenarioFile parse_scenario_file(const std::string& yaml_text, const std::string& source);
/// \brief The scenario alone, for callers that need no other section (the others are still
/// validated).
/// \param yaml_text the file's text
/// \param source names the file in messages
/// \return the scenario
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
/// \brief Reads, parses and validates a scenario file.
/// \param path the file
/// \return the file's content
ScenarioFile load_scenario_file(const std::string& path);

/// \brief Writes a scenario file as YAML that parse_scenario_file() reads back to the same
/// content (every double in its shortest exact text).
/// \param f the file's content
/// \param comment lines that go first, as YAML comments
/// \return the YAML text
std::string scenario_to_yaml(const ScenarioFile& f, const std::string& comment = "");
/// \brief The same with each key's meaning (from its field table) as a comment above it: a file
/// to edit.
/// \param f the file's content
/// \param comment lines that go first, as YAML comments
/// \return the YAML text
std::string scenario_to_commented_yaml(const ScenarioFile& f, const std::string& comment = "");

/// \brief The key reference, markdown: every key of every section from the field tables the
/// reader and the writer use (docs/guide/scenario-keys.md is this text).
/// \return the markdown text
std::string scenario_key_reference();

/// \brief The paper's Section V, the text of examples/paper_2link/scenario.yaml compiled in.
/// \return the YAML text
const std::string& paper_scenario_yaml();
/// \brief The file paper_scenario_yaml() reads to (its scenario equals the core's
/// paper_scenario(), ilc/sim/paper_scenario.hpp).
/// \return the file's content
ScenarioFile paper_scenario_file();

}  // namespace ilc
