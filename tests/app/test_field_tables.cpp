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
#include <type_traits>

#include <unistd.h>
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

// Breaks the target-th row it visits that has a rule (numbers, whole numbers above their range or
// with `below` under it, lists that are given); `broken` names the row's field as the messages
// do. Rows without a rule count too, so that `rows` is the table's length.
struct RowBreaker {
  int target = 0;
  bool below = false;
  int rows = 0;
  bool integer_row = false;  // the broken row is a whole number
  std::string prefix, broken;

  template <class D>
  void number(const char* key, D& x, Need, Rule r, const char*) {
    if (rows++ == target) x = breaking(r), broken = prefix + key;
  }
  template <class I>
  void integer(const char* key, I& x, long lo, long hi, Need, const char*) {
    if (rows++ != target) return;
    if (below && (lo == 0 && std::is_unsigned_v<I>)) return;  // no value of I is below 0
    x = static_cast<I>(below ? lo - 1 : hi + 1), broken = prefix + key, integer_row = true;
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
// the message to name the row. Returns how many rows were broken (whole numbers count twice:
// above and below their range).
int break_each_row(const ScenarioFile& valid, const std::string& section, const Describe& describe) {
  int broken = 0;
  for (int pass = 0; pass < 2; ++pass)
  for (int target = 0;; ++target) {
    ScenarioFile f = valid;
    RowBreaker b;
    b.target = target;
    b.below = pass == 1;
    b.prefix = section + ".";
    describe(b, f);
    if (target >= b.rows) break;
    if (b.broken.empty() || (b.below && !b.integer_row)) continue;  // nothing to break, or not a whole number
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

// Numbers and given lists: arm 5 (planar) + 3 (urdf: gravity, armature, friction_smoothing),
// sinusoid 4, polynomial 1, initial_state 4, disturbance 4, controller 8, time 3, solver 5,
// limits 3, tuning 4, tuned parameter 2, identification 12 (7 numbers, and 5 lists the paper
// file gives) = 58. Whole numbers, above and below: time 1, solver 2, run 2 (the seed above
// only: 3 breaks), tuning 3, identification 3 = 11 rows, 21 breaks. 58 + 21 = 79.
constexpr int kRowsWithRules = 79;

BOOST_AUTO_TEST_CASE(every_rule_of_every_table_is_enforced_under_its_name) {
  ScenarioFile paper = paper_scenario_file();
  paper.scenario.limits.torque_rate = 100 * paper.scenario.limits.torque;  // the file has it off
  paper.scenario.limits.torque_rms = paper.scenario.limits.torque;
  BOOST_REQUIRE(paper.scenario.references.sets.at(1).at(0).kind == JointReference::Kind::kPolynomial);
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
  n += break_each_row(paper, "references.sets[1][0]", core([](auto& b, Scenario& s) {
                        fields::describe_polynomial(b, s.references.sets[1][0]);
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
  // Every row with a rule that the two files give, counted by hand from the tables (whole numbers
  // twice, the seed once: nothing of its type is below 0): a table that lost a row, or a visitor
  // that stopped visiting one, would otherwise pass the loops above vacuously.
  BOOST_TEST_MESSAGE("rows broken: " << n);
  BOOST_TEST(n == kRowsWithRules);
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

// Texts that YAML would read otherwise (': ', ' #', quotes, a leading '- ' or '&') are written
// so that they read back unchanged: the algorithm's text is free, and a URDF path may hold them.
BOOST_AUTO_TEST_CASE(texts_that_need_quotes_read_back_unchanged) {
  namespace fs = std::filesystem;
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("ilc field: #" + std::to_string(::getpid()) + " 'q' \"x\"");
    ~Dir() { fs::remove_all(path); }
  } dir;
  fs::create_directories(dir.path);
  const fs::path urdf = dir.path / "- on: arm #.urdf";
  fs::copy_file(std::string(ILC_SOURCE_DIR) + "/examples/urdf/arm_3dof.urdf", urdf);
  ScenarioFile f = example("arm_3dof");
  f.scenario.arm.urdf_file = urdf.string();
  f.tuning = paper_scenario_file().tuning;
  for (const std::string text : {"- &x: #y 'z' \"w\"", "&anchor", "*alias", "[x]", "a #b", "null", "~"}) {
    f.tuning.algorithm = text;
    const std::string yaml = scenario_to_yaml(f);
    const ScenarioFile back = parse_scenario_file(yaml, "written");
    BOOST_TEST(back.scenario.arm.urdf_file == urdf.string());
    BOOST_TEST(back.tuning.algorithm == text);
  }
}
