#include "init.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "ilc/front/starting_scenario.hpp"
#include "ilc/io/atomic_file.hpp"
#include "ilc/sim/runner.hpp"
#include "steps.hpp"

namespace ilc::app {
namespace {

namespace fs = std::filesystem;

// A scenario name from a file name: the characters a name may hold, others as '_'.
std::string name_from(const std::string& urdf) {
  std::string n = fs::path(urdf).stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  if (n.empty() || n[0] == '.') n = "arm" + n;
  return n;
}

// --name as validate() takes a scenario's name, named as the option.
void check_name(const std::string& name) {
  if (!valid_scenario_name(name)) throw InputError("--name '" + name + "': " + kScenarioNameRule);
}

// Three significant digits: what a console line needs of a torque or a limit.
std::string numbers(const Vec& v, const char* unit) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    char x[32];
    std::snprintf(x, sizeof x, "%s%.3g", i ? ", " : "", v[i]);
    s += x;
  }
  return s + "] " + unit;
}

// The URDF's efforts, the default torque limits, or what stands in for missing ones.
std::string effort_text(const Scenario& s) {
  if (s.limits.torque.size() == 0) return "(not given for every joint: no torque limits)";
  return numbers(s.limits.torque, "N m");
}

std::string header(const InitOptions& o, const ScenarioFile& f) {
  const Scenario& s = f.scenario;
  std::string joints;
  for (const JointSpec& j : s.arm.chain->joints) joints += (joints.empty() ? "" : ", ") + j.name;
  return "A starting scenario for " + fs::path(o.urdf).filename().string() + ", written by `ilc init`: the chain\n" +
         o.base + " -> " + o.tip + ", " + std::to_string(s.dof()) + " joints (" + joints + ").\n"
         "Each value was chosen from the arm (the choices: docs/guide/new-arm.md); each key's meaning is\n"
         "above it, and docs/guide/scenario-keys.md lists every key. Edit the references to your task,\n"
         "the disturbance to what your arm meets, and the limits to your actuators: without a limits\n"
         "section the torque limits are the URDF's efforts " + effort_text(s) + ",\n"
         "with a rate limit of 2 pi 50 Hz x those (limits: {torque: [...], torque_rate: [...]} sets them).\n"
         "Then:\n"
         "  ilc simulate THIS.yaml        the paper's gains on this arm\n"
         "  ilc tune THIS.yaml            gains for it (the tuning section below)\n"
         "  ilc verify TUNED.yaml         Theorem 1's claims at the tuned gains";
}

// The peaks of the check run against the limits, with what to make of a broken one.
void report_limits(const Scenario& s, const RunResult& r) {
  Vec peak = r.records[0].peak_abs_tau, rate = r.records[0].max_tau_rate;
  for (const IterationRecord& k : r.records) {
    peak = peak.cwiseMax(k.peak_abs_tau);
    rate = rate.cwiseMax(k.max_tau_rate);
  }
  std::cerr << "  peak |tau|: " << numbers(peak, "N m");
  if (s.limits.torque.size() == 0) {
    std::cerr << "; no torque limits (the URDF does not give an effort for every joint): add limits.torque for ilc tune\n";
    return;
  }
  std::cerr << "; limits.torque (the URDF's efforts unless given): " << numbers(s.limits.torque, "N m") << "\n";
  if ((peak.array() > s.limits.torque.array()).any())
    std::cerr << "  the paper's gains exceed a torque limit on this arm: ilc tune searches gains that keep to it\n";
  if (s.limits.torque_rate.size() == 0) return;
  std::cerr << "  max torque rate: " << numbers(rate, "N m/s") << "; limits.torque_rate: "
            << numbers(s.limits.torque_rate, "N m/s") << "\n";
  if ((rate.array() > s.limits.torque_rate.array()).any())
    std::cerr << "  the paper's gains exceed a torque-rate limit: tau_k(0) = 0 in every iteration, so once the law has "
                 "learned the gravity torque the first grid step jumps to it; ilc tune scores the start as infeasible and "
                 "searches gains that keep to the limit (docs/guide/new-arm.md, What to edit)\n";
}

// The check: the error-tracking scheme's iterations at the paper's gains, and what they cost.
int check_run(const ScenarioFile& f) {
  const Scenario& s = f.scenario;
  RunOptions options;
  options.quadratures = false;
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  try {
    r = run_scheme(s, Scheme::kErrorTracking, scenario_draws(s), options);
  } catch (const SolverError& e) {
    std::cerr << "ilc init: the scenario is written, but its run failed: " << e.what()
              << "\n  (docs/guide/new-arm.md, When a run fails)\n";
    return 1;
  }
  const double run = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const tuner::TuningSpec& T = f.tuning;
  const int rounds = (T.draws + cores - 1) / cores;  // a candidate's draws run side by side
  const double tune = run * ((T.max_evals + 1) * rounds + (T.holdout_draws + cores - 1) / cores + rounds);
  for (const std::string& w : broken_assumptions(s)) std::cerr << "ilc init: warning: " << w << "\n";
  char line[400];
  std::snprintf(line, sizeof line,
                "ilc init: checked: the error-tracking scheme's %d iterations at the paper's mu, gamma1, gamma2, alpha, phi "
                "ran in %.1f s here, "
                "J_0 = %.3g -> J_%d = %.3g;\n  the tuning budget takes at least %.0f min on %d cores (stiff candidates take "
                "more solver steps: two tuning runs tried took 3-4 times this)\n",
                s.iterations, run, r.records.front().J, s.iterations - 1, r.records.back().J, tune / 60, cores);
  std::cerr << line;
  report_limits(s, r);
  return 0;
}

}  // namespace

int init(const InitOptions& o) {
  const Ending end{"init", 3};
  const Ending bad_out{"init", 2};  // an --out that cannot be written is bad input
  ScenarioFile f;
  std::string text;
  if (auto code = attempt(end, [&] {
        if (!o.out.empty() && fs::exists(fs::symlink_status(o.out)))
          throw InputError("--out " + o.out + ": exists; ilc init never writes over a file (remove it, or name another)");
        if (!o.name.empty()) check_name(o.name);
        const std::string name = o.name.empty() ? name_from(o.urdf) : o.name;
        const std::string urdf = fs::absolute(o.urdf).lexically_normal().string();
        // Read back from its own text, which is what the user gets: limits then default to the URDF's.
        f = parse_scenario_file(scenario_to_yaml(starting_scenario(urdf, o.base, o.tip, name)), "the starting scenario");
        ScenarioFile written = f;
        // Relative to the scenario's folder, lexically, as the reader joins them (fs::relative
        // would resolve symbolic links, which the reader does not).
        if (!o.out.empty())
          written.scenario.arm.urdf_file =
              fs::path(urdf).lexically_relative(fs::absolute(o.out).parent_path().lexically_normal()).string();
        written.scenario.limits = {};  // absent: the URDF's efforts, as the header says
        text = scenario_to_commented_yaml(written, header(o, f));
      }))
    return *code;
  if (o.out.empty()) {
    std::cout << text << std::flush;
  } else if (auto code = attempt(bad_out, [&] {
               fs::create_directories(fs::absolute(o.out).parent_path());
               write_new_file_atomic(o.out, text);
               f = load_scenario_file(o.out);  // the check runs what the file says
             })) {
    return *code;
  }
  std::optional<int> checked;
  if (auto code = attempt(end, [&] { checked = check_run(f); })) return *code;
  return *checked;
}

}  // namespace ilc::app
