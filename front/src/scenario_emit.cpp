// scenario_to_yaml: every section by its table, in the file's order; every double in 17 digits.
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "field_visitors.hpp"
#include "ilc/front/scenario_file.hpp"
#include "ilc/identify/spec_fields.hpp"
#include "ilc/sim/scenario_fields.hpp"
#include "ilc/tuner/spec_fields.hpp"
#include "scenario_sections.hpp"

namespace ilc {
namespace {

using yaml_field::Writer;

// references: the schedule, then each joint's reference as a one-line mapping.
void emit_references(YAML::Node node, const ReferenceSchedule& R) {
  Writer::write(node, [&](auto& v) { fields::describe_references(v, R); }, [&](const std::string&, YAML::Node& n) {
    for (const ReferenceSet& set : R.sets) {
      YAML::Node js(YAML::NodeType::Sequence);
      for (const JointReference& j : set) {
        YAML::Node x;
        x.SetStyle(YAML::EmitterStyle::Flow);
        if (j.kind == JointReference::Kind::kSinusoid) Writer::write(x, [&](auto& v) { fields::describe_sinusoid(v, j); });
        else Writer::write(x, [&](auto& v) { fields::describe_polynomial(v, j); });
        js.push_back(x);
      }
      n["sets"].push_back(js);
    }
  });
}

// run: the table, and the lists store, draws and disturbance_shapes when given.
void emit_run(YAML::Node node, const Scenario& s) {
  Writer::write(node, [&](auto& v) { fields::describe_run(v, s); }, [&](const std::string& key, YAML::Node& n) {
    if (key == "store" && !s.store.empty()) {
      YAML::Node st(YAML::NodeType::Sequence);
      st.SetStyle(YAML::EmitterStyle::Flow);
      for (int k : s.store) st.push_back(k);
      n["store"] = st;
    }
    if (key == "draws")
      for (const Vec& d : s.draws) n["draws"].push_back(Writer::flow(d));
    if (key == "disturbance_shapes")
      for (const Mat& w : s.disturbance_shapes) {
        YAML::Node it(YAML::NodeType::Sequence);
        for (Eigen::Index j = 0; j < w.rows(); ++j) it.push_back(Writer::flow(w.row(j).transpose()));
        n["disturbance_shapes"].push_back(it);
      }
  });
}

// tuning: the table, and each searched gain's bounds as a one-line mapping.
void emit_tuning(YAML::Node node, const tuner::TuningSpec& T) {
  Writer::write(node, [&](auto& v) { tuner::fields::describe_tuning(v, T); }, [&](const std::string&, YAML::Node& n) {
    for (const tuner::TunedParameter& p : T.parameters) {
      YAML::Node x;
      x.SetStyle(YAML::EmitterStyle::Flow);
      Writer::write(x, [&](auto& v) { tuner::fields::describe_tuned_parameter(v, p); });
      n["parameters"][p.name] = x;
    }
  });
}

void emit_section(const std::string& key, YAML::Node& root, const ScenarioFile& file) {
  const Scenario& s = file.scenario;
  YAML::Node n = root[key];
  if (key == "arm" && s.arm.type == ArmType::kUrdf) Writer::write(n, [&](auto& v) { fields::describe_urdf_arm(v, s.arm); });
  if (key == "arm" && s.arm.type == ArmType::kPlanar2Link)
    Writer::write(n, [&](auto& v) { fields::describe_planar_2link(v, s.arm); });
  if (key == "references") emit_references(n, s.references);
  if (key == "initial_state") Writer::write(n, [&](auto& v) { fields::describe_initial_state(v, s.initial_state); });
  if (key == "disturbance") {
    const fields::DisturbanceColumns c = fields::columns_of(s.disturbance);
    Writer::write(n, [&](auto& v) { fields::describe_disturbance(v, c); });
  }
  if (key == "controller") Writer::write(n, [&](auto& v) { fields::describe_controller(v, s.controller); });
  if (key == "time") Writer::write(n, [&](auto& v) { fields::describe_time(v, s.time); });
  if (key == "solver") Writer::write(n, [&](auto& v) { fields::describe_solver(v, s.solver); });
  if (key == "run") emit_run(n, s);
  if (key == "limits" && (s.limits.torque.size() || s.limits.torque_rate.size() || s.limits.torque_rms.size()))
    Writer::write(n, [&](auto& v) { fields::describe_limits(v, s.limits); });
  if (key == "tuning" && !file.tuning.parameters.empty()) emit_tuning(n, file.tuning);
  if (key == "identification")
    Writer::write(n, [&](auto& v) { identify::fields::describe_identification(v, file.identification); });
}

}  // namespace

std::string scenario_to_yaml(const ScenarioFile& file, const std::string& comment) {
  const Scenario& s = file.scenario;
  if (s.arm.type == ArmType::kCustom)
    throw InputError("scenario " + s.name + ": its arm is a custom model (" + s.arm.model->name() +
                     "), which a scenario file cannot describe");
  YAML::Node root(YAML::NodeType::Map);  // a default Node has no storage that a copy would share
  Writer::write(root, [&](auto& v) { describe_scenario_file(v, file); },
                [&](const std::string& key, YAML::Node& r) { emit_section(key, r, file); });
  YAML::Emitter out;
  out.SetDoublePrecision(17);  // every double reads back to the same value
  out << root;
  std::string text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  return text + out.c_str() + "\n";
}

}  // namespace ilc
