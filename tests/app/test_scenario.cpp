// Scenario validation: every bad input is refused before anything runs, with a message naming
// the field, the value and the rule.
#define BOOST_TEST_MODULE scenario
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "ilc/front/scenario_file.hpp"

using namespace ilc;

namespace {

// The shipped paper scenario with one line replaced (the first line containing `from`).
std::string paper_with(const std::string& from, const std::string& to) {
  std::string y = paper_scenario_yaml();
  const size_t start = y.find(from);
  BOOST_REQUIRE_MESSAGE(start != std::string::npos, "fixture: no line with " << from);
  const size_t end = y.find('\n', start);
  return y.substr(0, start) + to + y.substr(end);
}

// Parses and returns the InputError message, or fails the test if nothing is refused.
std::string refusal(const std::string& yaml) {
  try {
    parse_scenario(yaml, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  BOOST_FAIL("the scenario was accepted");
  return {};
}

void expect_refused(const std::string& yaml, const std::string& must_contain) {
  const std::string msg = refusal(yaml);
  BOOST_TEST_MESSAGE(msg);
  BOOST_CHECK_MESSAGE(msg.find(must_contain) != std::string::npos,
                      "message '" << msg << "' lacks '" << must_contain << "'");
  BOOST_CHECK_MESSAGE(msg.rfind("test.yaml: ", 0) == 0, "message does not name the file: " << msg);
}

}  // namespace

BOOST_AUTO_TEST_CASE(shipped_file_is_the_embedded_default) {
  std::ifstream in(std::string(ILC_SOURCE_DIR) + "/examples/paper_2link/scenario.yaml");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(file == paper_scenario_yaml());
}

BOOST_AUTO_TEST_CASE(paper_scenario_holds_section_v) {
  const Scenario s = paper_scenario();
  const Gains& g = s.controller.gains;
  BOOST_TEST(g.mu == 5.0);
  BOOST_TEST(g.gamma1 == 1.2);
  BOOST_TEST(g.gamma2 == 0.6);
  BOOST_TEST(g.phi == 0.0005);
  BOOST_TEST(g.nu == 0.0005);
  BOOST_TEST(g.thetabar == 20.0);
  BOOST_TEST(g.dbar == 5.0);
  BOOST_TEST(s.time.T == 4.0);
  BOOST_TEST(s.time.t_h == 0.6);
  BOOST_TEST(s.iterations == 21);
  BOOST_TEST(s.references.sets.size() == 2u);
  BOOST_TEST(s.disturbance.bound[0] == 0.5);
  BOOST_TEST(s.controller.saturated_theta_in_control);
}

BOOST_AUTO_TEST_CASE(unknown_key) {
  expect_refused(paper_with("  mu: 5", "  mu: 5\n  kappa: 3"), "controller.kappa: unknown key");
  expect_refused(paper_with("name: paper_2link", "nmae: paper_2link"), "nmae: unknown key");
}

BOOST_AUTO_TEST_CASE(duplicate_key) {
  expect_refused(paper_with("  mu: 5", "  mu: 5\n  mu: 500"), "controller.mu: given twice");
}

BOOST_AUTO_TEST_CASE(missing_field) {
  expect_refused(paper_with("  gamma1: 1.2", ""), "controller.gamma1: missing field");
  expect_refused(paper_with("  t_h: 0.6", ""), "time.t_h: missing field");
}

BOOST_AUTO_TEST_CASE(non_positive_gains) {
  expect_refused(paper_with("  phi: 0.0005", "  phi: 0"), "controller.phi = 0: must be > 0");
  expect_refused(paper_with("  phi: 0.0005", "  phi: -1e-3"), "controller.phi = -0.001: must be > 0");
  expect_refused(paper_with("  mu: 5", "  mu: -5"), "controller.mu = -5: must be > 0");
  expect_refused(paper_with("  alpha: 5", "  alpha: 0"), "controller.alpha = 0: must be > 0");
}

BOOST_AUTO_TEST_CASE(t_h_not_below_T) {
  expect_refused(paper_with("  t_h: 0.6", "  t_h: 4"), "time.t_h = 4: must be < time.T");
  expect_refused(paper_with("  t_h: 0.6", "  t_h: 5.5"), "time.t_h = 5.5: must be < time.T");
}

BOOST_AUTO_TEST_CASE(nan_and_inf) {
  expect_refused(paper_with("  gamma2: 0.6", "  gamma2: .nan"), "controller.gamma2");
  expect_refused(paper_with("  gamma2: 0.6", "  gamma2: .nan"), "finite");
  expect_refused(paper_with("  m1: 0.5", "  m1: .inf"), "arm.m1 = inf: must be a finite number");
  expect_refused(paper_with("  bound: [0.5, 0.5]", "  bound: [0.5, .nan]"), "disturbance.bound");
}

BOOST_AUTO_TEST_CASE(wrong_vector_length) {
  expect_refused(paper_with("  q:  {base:", "  q:  {base: [0.8, 0.82, 0.1], spread: [0.1, 0.1]}"),
                 "initial_state.q.base has 3 entries: must have one per joint (2)");
  expect_refused(paper_with("  omega: [1.0, 1.0]", "  omega: [1.0]"),
                 "disturbance.omega has 1 entries");
  expect_refused(paper_with("      - {type: sinusoid, amplitude: 1.0, omega: 2.0}", ""),
                 "references.sets[0] has 1 entries: must have one per joint (2)");
}

BOOST_AUTO_TEST_CASE(wrong_types_and_choices) {
  expect_refused(paper_with("  mu: 5", "  mu: fast"), "controller.mu = 'fast': must be a number");
  expect_refused(paper_with("  schedule: alternating", "  schedule: sometimes"),
                 "references.schedule = 'sometimes': must be one of");
  expect_refused(paper_with("  schedule: alternating", "  schedule: same"),
                 "references.sets has 2 sets: schedule 'same' needs exactly 1");
  expect_refused(paper_with("  function: [cos, sin]", "  function: [cos, tan]"),
                 "disturbance.function[1] = 'tan': must be one of cos, sin");
  expect_refused(paper_with("  iterations: 21", "  iterations: 2.5"),
                 "run.iterations = 2.5: must be a whole number in 1..100000");
  expect_refused(paper_with("  iterations: 21", "  iterations: 5e10"),
                 "run.iterations = 5e10: must be in 1..100000");
  expect_refused(paper_with("  max_steps: 200000", "  max_steps: 200000\n  max_order: 4294967297"),
                 "solver.max_order = 4294967297: must be in 1..5");
  expect_refused(paper_with("  store: [19, 20]", "  store: [4294967299]"),
                 "run.store[0] = 4294967299: must be in 0..20");
  expect_refused(paper_with("  seed: 20190312", "  seed: -3"), "run.seed = -3: must be in 0..");
  expect_refused("arm: [1, 2", "not valid YAML");
}

BOOST_AUTO_TEST_CASE(other_rules) {
  // An empty phase list is a list of the wrong length, not an absent one.
  expect_refused(paper_with("  phase: [0.0, 0.0]", "  phase: []"),
                 "disturbance.phase has 0 entries: must match disturbance.amplitude (2)");
  expect_refused(paper_with("  grid_step: 0.001", "  grid_step: 0.0007"),
                 "time.grid_step = 7e-04: must divide time.T");
  expect_refused(paper_with("  bound: [0.5, 0.5]", "  bound: [0.4, 0.5]"),
                 "disturbance.bound[0] = 0.4: must be >= |disturbance.amplitude[0]|");
  expect_refused(paper_with("  store: [19, 20]", "  store: [21]"), "run.store[0] = 21: must be in 0..20");
  expect_refused(paper_with("  grid_step: 0.001", "  grid_step: 0.000001"),
                 "time.grid_step = 1e-06: gives more than 1000000 grid intervals");
  // Absent: the default 12; 0 (grid nodes only) is allowed.
  BOOST_TEST(parse_scenario(paper_with("  layer_levels: 12", ""), "t.yaml").time.layer_levels == 12);
  BOOST_TEST(parse_scenario(paper_with("  layer_levels: 12", "  layer_levels: 0"), "t.yaml").time.layer_levels == 0);
  expect_refused(paper_with("  layer_levels: 12", "  layer_levels: 31"),
                 "time.layer_levels = 31: must be in 0..30");
  expect_refused(paper_with("  layer_levels: 12", "  layer_levels: 2.5"),
                 "time.layer_levels = 2.5: must be a whole number in 0..30");
  expect_refused(paper_with("name: paper_2link", "name: ../escape"), "name = '../escape'");
  expect_refused(paper_with("  rtol: 1.0e-7", "  rtol: 0"), "solver.rtol = 0: must be in (0, 1)");
  expect_refused(paper_with("  q:  {base:", "  q:  {base: [0.8, 0.82], spread: [-0.1, 0.1]}"),
                 "initial_state.q.spread[0] = -0.1: must be >= 0");
}

BOOST_AUTO_TEST_CASE(refined_scenario_is_tighter) {
  const Scenario s = paper_scenario();
  const Scenario r = refined(s);
  BOOST_TEST(r.solver.rtol == s.solver.rtol / 10);
  BOOST_TEST(r.solver.atol == s.solver.atol / 10);
  BOOST_TEST(r.time.grid_step == s.time.grid_step / 2);
  BOOST_CHECK_NO_THROW(validate(r));
}

BOOST_AUTO_TEST_CASE(broken_theorem_assumptions_are_named_not_refused) {
  BOOST_TEST(broken_assumptions(paper_scenario()).empty());
  const Scenario s = parse_scenario(paper_with("  thetabar: 20", "  thetabar: 0.5"), "t.yaml");
  const auto w = broken_assumptions(s);  // theta = [1.0, 0.32, 0.4]: only theta_1 is outside
  BOOST_REQUIRE_EQUAL(w.size(), 1u);
  BOOST_TEST(w[0].find("|theta_1| ((m1+m2) r1^2) = 1 exceeds controller.thetabar") != std::string::npos, w[0]);
  const Scenario d = parse_scenario(paper_with("  dbar: 5", "  dbar: 0.25"), "t.yaml");
  BOOST_TEST(broken_assumptions(d).size() == 2u);  // both d_{j,m} = 0.5 > 0.25
}

BOOST_AUTO_TEST_CASE(schedules_same_and_cycle) {
  // A user's references: one set every iteration, or a cycle through three.
  const std::string same = paper_with("  schedule: alternating", "  schedule: same");
  const size_t odd = same.find("    - - {type: polynomial");
  const size_t end = same.find("\ninitial_state:");
  const Scenario s = parse_scenario(same.substr(0, odd) + same.substr(end + 1), "same.yaml");
  BOOST_TEST(s.references.sets.size() == 1u);
  BOOST_TEST(&s.references.set_for(0) == &s.references.set_for(7));

  std::string cyc = paper_with("  schedule: alternating", "  schedule: cycle");
  const size_t at = cyc.find("\ninitial_state:");
  cyc.insert(at, "\n    - - {type: sinusoid, offset: 0.3, amplitude: 0.2, omega: 1.5, phase: 0.1, function: sin}"
                 "\n      - {type: polynomial, coefficients: [0.5]}");
  const Scenario c = parse_scenario(cyc, "cycle.yaml");
  BOOST_REQUIRE_EQUAL(c.references.sets.size(), 3u);
  for (int k = 0; k < 9; ++k) BOOST_TEST(&c.references.set_for(k) == &c.references.sets[k % 3]);
  const JointReference& r = c.references.set_for(5)[0];  // k = 5 -> the third set
  double q, dq, ddq;
  r.eval(2.0, q, dq, ddq);
  BOOST_TEST(q == 0.3 + 0.2 * std::sin(1.5 * 2.0 + 0.1));
}

BOOST_AUTO_TEST_CASE(yaml_writer_round_trip_is_exact) {
  ScenarioFile file = paper_scenario_file();
  Scenario& s = file.scenario;
  s.controller.gains.alpha = 0.1 + 0.2;  // a double with no short decimal form
  s.draws = draw_uniform(s.dof(), s.iterations, 99).r;
  s.store = {3, 7};
  s.time.layer_levels = 5;  // not the default, so a writer that dropped it would be caught
  const ScenarioFile back_file = parse_scenario_file(scenario_to_yaml(file, "written by a test"), "round.yaml");
  const Scenario& back = back_file.scenario;
  BOOST_TEST(back.time.layer_levels == 5);
  BOOST_TEST(back.controller.gains.alpha == s.controller.gains.alpha);
  BOOST_TEST(back.store == s.store);
  BOOST_REQUIRE_EQUAL(back.draws.size(), s.draws.size());
  for (size_t k = 0; k < s.draws.size(); ++k) BOOST_TEST((back.draws[k] == s.draws[k]));
  // Everything else: written again, the text is the same.
  BOOST_TEST(scenario_to_yaml(back_file) == scenario_to_yaml(file));
  BOOST_TEST(parse_scenario(scenario_to_yaml(paper_scenario_file()), "paper").draws.empty());  // none written
  BOOST_TEST(scenario_to_yaml(paper_scenario_file()).find("\n  draws:\n") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(explicit_draws_are_validated_and_used) {
  Scenario s = paper_scenario();
  s.iterations = 2;
  s.store = {1};
  s.draws = {Vec::Constant(6, 0.5), Vec::Constant(6, 0.25)};
  BOOST_CHECK_NO_THROW(validate(s));
  const Draws d = scenario_draws(s);
  BOOST_TEST((d.r[1] == s.draws[1]));
  s.draws[1][4] = 1.5;
  BOOST_CHECK_EXCEPTION(validate(s), InputError, [](const InputError& e) {
    return std::string(e.what()).find("run.draws[1][4] = 1.5: must be in [0, 1]") != std::string::npos;
  });
  s.draws.pop_back();
  BOOST_CHECK_EXCEPTION(validate(s), InputError, [](const InputError& e) {
    return std::string(e.what()).find("run.draws") != std::string::npos;
  });
}

// The fixed-step comparison plant (solver.method: rk4): its step must divide the grid step.
BOOST_AUTO_TEST_CASE(rk4_method) {
  const std::string rtol = "  rtol: 1.0e-7";
  const ScenarioFile file = parse_scenario_file(paper_with(rtol, "  method: rk4\n  rk4_step: 0.00025\n" + rtol), "rk4.yaml");
  const Scenario& s = file.scenario;
  BOOST_TEST((s.solver.method == SolverOptions::Method::kRk4));
  BOOST_TEST(s.solver.rk4_step == 0.00025);
  BOOST_TEST(scenario_to_yaml(parse_scenario_file(scenario_to_yaml(file), "again")) == scenario_to_yaml(file));
  expect_refused(paper_with(rtol, "  method: rk4\n  rk4_step: 0.0003\n" + rtol),
                 "solver.rk4_step = 3e-04: must divide time.grid_step into a whole number of steps");
  expect_refused(paper_with(rtol, "  method: rk4\n" + rtol), "solver.rk4_step = 0: must be > 0");
  expect_refused(paper_with(rtol, "  method: euler\n" + rtol), "solver.method = 'euler': must be one of bdf, rk4");
}

// A URDF arm: parameters and armature are read, validated naming the field, and round-trip;
// URDF friction, which the plant (1) does not have, is named rather than dropped silently.
BOOST_AUTO_TEST_CASE(urdf_arm_keys_round_trip_and_friction_is_named) {
  std::ifstream in(std::string(ILC_SOURCE_DIR) + "/examples/arm_3dof/scenario.yaml");
  std::string y((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  y.replace(y.find("file: ../urdf/arm_3dof.urdf"), 27,
            "file: " + std::string(ILC_SOURCE_DIR) + "/examples/urdf/arm_3dof.urdf");
  const std::string with = y.replace(y.find("  parameters: base"), 18,
                                     "  parameters: standard\n  armature: [0.1, 0.2, 0.3]");
  const ScenarioFile file = parse_scenario_file(with, "arm3.yaml");
  const Scenario& s = file.scenario;
  BOOST_TEST((s.arm.parameters == ArmParameters::kStandard));
  BOOST_TEST(s.arm.armature.size() == 3);
  BOOST_TEST(make_arm(s.arm)->num_params() == 33);  // 10 per link and 3 armatures
  const Scenario back = parse_scenario(scenario_to_yaml(file), "back.yaml");
  BOOST_TEST((back.arm.parameters == ArmParameters::kStandard));
  BOOST_TEST((back.arm.armature == s.arm.armature));
  const auto refused = [&](const std::string& from, const std::string& to, const std::string& needle) {
    std::string bad = with;
    bad.replace(bad.find(from), from.size(), to);
    try {
      validate(parse_scenario(bad, "bad.yaml"));
      BOOST_ERROR("accepted: " << to);
    } catch (const InputError& e) {
      BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos, e.what());
    }
  };
  refused("armature: [0.1, 0.2, 0.3]", "armature: [0.1, 0.2]", "arm.armature");
  refused("armature: [0.1, 0.2, 0.3]", "armature: [0.1, -0.2, 0.3]", "arm.armature[1]");
  refused("parameters: standard", "parameters: minimal", "arm.parameters");
  refused("friction: ignore", "friction: sometimes", "arm.friction");
  refused("friction_smoothing: 0.01", "friction_smoothing: 0", "arm.friction_smoothing");
  const ScenarioFile ff = parse_scenario_file(
      std::string(with).replace(with.find("friction: ignore"), 16, "friction: simulate"), "f.yaml");
  const Scenario& f = ff.scenario;
  BOOST_TEST((parse_scenario(scenario_to_yaml(ff), "back.yaml").arm.friction == ArmFriction::kSimulate));
  BOOST_TEST(make_arm(f.arm)->has_friction());
  BOOST_TEST(!make_arm(s.arm)->has_friction());  // ignore, the default
  BOOST_TEST(broken_assumptions(f)[0].find("simulated, but the plant (1) of the proof has none") != std::string::npos,
             broken_assumptions(f)[0]);
  const auto w = broken_assumptions(s);  // yaw 0.8 / 0.3, shoulder 1.2 / 0.5, elbow: see the URDF
  BOOST_TEST(w.size() >= 2u);
  BOOST_TEST(w[0].find("joint 'yaw' has URDF <dynamics> friction") != std::string::npos, w[0]);
}

// Every gain of the gain table (kGainFields) is read from controller.<key>, written back, refused
// when not positive (naming its field) and searchable by the tuner exactly when the table says
// so: the reader, the writer, validate() and the tuner all follow the one table.
BOOST_AUTO_TEST_CASE(every_gain_of_the_table_is_read_written_checked_and_tunable_as_it_says) {
  for (const GainField& f : kGainFields) {
    const std::string key = f.key;
    BOOST_TEST_CONTEXT("controller." << key) {
      const std::string line = "\n  " + key + ":";
      std::string y = paper_scenario_yaml();
      size_t at = y.find(line), end = at == std::string::npos ? at : y.find('\n', at + 1);
      if (at == std::string::npos) {  // an optional gain the paper scenario does not give
        BOOST_REQUIRE(!f.required);
        const double absent = parse_scenario(y, "test.yaml").controller.gains.*f.member;
        BOOST_TEST(absent == Gains().*f.member);  // the default
        at = end = y.find('\n', y.find("\ncontroller:") + 1);
      }
      y = y.substr(0, at) + line + " 0.123456789" + y.substr(end);
      ScenarioFile file = parse_scenario_file(y, "test.yaml");
      Scenario& s = file.scenario;
      const double read = s.controller.gains.*f.member;
      const double round_trip = parse_scenario(scenario_to_yaml(file), "again").controller.gains.*f.member;
      BOOST_TEST(read == 0.123456789);  // exact: a decimal read and written in its shortest exact text
      BOOST_TEST(round_trip == 0.123456789);
      s.controller.gains.*f.member = 0.0;
      try {
        validate(s);
        BOOST_ERROR("controller." << key << " = 0 accepted");
      } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("controller." + key + " = 0") != std::string::npos, e.what());
      }
      // Through the reader: tuning.parameters.<key> is accepted exactly for the tunable gains.
      std::string tuned = paper_scenario_yaml();
      const size_t list = tuned.find("\n  parameters:\n") + 15, list_end = tuned.find("\n  objective:");
      BOOST_REQUIRE(list_end != std::string::npos);
      tuned = tuned.substr(0, list) + "    " + key + ": {lower: 1.0e-6, upper: 1.0e6}" + tuned.substr(list_end);
      bool accepted = true;
      try {
        parse_scenario_file(tuned, "tuned.yaml");
      } catch (const InputError&) {
        accepted = false;
      }
      BOOST_TEST(accepted == f.tunable);
    }
  }
}

// The core's paper_scenario(), built in code, is the scenario of the shipped paper file: written
// out with the file's other sections, the two give the same text (every double in its shortest exact text).
BOOST_AUTO_TEST_CASE(the_core_paper_scenario_is_the_paper_file) {
  const ScenarioFile file = paper_scenario_file();
  const ScenarioFile built{paper_scenario(), file.tuning, file.identification};
  BOOST_TEST(scenario_to_yaml(built) == scenario_to_yaml(file));
}
