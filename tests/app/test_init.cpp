// `ilc init`: the starting scenario it writes for a URDF arm reads back, keeps to the arm's limits,
// is the same on every run, and never replaces a file; bad input writes nothing.
#define BOOST_TEST_MODULE init
#include "cli_harness.hpp"

#include "ilc/model/urdf_chain.hpp"

using namespace cli;
using namespace ilc;

namespace {

// A copy of the 3-joint example arm in dir/urdf/arm.urdf, and the init command for it.
std::string init_command(const TempDir& d, const std::string& tip = "tool") {
  fs::create_directories(d / "urdf");
  fs::copy_file(std::string(ILC_SOURCE_DIR) + "/examples/urdf/arm_3dof.urdf", d / "urdf/arm.urdf",
                fs::copy_options::overwrite_existing);
  return "init " + (d / "urdf/arm.urdf") + " --base base_link --tip " + tip;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_starting_scenario_reads_back_and_keeps_to_the_arm) {
  TempDir d;
  const Result r = run(init_command(d) + " --out " + (d / "scenarios/my_arm.yaml"));
  BOOST_TEST_MESSAGE(r.output);
  BOOST_REQUIRE_EQUAL(r.code, 0);
  BOOST_TEST(contains(r.output, "ilc init: checked: the error-tracking scheme's 21 iterations"));
  const std::string text = read(d / "scenarios/my_arm.yaml");
  BOOST_TEST(contains(text, "file: ../urdf/arm.urdf"));  // relative to the scenario's folder
  BOOST_TEST(contains(text, "  # s, the trial length\n  T: 4\n"));  // each key's meaning above it
  const ScenarioFile f = load_scenario_file(d / "scenarios/my_arm.yaml");
  const Scenario& s = f.scenario;
  BOOST_TEST(s.name == "arm");
  const ChainSpec& chain = *s.arm.chain;
  BOOST_REQUIRE_EQUAL(chain.dof(), 3);
  // limits absent in the file: the URDF's efforts
  BOOST_TEST(s.limits.torque.size() == 3);
  for (int j = 0; j < 3; ++j) BOOST_TEST(s.limits.torque[j] == chain.joints[static_cast<size_t>(j)].effort);
  // every reference inside the joint's range, at most half its velocity limit
  for (const ReferenceSet& set : s.references.sets)
    for (int j = 0; j < 3; ++j) {
      const JointReference& r = set[static_cast<size_t>(j)];
      const JointSpec& js = chain.joints[static_cast<size_t>(j)];
      if (std::isfinite(js.lower)) {
        BOOST_TEST(r.offset - r.amplitude > js.lower);
        BOOST_TEST(r.offset + r.amplitude < js.upper);
      }
      // (1 + 1e-12): the product of two rounded decimals, not the bound init computed with
      if (std::isfinite(js.velocity)) BOOST_TEST(r.amplitude * r.omega <= 0.5 * js.velocity * (1 + 1e-12));
    }
  // q(0) within its spread of q_d(0) = offset + amplitude (cosines)
  for (int j = 0; j < 3; ++j) {
    const JointReference& r = s.references.sets[0][static_cast<size_t>(j)];
    BOOST_TEST(std::abs(s.initial_state.q_base[j] + s.initial_state.q_spread[j] / 2 - (r.offset + r.amplitude)) < 1e-12);
  }
  const Vec theta = make_arm(s.arm)->theta();
  BOOST_TEST(s.controller.gains.thetabar >= 2 * theta.cwiseAbs().maxCoeff());
  BOOST_TEST(s.controller.gains.dbar >= 2 * s.disturbance.bound.maxCoeff());
  BOOST_TEST(f.tuning.parameters.size() == 5u);
  BOOST_TEST(f.tuning.max_evals == 200);
  BOOST_TEST(broken_assumptions(s).size() == 3u);  // the three joints' URDF friction, named
}

BOOST_AUTO_TEST_CASE(stdout_holds_the_same_scenario_every_time) {
  TempDir d;
  const std::string cmd = binary() + " " + init_command(d) + " --name my_arm 2>/dev/null > ";
  BOOST_REQUIRE_EQUAL(std::system((cmd + (d / "a.yaml")).c_str()), 0);
  BOOST_REQUIRE_EQUAL(std::system((cmd + (d / "b.yaml")).c_str()), 0);
  const std::string a = read(d / "a.yaml");
  BOOST_TEST(a == read(d / "b.yaml"));  // nothing of the machine or the clock in it
  const ScenarioFile f = parse_scenario_file(a, "stdout");
  BOOST_TEST(f.scenario.name == "my_arm");
  BOOST_TEST(f.scenario.arm.urdf_file == (d / "urdf/arm.urdf"));  // absolute: stdout has no folder
}

BOOST_AUTO_TEST_CASE(an_existing_file_is_never_replaced) {
  TempDir d;
  const std::string mine = d.file("mine.yaml", "my own scenario\n");
  const Result r = run(init_command(d) + " --out " + mine);
  BOOST_TEST(r.code == 2);
  BOOST_TEST(contains(r.output, "--out " + mine + ": exists"));
  BOOST_TEST(read(mine) == "my own scenario\n");
}

BOOST_AUTO_TEST_CASE(a_chain_that_is_not_in_the_urdf_writes_nothing) {
  TempDir d;
  const Result r = run(init_command(d, "nope") + " --out " + (d / "x.yaml"));
  BOOST_TEST(r.code == 2);
  BOOST_TEST(contains(r.output, "tip link 'nope' is not a <link>"));
  BOOST_TEST(!fs::exists(d / "x.yaml"));
}

// The URDF path is written relative to the scenario's folder as the reader joins them: lexically,
// so that a folder reached through a symbolic link still finds the file; the check run reads the
// written file itself.
BOOST_AUTO_TEST_CASE(a_scenario_in_a_linked_folder_finds_its_urdf) {
  TempDir d;
  const std::string cmd = init_command(d);
  fs::create_directories(d / "real/project");
  fs::create_symlink(d / "real/project", d / "project");  // project -> real/project
  const Result r = run(cmd + " --out " + (d / "project/arm.yaml"));
  BOOST_TEST_MESSAGE(r.output);
  BOOST_REQUIRE_EQUAL(r.code, 0);
  BOOST_TEST(contains(read(d / "project/arm.yaml"), "file: ../urdf/arm.urdf"));
  BOOST_TEST(load_scenario_file(d / "project/arm.yaml").scenario.arm.chain->dof() == 3);
}

BOOST_AUTO_TEST_CASE(a_bad_name_is_refused_as_the_option) {
  TempDir d;
  const Result r = run(init_command(d) + " --name 'my arm' --out " + (d / "x.yaml"));
  BOOST_TEST(r.code == 2);
  BOOST_TEST(contains(r.output, "ilc init: --name 'my arm': must be letters"));
  BOOST_TEST(!fs::exists(d / "x.yaml"));
}
