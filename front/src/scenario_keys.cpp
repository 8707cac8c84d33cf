// The key reference (docs/guide/scenario-keys.md), written by visiting the same field tables the
// reader and the writer visit, so that the page cannot drift from the format.
#include <cctype>
#include <string>
#include <vector>

#include "ilc/front/scenario_file.hpp"
#include "ilc/identify/spec_fields.hpp"
#include "ilc/io/csv.hpp"
#include "ilc/sim/scenario_fields.hpp"
#include "ilc/tuner/spec_fields.hpp"
#include "scenario_sections.hpp"

namespace ilc {
namespace {

using fields::Choice;
using fields::Need;
using fields::Rule;
using fields::Size;

// A table cell: '|' would end the cell, and '<' before a letter start an HTML tag (<dynamics>).
std::string cell(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const bool tag = s[i] == '<' && i + 1 < s.size() && (std::isalpha(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '/');
    out += s[i] == '|' ? "\\|" : tag ? "&lt;" : std::string(1, s[i]);
  }
  return out;
}

std::string number_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

template <class E, std::size_t N>
std::string word_list(const Choice<E> (&names)[N]) {
  std::string s;
  for (const Choice<E>& c : names) s += (s.empty() ? "`" : ", `") + std::string(c.name) + "`";
  return s;
}

// One markdown table per section: key, type, default, rule, meaning; a nested mapping's keys as
// "q.base".
class DocWriter {
 public:
  explicit DocWriter(std::string prefix = "") : prefix_(std::move(prefix)) {}

  template <class D>
  void number(const char* key, const D& x, Need need, Rule rule, const char* meaning) {
    row(key, "number", need, number_text(x), fields::rule_text(rule), meaning);
  }
  template <class I>
  void integer(const char* key, const I& x, long lo, long hi, Need need, const char* meaning) {
    row(key, "whole number", need, std::to_string(x), std::to_string(lo) + " .. " + std::to_string(hi), meaning);
  }
  template <class E, std::size_t N>
  void choice(const char* key, const E& x, const Choice<E> (&names)[N], Need need, const char* meaning) {
    const char* name = fields::name_of(names, x);
    row(key, "word", need, name ? std::string("`") + name + "`" : "", word_list(names), meaning);
  }
  template <class L, class E, std::size_t N>
  void choice_list(const char* key, const L&, const Choice<E> (&names)[N], Size size, Need need,
                   const char* meaning) {
    row(key, "list of words" + count(size), need, "", "each " + word_list(names), meaning);
  }
  void text(const char* key, const std::string& x, Need need, const char* meaning) {
    row(key, "text", need, x.empty() ? "" : "`" + x + "`", "UTF-8", meaning);
  }
  template <class L>
  void vector(const char* key, const L& x, Size size, Rule rule, Need need, const char* meaning) {
    std::string value;
    for (size_t i = 0; i < static_cast<size_t>(x.size()); ++i)
      value += (i ? ", " : "[") + number_text(x[static_cast<decltype(x.size())>(i)]);
    if (!value.empty()) value += "]";
    std::string r = std::string("each ") + fields::rule_text(rule);
    if (need == Need::kOptionalOff) r += "; or `off`";
    row(key, "list of numbers" + count(size), need, value, r, meaning);
  }
  template <class F>
  void section(const char* key, Need need, const char* meaning, F&& describe) {
    row(key, "mapping", need, "", "", meaning);
    DocWriter inner(prefix_ + key + ".");
    describe(inner);
    for (std::string& r : inner.rows_) rows_.push_back(std::move(r));
  }
  void structured(const char* key, Need need, const char* type, const char* meaning) {
    row(key, type, need, "", "", meaning);
  }

  std::string table() const {
    std::string t = "| key | type | default | rule | meaning |\n|---|---|---|---|---|\n";
    for (const std::string& r : rows_) t += r;
    return t;
  }

