// The field tables (ilc/sim/scenario_fields.hpp, ilc/tuner/spec_fields.hpp,
// ilc/identify/spec_fields.hpp) against the checks and the file format: every row with a rule is
// enforced by its section's validate() under its own name, and every section written by
// scenario_to_yaml reads back to the same file, row by row.
#define BOOST_TEST_MODULE field_tables
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>

#include "ilc/front/scenario_file.hpp"
#include "ilc/identify/spec_fields.hpp"
#include "ilc/sim/scenario_fields.hpp"
#include "ilc/tuner/spec_fields.hpp"

using namespace ilc;
using fields::Choice;
using fields::Need;
using fields::Rule;
using fields::Size;

namespace {

// A value that breaks `r` (and no other rule of the row).
double breaking(Rule r) {
  switch (r) {
    case Rule::kFinite: return std::numeric_limits<double>::quiet_NaN();
    case Rule::kPositive: return 0.0;
    case Rule::kNonNegative: return -1.0;
    case Rule::kOpenUnit: return 1.0;
    case Rule::kHalfOpenUnit: return 0.0;
  }
  return 0.0;
}

// Breaks the target-th row it visits that has a rule (numbers, whole numbers, lists that are
// given); `broken` names the row's field as the messages do. Rows without a rule count too, so
// that `rows` is the table's length.
struct RowBreaker {
  int target = 0;
  int rows = 0;
  std::string prefix, broken;

