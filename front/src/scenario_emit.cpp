// scenario_to_yaml: every section by its table, in the file's order (yaml_text.hpp's writer).
#include <sstream>

#include "ilc/front/scenario_file.hpp"
#include "ilc/identify/spec_fields.hpp"
#include "ilc/sim/scenario_fields.hpp"
#include "ilc/tuner/spec_fields.hpp"
#include "scenario_sections.hpp"
#include "yaml_text.hpp"

namespace ilc {
namespace {

using yaml_text::BlockWriter;
using yaml_text::FlowWriter;

// references.sets: a list of sets, each joint's reference on its own line.
void write_sets(BlockWriter& w, const ReferenceSchedule& R) {
  w.raw("sets:");
  for (const ReferenceSet& set : R.sets)
    for (size_t j = 0; j < set.size(); ++j) {
      const JointReference& r = set[j];
      const std::string x = r.kind == JointReference::Kind::kSinusoid
                                ? FlowWriter::write([&](auto& v) { fields::describe_sinusoid(v, r); })
                                : FlowWriter::write([&](auto& v) { fields::describe_polynomial(v, r); });
      w.raw((j == 0 ? "  - - " : "    - ") + x);
    }
}

// run's lists, when given.
void write_run_list(BlockWriter& w, const std::string& key, const Scenario& s) {
  if (key == "store" && !s.store.empty()) {
    std::string line = "store: [";
    for (size_t i = 0; i < s.store.size(); ++i) line += (i ? ", " : "") + std::to_string(s.store[i]);
    w.raw(line + "]");
  }
  if (key == "draws" && !s.draws.empty()) {
    w.raw("draws:");
    for (const Vec& d : s.draws) w.raw("  - " + yaml_text::list(d));
  }
  if (key == "disturbance_shapes" && !s.disturbance_shapes.empty()) {
    w.raw("disturbance_shapes:");
    for (const Mat& m : s.disturbance_shapes)
      for (Eigen::Index j = 0; j < m.rows(); ++j)
        w.raw((j == 0 ? "  - - " : "    - ") + yaml_text::list(Vec(m.row(j).transpose())));
  }
}

void write_tuned_parameters(BlockWriter& w, const tuner::TuningSpec& T) {
  w.raw("parameters:");
  for (const tuner::TunedParameter& p : T.parameters)
    w.raw("  " + p.name + ": " + FlowWriter::write([&](auto& v) { tuner::fields::describe_tuned_parameter(v, p); }));
}

// One top-level section: its key, then its table at indentation 2.
void write_section(const std::string& key, BlockWriter& top, const ScenarioFile& file) {
  const Scenario& s = file.scenario;
  if (key == "limits" && !(s.limits.torque.size() || s.limits.torque_rate.size() || s.limits.torque_rms.size())) return;
  if (key == "tuning" && file.tuning.parameters.empty()) return;
  std::string body;
  const auto block = [&](auto&& describe, BlockWriter::Hook hook = {}) {
    BlockWriter::write(body, 2, top.comments(), describe, std::move(hook));
  };
  if (key == "arm" && s.arm.type == ArmType::kUrdf) block([&](auto& v) { fields::describe_urdf_arm(v, s.arm); });
  if (key == "arm" && s.arm.type == ArmType::kPlanar2Link) block([&](auto& v) { fields::describe_planar_2link(v, s.arm); });
  if (key == "references")
    block([&](auto& v) { fields::describe_references(v, s.references); },
          [&](const std::string&, BlockWriter& w) { write_sets(w, s.references); });
  if (key == "initial_state") block([&](auto& v) { fields::describe_initial_state(v, s.initial_state); });
  if (key == "disturbance") {
    const fields::DisturbanceColumns c = fields::columns_of(s.disturbance);
    block([&](auto& v) { fields::describe_disturbance(v, c); });
  }
  if (key == "controller") block([&](auto& v) { fields::describe_controller(v, s.controller); });
  if (key == "time") block([&](auto& v) { fields::describe_time(v, s.time); });
  if (key == "solver") block([&](auto& v) { fields::describe_solver(v, s.solver); });
  if (key == "run")
    block([&](auto& v) { fields::describe_run(v, s); }, [&](const std::string& k, BlockWriter& w) { write_run_list(w, k, s); });
  if (key == "limits") block([&](auto& v) { fields::describe_limits(v, s.limits); });
  if (key == "tuning")
    block([&](auto& v) { tuner::fields::describe_tuning(v, file.tuning); },
          [&](const std::string&, BlockWriter& w) { write_tuned_parameters(w, file.tuning); });
  if (key == "identification")
    block([&](auto& v) { identify::fields::describe_identification(v, file.identification); });
  top.raw(key + ":");
  for (std::istringstream lines(body); std::getline(lines, body);) top.raw(body);  // at the top's indentation 0
}

std::string write_file(const ScenarioFile& file, const std::string& comment, bool key_comments) {
  const Scenario& s = file.scenario;
  if (s.arm.type == ArmType::kCustom)
    throw InputError("scenario " + s.name + ": its arm is a custom model (" + s.arm.model->name() +
                     "), which a scenario file cannot describe");
  std::string text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) text += "#" + (line.empty() ? "" : " " + line) + "\n";
  if (key_comments && !text.empty()) text += "\n";  // the header apart from the first key's meaning
  BlockWriter::write(text, 0, key_comments, [&](auto& v) { describe_scenario_file(v, file); },
                     [&](const std::string& key, BlockWriter& w) { write_section(key, w, file); });
  return text;
}

}  // namespace

std::string scenario_to_yaml(const ScenarioFile& file, const std::string& comment) {
  return write_file(file, comment, false);
}

std::string scenario_to_commented_yaml(const ScenarioFile& file, const std::string& comment) {
  return write_file(file, comment, true);
}

}  // namespace ilc