 private:
  static std::string count(Size size) {
    return size == Size::kPerJoint ? ", one per joint" : size == Size::kThree ? " (3)" : "";
  }
  void row(const char* key, const std::string& type, Need need, const std::string& value,
           const std::string& rule, const char* meaning) {
    const std::string def = need == Need::kRequired ? "required" : value.empty() ? "absent" : value;
    rows_.push_back("| `" + prefix_ + key + "` | " + cell(type) + " | " + cell(def) + " | " + cell(rule) + " | " +
                    cell(meaning) + " |\n");
  }
  std::string prefix_;
  std::vector<std::string> rows_;
};

template <class F>
std::string section(const std::string& title, const std::string& intro, F&& describe) {
  DocWriter doc;
  describe(doc);
  return "## " + title + "\n\n" + (intro.empty() ? "" : intro + "\n\n") + doc.table() + "\n";
}

}  // namespace

std::string scenario_key_reference() {
  const ScenarioFile file;  // the defaults
  const Scenario& s = file.scenario;
  const JointReference ref;
  const fields::DisturbanceColumns columns;
  const tuner::TunedParameter tuned;
  std::string page =
      "# Scenario keys\n\n"
      "Every key of a scenario file, section by section: its type, its default (`required` keys have none;\n"
      "`absent` means the meaning says what an absent key does), the rule its value must obey on its own,\n"
      "and what it means. Rules between keys (t_h < T) are stated in the meaning. How files are read and\n"
      "what is refused: [Scenario files](scenario.md); a commented example with every key:\n"
      "`examples/paper_2link/scenario.yaml`.\n\n"
      "This page is generated from the tables the reader, the writer and the checks use\n"
      "(`ilc/sim/scenario_fields.hpp`, `ilc/tuner/spec_fields.hpp`, `ilc/identify/spec_fields.hpp`):\n"
      "`build/app/ilc_scenario_keys > docs/guide/scenario-keys.md` remakes it, and the CTest\n"
      "`docs.scenario_keys` fails when it differs from them.\n\n";
  page += section("Top level", "", [&](auto& v) { describe_scenario_file(v, file); });
  page += section("arm: planar_2link", "", [&](auto& v) { fields::describe_planar_2link(v, s.arm); });
  page += section("arm: urdf", "See [Arms from URDF](urdf.md).", [&](auto& v) { fields::describe_urdf_arm(v, s.arm); });
  page += section("references", "", [&](auto& v) { fields::describe_references(v, s.references); });
  page += section("references.sets[k][j]: sinusoid", "One joint's reference.",
                  [&](auto& v) { fields::describe_sinusoid(v, ref); });
  page += section("references.sets[k][j]: polynomial", "", [&](auto& v) { fields::describe_polynomial(v, ref); });
  page += section("initial_state", "", [&](auto& v) { fields::describe_initial_state(v, s.initial_state); });
  page += section("disturbance", "", [&](auto& v) { fields::describe_disturbance(v, columns); });
  page += section("controller", "", [&](auto& v) { fields::describe_controller(v, s.controller); });
  page += section("time", "", [&](auto& v) { fields::describe_time(v, s.time); });
  page += section("solver", "", [&](auto& v) { fields::describe_solver(v, s.solver); });
  page += section("run", "", [&](auto& v) { fields::describe_run(v, s); });
  page += section("limits", "", [&](auto& v) { fields::describe_limits(v, s.limits); });
  page += section("tuning", "See [Tuning gains](tune.md).", [&](auto& v) { tuner::fields::describe_tuning(v, file.tuning); });
  page += section("tuning.parameters.GAIN", "One searched gain.",
                  [&](auto& v) { tuner::fields::describe_tuned_parameter(v, tuned); });
  page += section("identification", "See [Identifying the arm](identify.md).",
                  [&](auto& v) { identify::fields::describe_identification(v, file.identification); });
  return page;
}

}  // namespace ilc