  template <class D>
  void number(const char* key, D& x, Need, Rule r, const char*) {
    if (rows++ == target) x = breaking(r), broken = prefix + key;
  }
  template <class I>
  void integer(const char* key, I& x, long, long hi, Need, const char*) {
    if (rows++ == target) x = static_cast<I>(hi + 1), broken = prefix + key;
  }
  template <class... A>
  void choice(const char*, A&&...) { ++rows; }
  template <class... A>
  void choice_list(const char*, A&&...) { ++rows; }
  template <class... A>
  void text(const char*, A&&...) { ++rows; }
  template <class... A>
  void structured(const char*, A&&...) { ++rows; }
  template <class L>
  void vector(const char* key, L& x, Size, Rule r, Need, const char*) {
    if (rows++ == target && x.size() > 0) x[0] = breaking(r), broken = prefix + key + "[0]";
  }
  template <class F>
  void section(const char* key, Need, const char*, F&& describe) {
    ++rows;
    const std::string outer = prefix;
    prefix += std::string(key) + ".";
    describe(*this);
    prefix = outer;
  }
};

using Describe = std::function<void(RowBreaker&, ScenarioFile&)>;

// For every row of the table: break it in a copy of `valid`, run every validate(), and expect
// the message to name the row. Returns how many rows were broken.
int break_each_row(const ScenarioFile& valid, const std::string& section, const Describe& describe) {
  int broken = 0;
  for (int target = 0;; ++target) {
    ScenarioFile f = valid;
    RowBreaker b;
    b.target = target;
    b.prefix = section + ".";
    describe(b, f);
    if (target >= b.rows) break;
    if (b.broken.empty()) continue;  // a row without a rule, or an absent list
    ++broken;
    std::string message;
    try {
      validate(f.scenario);
      tuner::validate(f.tuning, f.scenario);
      identify::validate(f.identification, f.scenario);
    } catch (const InputError& e) {
      message = e.what();
    }
    BOOST_TEST_INFO("broken: " << b.broken);
    BOOST_TEST(message.find("scenario: " + b.broken + " = ") != std::string::npos, "message: " << message);
  }
  return broken;
}

ScenarioFile example(const std::string& name) {
  return load_scenario_file(std::string(ILC_SOURCE_DIR) + "/examples/" + name + "/scenario.yaml");
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_rule_of_every_table_is_enforced_under_its_name) {
  const ScenarioFile paper = paper_scenario_file();
  const ScenarioFile puma = example("puma560");  // a URDF arm, with armature
  BOOST_REQUIRE(puma.scenario.arm.armature.size() > 0);
  const auto core = [](auto describe) {
    return [describe](RowBreaker& b, ScenarioFile& f) { describe(b, f.scenario); };
  };
  int n = 0;
  n += break_each_row(paper, "arm", core([](auto& b, Scenario& s) { fields::describe_planar_2link(b, s.arm); }));
  n += break_each_row(puma, "arm", core([](auto& b, Scenario& s) { fields::describe_urdf_arm(b, s.arm); }));
  n += break_each_row(paper, "references.sets[0][0]", core([](auto& b, Scenario& s) {
                        fields::describe_sinusoid(b, s.references.sets[0][0]);
                      }));
  n += break_each_row(paper, "initial_state",
                      core([](auto& b, Scenario& s) { fields::describe_initial_state(b, s.initial_state); }));
  n += break_each_row(paper, "disturbance", core([](auto& b, Scenario& s) {
                        fields::DisturbanceColumns c = fields::columns_of(s.disturbance);
                        fields::describe_disturbance(b, c);
                        s.disturbance = fields::model_of(c);
                      }));
  n += break_each_row(paper, "controller",
                      core([](auto& b, Scenario& s) { fields::describe_controller(b, s.controller); }));
  n += break_each_row(paper, "time", core([](auto& b, Scenario& s) { fields::describe_time(b, s.time); }));
  n += break_each_row(paper, "solver", core([](auto& b, Scenario& s) { fields::describe_solver(b, s.solver); }));
  n += break_each_row(paper, "run", core([](auto& b, Scenario& s) { fields::describe_run(b, s); }));
  n += break_each_row(paper, "limits", core([](auto& b, Scenario& s) { fields::describe_limits(b, s.limits); }));
  n += break_each_row(paper, "tuning", [](RowBreaker& b, ScenarioFile& f) { tuner::fields::describe_tuning(b, f.tuning); });
  n += break_each_row(paper, "tuning.parameters.mu", [](RowBreaker& b, ScenarioFile& f) {
    BOOST_REQUIRE_EQUAL(f.tuning.parameters.at(0).name, "mu");
    tuner::fields::describe_tuned_parameter(b, f.tuning.parameters[0]);
  });
  n += break_each_row(paper, "identification", [](RowBreaker& b, ScenarioFile& f) {
    identify::fields::describe_identification(b, f.identification);
  });
  // The count of rows with a rule that the two files give: a table that lost its rows (or a
  // visitor that stopped visiting them) would pass the loop above vacuously.
  BOOST_TEST_MESSAGE("rows broken: " << n);
  BOOST_TEST(n >= 60);
}

// Every row survives scenario_to_yaml and back: the second writing equals the first (the first
// is the shipped file with its defaults filled in).
BOOST_AUTO_TEST_CASE(every_section_reads_back_as_written) {
  for (const ScenarioFile& f : {paper_scenario_file(), example("puma560"), example("arm_3dof")}) {
    const std::string once = scenario_to_yaml(f);
    const std::string twice = scenario_to_yaml(parse_scenario_file(once, "written"));
    BOOST_TEST(once == twice);
    for (const char* key : {"method: bdf", "rtol:", "layer_levels:", "design_evals:", "theta_in_control:"})
      BOOST_TEST(once.find(key) != std::string::npos, key);
  }
}

// Texts that YAML would read otherwise unquoted (': ', ' #', quotes, a leading '-' or '&', 'on')
// are written so that they read back unchanged.
BOOST_AUTO_TEST_CASE(texts_that_need_quotes_read_back_unchanged) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ilc field: #1 'q' \"x\" & -y";
  fs::create_directories(dir);
  const fs::path urdf = dir / "- on: arm #.urdf";
  fs::copy_file(std::string(ILC_SOURCE_DIR) + "/examples/urdf/arm_3dof.urdf", urdf, fs::copy_options::overwrite_existing);
  ScenarioFile f = example("arm_3dof");
  f.scenario.arm.urdf_file = urdf.string();
  f.tuning = paper_scenario_file().tuning;
  f.tuning.algorithm = "on";  // a YAML 1.1 boolean word: must stay the text
  const ScenarioFile back = parse_scenario_file(scenario_to_yaml(f), "written");
  BOOST_TEST(back.scenario.arm.urdf_file == urdf.string());
  BOOST_TEST(back.tuning.algorithm == "on");
  fs::remove_all(dir);
}
