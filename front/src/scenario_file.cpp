#include "ilc/front/scenario_file.hpp"


#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <streambuf>

#include "field_visitors.hpp"
#include "ilc/identify/spec_fields.hpp"
#include "ilc/sim/scenario_fields.hpp"
#include "ilc/tuner/spec_fields.hpp"
#include "scenario_sections.hpp"
#include "yaml_limits.hpp"

namespace ilc {

namespace {

using yaml_field::Field;
using yaml_field::Reader;
using yaml_field::value_of;
using yaml_field::words;

// references: the schedule, then each set's joint references by their type's table.
void parse_references(const Field& f, ReferenceSchedule& R) {
  Reader::read(f, [&](auto& v) { fields::describe_references(v, R); }, [&](const std::string&, const Field& sets) {
    R.sets.clear();
    for (size_t k = 0; k < sets.seq(); ++k) {
      const Field set = sets.at(k);
      ReferenceSet rs(set.seq());
      for (size_t j = 0; j < set.seq(); ++j) {
        const Field r = set.at(j);
        if (!r.node.IsMap()) r.fail("must be a mapping with a 'type'");
        JointReference& x = rs[j];
        x.kind = value_of(fields::kReferenceKinds, r.at("type").choice(words(fields::kReferenceKinds)));
        if (x.kind == JointReference::Kind::kSinusoid) Reader::read(r, [&](auto& v) { fields::describe_sinusoid(v, x); });
        else Reader::read(r, [&](auto& v) { fields::describe_polynomial(v, x); });
      }
      R.sets.push_back(rs);
    }
  });
}

// disturbance: its lists, which must have one length (the model keeps a record per joint).
void parse_disturbance(const Field& f, DisturbanceModel& D) {
  fields::DisturbanceColumns c;
  Reader::read(f, [&](auto& v) { fields::describe_disturbance(v, c); });
  const Eigen::Index n = c.amplitude.size();
  for (const auto& [name, size] : {std::pair{"function", static_cast<Eigen::Index>(c.use_sin.size())},
                                   {"omega", c.omega.size()}, {"phase", c.phase.size()}})
    if (size != n && !(name == std::string("phase") && !f.has("phase")))
      throw InputError("scenario: disturbance." + std::string(name) + " has " + std::to_string(size) +
                       " entries: must match disturbance.amplitude (" + std::to_string(n) + ")");
  D = fields::model_of(c);
}

// limits: the table; torque_rate absent with a torque given is the default rate.
void parse_limits(const Field& f, ArmLimits& L) {
  Reader::read(f, [&](auto& v) { fields::describe_limits(v, L); });
  if (!f.has("torque_rate") && L.torque.size() > 0)
    L.torque_rate = 2 * M_PI * ArmLimits::kDefaultRateBandwidthHz * L.torque;
}

// tuning.parameters: each named gain's bounds, in the order given.
void parse_tuned_parameters(const Field& ps, std::vector<tuner::TunedParameter>& out) {
  std::set<std::string> tunable;
  for (const GainField& g : kGainFields)
    if (g.tunable) tunable.insert(g.key);
  ps.map_with(tunable);
  if (ps.node.size() == 0) ps.fail("must name at least one of " + tunable_gain_names());
  for (const auto& kv : ps.node) {
    const std::string name = kv.first.as<std::string>();
    const Field p = ps.at(name);
    tuner::TunedParameter t;
    t.name = name;
    Reader::read(p, [&](auto& v) { tuner::fields::describe_tuned_parameter(v, t); });
    if (t.log_scale && !(t.lower > 0))
      p.at("lower").fail_value(p.at("lower").str(), "must be > 0 on a log scale");
    if (!(t.lower <= t.upper))
      p.at("lower").fail_value(p.at("lower").str(), "must be <= upper (" + p.at("upper").str() + ")");
    out.push_back(t);
  }
}

void parse_tuning(const Field& f, tuner::TuningSpec& T) {
  if (f.has("run_seconds"))  // a wall-clock verdict made results depend on the machine's load
    f.at("run_seconds").fail("removed: a candidate now fails only by solver.max_steps or solver.min_step, the "
                             "same on any machine; tuning.max_seconds limits a whole run (resumable)");
  Reader::read(f, [&](auto& v) { tuner::fields::describe_tuning(v, T); },
               [&](const std::string&, const Field& ps) { parse_tuned_parameters(ps, T.parameters); });
}

// An istream over a string without copying it (YAML::Load(std::string) copies into a stringstream).
struct StringViewBuf : std::streambuf {
  explicit StringViewBuf(const std::string& s) {
    char* b = const_cast<char*>(s.data());  // read only: the get area is never written
    setg(b, b, b + s.size());
  }
};

// The text as a YAML tree, its sizes checked first on the event stream (YAML::Load would build
// every node before any check).
YAML::Node load_yaml(const std::string& yaml_text, const std::string& source) {
  if (yaml_text.size() > kMaxScenarioBytes)
    throw InputError(source + ": " + std::to_string(yaml_text.size()) + " bytes: larger than the limit of " +
                     std::to_string(kMaxScenarioBytes) + " bytes for a scenario");
  YAML::Node root;
  try {
    {  // sizes first, on the event stream: YAML::Load would build every node before any check
      StringViewBuf buf(yaml_text);
      std::istream in(&buf);
      check_yaml_limits(in);
    }
    StringViewBuf buf(yaml_text);
    std::istream in(&buf);
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  return root;
}

// arm: its type's table; a URDF chain is loaded here, its file relative to the scenario's folder.
void parse_arm(const Field& arm, const std::string& source, ArmSpec& a) {
  if (!arm.node.IsMap()) arm.fail("must be a mapping with a 'type'");
  a.type = value_of(fields::kArmTypes, arm.at("type").choice(words(fields::kArmTypes)));
  if (a.type == ArmType::kPlanar2Link) {
    Reader::read(arm, [&](auto& v) { fields::describe_planar_2link(v, a); });
    return;
  }
  Reader::read(arm, [&](auto& v) { fields::describe_urdf_arm(v, a); });
  std::filesystem::path file = a.urdf_file;
  // relative to the scenario file's folder when the scenario came from a file (load_scenario_file
  // passes its path as the source); the embedded scenario has no folder: the working directory
  if (file.is_relative() && std::filesystem::is_regular_file(source))
    file = std::filesystem::path(source).parent_path() / file;
  a.urdf_file = std::filesystem::absolute(file).lexically_normal().string();
  try {
    a.chain = std::make_shared<const ChainSpec>(load_urdf_chain(a.urdf_file, a.base_link, a.tip_link));
  } catch (const InputError& e) {
    throw InputError("scenario: arm.file: " + std::string(e.what()));
  }
}

// run: its table; store, draws and disturbance_shapes are lists read here.
void parse_run(const Field& run, Scenario& s) {
  const auto lists = [&](const std::string& key, const Field& f) {
    for (size_t k = 0; k < f.seq(); ++k) {
      const Field x = f.at(k);
      if (key == "store") s.store.push_back(static_cast<int>(x.integer(0, s.iterations - 1)));
      if (key == "draws") s.draws.push_back(x.vec());
      if (key != "disturbance_shapes") continue;
      std::vector<Vec> rows;
      for (size_t j = 0; j < x.seq(); ++j) rows.push_back(x.at(j).vec());
      const Eigen::Index M = rows.empty() ? 0 : rows[0].size();
      Mat w(static_cast<Eigen::Index>(rows.size()), M);
      for (size_t j = 0; j < rows.size(); ++j) {
        if (rows[j].size() != M) x.at(j).fail("every joint needs the same number of knots");
        w.row(static_cast<Eigen::Index>(j)) = rows[j].transpose();
      }
      s.disturbance_shapes.push_back(w);
    }
  };
  s.store.clear();
  Reader::read(run, [&](auto& v) { fields::describe_run(v, s); }, lists);
}

// A URDF arm without limits.torque: its effort limits, when every joint has one (and the rate
// default with them, unless the scenario sets limits.torque_rate, e.g. off).
void default_urdf_limits(const Field& top, Scenario& s) {
  if (s.arm.type != ArmType::kUrdf || s.limits.torque.size() > 0) return;
  const auto& joints = s.arm.chain->joints;
  Vec effort(static_cast<Eigen::Index>(joints.size()));
  for (size_t j = 0; j < joints.size(); ++j) effort[static_cast<Eigen::Index>(j)] = joints[j].effort;
  if (!effort.allFinite() || !(effort.array() > 0).all()) return;
  s.limits.torque = effort;
  const bool rate_given = top.has("limits") && top.at("limits").has("torque_rate");
  if (!rate_given) s.limits.torque_rate = 2 * M_PI * ArmLimits::kDefaultRateBandwidthHz * effort;
}

// Every section by its table, in the file's order.
void parse_sections(const Field& top, const std::string& source, ScenarioFile& file) {
  Scenario& s = file.scenario;
  const auto section = [&](const std::string& key, const Field& f) {
    if (key == "arm") parse_arm(f, source, s.arm);
    if (key == "references") parse_references(f, s.references);
    if (key == "initial_state") Reader::read(f, [&](auto& v) { fields::describe_initial_state(v, s.initial_state); });
    if (key == "disturbance") parse_disturbance(f, s.disturbance);
    if (key == "controller") Reader::read(f, [&](auto& v) { fields::describe_controller(v, s.controller); });
    if (key == "time") Reader::read(f, [&](auto& v) { fields::describe_time(v, s.time); });
    if (key == "solver") Reader::read(f, [&](auto& v) { fields::describe_solver(v, s.solver); });
    if (key == "run") parse_run(f, s);
    if (key == "limits") parse_limits(f, s.limits);
    if (key == "tuning") parse_tuning(f, file.tuning);
    if (key == "identification")
      Reader::read(f, [&](auto& v) { identify::fields::describe_identification(v, file.identification); });
  };
  Reader::read(top, [&](auto& v) { describe_scenario_file(v, file); }, section);
  default_urdf_limits(top, s);
}

}  // namespace

ScenarioFile parse_scenario_file(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = load_yaml(yaml_text, source);
  try {
    ScenarioFile file;
    parse_sections(Field{root, ""}, source, file);
    const Scenario& s = file.scenario;
    validate(s);
    tuner::validate(file.tuning, s);
    identify::validate(file.identification, s);
    return file;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": " + e.what());
  }
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  return parse_scenario_file(yaml_text, source).scenario;
}

ScenarioFile load_scenario_file(const std::string& path) {
  const std::string what = "a scenario file (one at the size bounds of its lists is under 150 MB)";
  check_file_size(path, kMaxScenarioBytes, what);  // before reading: a huge file costs no memory
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the scenario file");
  std::string text;
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)  // not a regular file (a pipe), or one that grew
      throw InputError(path + ": more than " + std::to_string(kMaxScenarioBytes) +
                       " bytes: larger than the limit for " + what);
  }
  return parse_scenario_file(text, path);
}

ScenarioFile paper_scenario_file() { return parse_scenario_file(paper_scenario_yaml(), "embedded paper scenario"); }

}  // namespace ilc
