#include "ilc/sim/scenario.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ilc/core/text.hpp"
#include "ilc/io/csv.hpp"
#include "ilc/model/serial_chain.hpp"
#include "ilc/sim/field_checks.hpp"
#include "ilc/sim/scenario_fields.hpp"

namespace ilc {
namespace {

using checks::FieldValidator;
using checks::fail;
using checks::length;
using checks::positive;

// The chain make_arm builds: the URDF's, with the scenario's gravity, armature and friction.
ChainSpec arm_chain(const ArmSpec& spec) {
  ChainSpec c = *spec.chain;
  c.gravity = spec.gravity;
  for (Eigen::Index i = 0; i < spec.armature.size() && i < c.dof(); ++i) c.joints[i].armature = spec.armature[i];
  c.armature_parameters = spec.armature.size() > 0;
  c.simulate_friction = spec.friction == ArmFriction::kSimulate;
  c.friction_smoothing = spec.friction_smoothing;
  return c;
}

std::string numbers(const Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    append_number(out, v[i]);
  }
  return out + "]";
}

// The plant (1) solves q'' = M(q)^{-1} (...), so M must be positive definite. A chain whose
// links carry no mass or inertia along some joint's motion (every mass 0, or a massless tip
// link) has a singular M, which CVODES would meet only as "the right-hand side routine failed
// at the first call". Checked at the two ends of (45), base and base + spread. The planar
// 2-link arm passes whenever its masses and lengths are positive (det M = m2 r1^2 r2^2 (m1 + m2
// sin^2 q2) > 0, and validate() requires them), so there the check costs a 2 x 2 solve and no more.
// Criterion: smallest eigenvalue <= 1e-12 x the largest (or the largest <= 0). The CRBA's M
// carries rounding of about n eps |M| (< 4e-15 |M| for n <= 16), and a joint that moves nothing
// gives an eigenvalue at that level or exactly 0; real arms are far above it (the PUMA 560
// without armature is ill-conditioned by about 1e5). Below 1e-12, M^{-1} keeps fewer than four
// significant digits: the accelerations would be rounding noise.
// Cost: the chain's M straight from its spec (chain_mass_matrix), not make_arm, whose
// SerialChain finds the base parameters numerically: measured on the PUMA 560, validate() takes
// 11 us with this check against 6 us without; make_arm alone takes 2.2-3.8 ms.
void check_mass_matrix(const Scenario& s) {
  const int n = s.dof();
  const Vec& base = s.initial_state.q_base;
  const Vec ends[2] = {base, base + s.initial_state.q_spread};
  const char* const fields[2] = {"initial_state.q.base", "initial_state.q.base + spread"};
  std::shared_ptr<const Manipulator> model;
  ChainSpec chain;
  if (s.arm.type == ArmType::kUrdf) chain = arm_chain(s.arm);
  else model = make_arm(s.arm);
  Mat M(n, n);
  for (int e = 0; e < 2; ++e) {
    if (model) model->mass(ends[e], M);
    else chain_mass_matrix(chain, ends[e], M);
    const Eigen::SelfAdjointEigenSolver<Mat> eig(M);
    const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[n - 1];
    if (hi > 0.0 && lo > 1e-12 * hi) continue;
    std::string why = "scenario: " + std::string(fields[e]) + " = " + numbers(ends[e]) +
                      ": the arm's mass matrix M(q) is singular there (smallest eigenvalue ";
    append_number(why, lo);
    why += " <= 1e-12 x the largest, ";
    append_number(why, hi);
    why += ": not positive definite), and the plant (1) needs M^{-1}: ";
    const auto joint = [&](int j) { return model ? model->joint_names()[j] : chain.joints[j].name; };
    // A zero diagonal entry names the joint: M(j, j) is the inertia of all that joint j carries
    // about (or along) its axis.
    std::vector<int> idle;
    for (int j = 0; j < n; ++j)
      if (!(M(j, j) > 1e-12 * hi)) idle.push_back(j);
    if (!idle.empty()) {
      std::string js, ls;
      for (const int j : idle) {
        js += (js.empty() ? "'" : ", '") + joint(j) + "'";
        if (!model) ls += (ls.empty() ? "'" : ", '") + chain.links[j].name + "'";
      }
      const bool one = idle.size() == 1;
      why += (one ? "joint " : "joints ") + js + (one ? " moves" : " move") + " no mass or inertia (" +
             (model ? "" : (one ? "its link " : "their links ") + ls + " and the links beyond are ") +
             "massless, or for a revolute joint all their mass is on its axis); give " + (one ? "it" : "them") +
             " mass and inertia, or arm.armature";
    } else {  // singular without a zero diagonal: the joints of the motion that has no inertia
      const Vec v = eig.eigenvectors().col(0);
      why += "no mass or inertia resists the joint motion (";
      for (int j = 0, first = 1; j < n; ++j)
        if (std::abs(v[j]) > 1e-3) {
          if (!first) why += ", ";
          first = 0;
          append_number(why, std::round(v[j] * 1e3) / 1e3);
          why += " x '" + joint(j) + "'";
        }
      why += "), e.g. a lone point mass in line with two parallel joint axes";
    }
    throw InputError(why);
  }
}

}  // namespace

bool valid_scenario_name(const std::string& name) {
  return !name.empty() && name[0] != '.' &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") ==
             std::string::npos;
}

int TimeSpec::num_intervals() const { return static_cast<int>(std::llround(T / grid_step)); }

namespace {

// A user's model must agree with itself: the algorithms index its lists by dof() and num_params().
void check_custom_model(const Manipulator* m) {
  if (!m) throw InputError("scenario: arm.model: a custom arm needs its Manipulator (custom_arm(model))");
  const std::string who = "scenario: arm.model (" + m->name() + "): ";
  if (m->dof() < 1) throw InputError(who + "has no joints");
  if (m->num_params() < 1) throw InputError(who + "has no parameters (num_params() < 1)");
  const auto sizes = [&](const char* what, long got, long want) {
    if (got != want)
      throw InputError(who + what + " has " + std::to_string(got) + " entries, must have " + std::to_string(want));
  };
  sizes("theta()", m->theta().size(), m->num_params());
  sizes("parameter_names()", static_cast<long>(m->parameter_names().size()), m->num_params());
  sizes("joint_names()", static_cast<long>(m->joint_names().size()), m->dof());
}

}  // namespace

int Scenario::dof() const {
  if (arm.type == ArmType::kPlanar2Link) return 2;
  if (arm.type == ArmType::kCustom) return arm.model ? arm.model->dof() : 0;
  return arm.type == ArmType::kUrdf && arm.chain ? arm.chain->dof() : 0;
}

std::string to_string(ArmType t) {
  return t == ArmType::kPlanar2Link ? "planar_2link" : t == ArmType::kUrdf ? "urdf" : "custom";
}
std::string to_string(ArmParameters p) { return p == ArmParameters::kBase ? "base" : "standard"; }
std::string to_string(ArmFriction f) { return f == ArmFriction::kIgnore ? "ignore" : "simulate"; }

ArmSpec custom_arm(std::shared_ptr<const Manipulator> model) {
  ArmSpec a;
  a.type = ArmType::kCustom;
  a.model = std::move(model);
  return a;
}

namespace {

// arm: the fields of its type; a custom model is checked for consistent sizes.
void validate_arm(const Scenario& s) {
  if (s.arm.type == ArmType::kUrdf) {
    if (!s.arm.chain) throw InputError("scenario: arm.file: the URDF chain was not loaded");
    // The absolute path goes into the JSON outputs (the scenario echo), which hold only UTF-8: a
    // relative arm.file in a working directory with a Latin-1 name would fail after the run.
    if (const std::size_t at = invalid_utf8_offset(s.arm.urdf_file); at != std::string::npos)
    {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(s.arm.urdf_file[at]));
      throw InputError("scenario: arm.file: its absolute path " + s.arm.urdf_file.substr(0, at) +
                       "... is not valid UTF-8 (byte " + byte + " at offset " + std::to_string(at) +
                       "): the outputs hold only UTF-8; rename the folder, or run from another one");
    }
    fields::describe_urdf_arm(FieldValidator("arm.", s.arm.chain->dof()), s.arm);
  } else if (s.arm.type == ArmType::kPlanar2Link) {
    fields::describe_planar_2link(FieldValidator("arm.", 2), s.arm);
  } else if (s.arm.type == ArmType::kCustom) {
    check_custom_model(s.arm.model.get());
  } else {
    throw InputError("scenario: arm.type: not one of planar_2link, urdf, custom");
  }
}

// references: the sets the schedule needs, one reference per joint, finite numbers.
void validate_references(const Scenario& s, int n) {
  const auto& R = s.references;
  const size_t need = R.kind == ReferenceSchedule::Kind::kSame ? 1 : 2;
  if (R.kind != ReferenceSchedule::Kind::kCycle && R.sets.size() != need)
    throw InputError("scenario: references.sets has " + std::to_string(R.sets.size()) +
                     " sets: schedule '" +
                     (R.kind == ReferenceSchedule::Kind::kSame ? "same" : "alternating") +
                     "' needs exactly " + std::to_string(need));
  if (R.sets.empty()) throw InputError("scenario: references.sets is empty: needs at least one set");
  for (size_t k = 0; k < R.sets.size(); ++k) {
    const std::string f = "references.sets[" + std::to_string(k) + "]";
    length(f, static_cast<Eigen::Index>(R.sets[k].size()), n);
    for (size_t j = 0; j < R.sets[k].size(); ++j) {
      const auto& r = R.sets[k][j];
      const FieldValidator check(f + "[" + std::to_string(j) + "].", n);
      if (r.kind == JointReference::Kind::kSinusoid) fields::describe_sinusoid(check, r);
      else fields::describe_polynomial(check, r);
    }
  }
}

// disturbance: the table's rules, then each bound at least its amplitude.
void validate_disturbance(const Scenario& s, int n) {
  const auto& D = s.disturbance;
  const fields::DisturbanceColumns columns = fields::columns_of(D);
  fields::describe_disturbance(FieldValidator("disturbance.", n), columns);
  for (int j = 0; j < n; ++j) {
    const std::string js = "[" + std::to_string(j) + "]";
    if (D.bound[j] < std::abs(D.joints[static_cast<size_t>(j)].amplitude))
      fail("disturbance.bound" + js, D.bound[j],
           "must be >= |disturbance.amplitude" + js + "|, the largest |d_j| the model produces");
  }
}

// time: the table's rules, t_h < T and a grid that divides T; returns the number of grid intervals.
double validate_time(const TimeSpec& t) {
  fields::describe_time(FieldValidator("time.", 0), t);
  if (!(t.t_h < t.T)) fail("time.t_h", t.t_h, "must be < time.T");
  if (t.grid_step > t.t_h) fail("time.grid_step", t.grid_step, "must be <= time.t_h");
  const double N = t.T / t.grid_step;
  if (std::abs(N - std::round(N)) > 1e-9 * N)
    fail("time.grid_step", t.grid_step, "must divide time.T into a whole number of intervals");
  if (N > kMaxGridIntervals)
    fail("time.grid_step", t.grid_step,
         "gives more than " + std::to_string(kMaxGridIntervals) + " grid intervals over time.T");
  return N;
}

// solver: the table's rules, the step floor below the grid and (rk4) a step that divides the grid.
void validate_solver(const SolverOptions& o, const TimeSpec& t) {
  fields::describe_solver(FieldValidator("solver.", 0), o);
  if (o.method == SolverOptions::Method::kRk4) {
    positive("solver.rk4_step", o.rk4_step);
    const double m = t.grid_step / o.rk4_step;
    if (std::abs(m - std::round(m)) > 1e-9 * m || std::round(m) < 1)
      fail("solver.rk4_step", o.rk4_step, "must divide time.grid_step into a whole number of steps");
  }
  if (!(o.min_step < t.grid_step)) fail("solver.min_step", o.min_step, "must be < time.grid_step");
  if (o.max_step > 0 && !(o.min_step <= o.max_step)) fail("solver.min_step", o.min_step, "must be <= solver.max_step");
}

// run: the table's rules, stored iterations (and their memory), explicit draws and disturbance shapes.
void validate_run(const Scenario& s, int n, double N) {
  fields::describe_run(FieldValidator("run.", n), s);
  for (int k : s.store)
    if (k < 0 || k >= s.iterations)
      fail("run.store", k, "must name iterations in 0.." + std::to_string(s.iterations - 1));
  {
    std::vector<int> sorted = s.store;
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice != sorted.end()) fail("run.store", *twice, "is given twice: each stored iteration once");
  }
  if (!s.draws.empty()) {
    if (static_cast<int>(s.draws.size()) < s.iterations)
      fail("run.draws", static_cast<double>(s.draws.size()),
           "rows: must give at least one row per iteration (" + std::to_string(s.iterations) + ")");
    for (size_t k = 0; k < s.draws.size(); ++k) {
      const std::string f = "run.draws[" + std::to_string(k) + "]";
      length(f, s.draws[k].size(), 3 * n, "3 per joint: disturbance scales, then q(0), q'(0) per joint");
      for (Eigen::Index i = 0; i < s.draws[k].size(); ++i)
        if (!(s.draws[k][i] >= 0.0 && s.draws[k][i] <= 1.0))
          fail(f + "[" + std::to_string(i) + "]", s.draws[k][i], "must be in [0, 1], the range of (45)");
    }
  }
  if (!s.disturbance_shapes.empty()) {
    if (static_cast<int>(s.disturbance_shapes.size()) < s.iterations)
      fail("run.disturbance_shapes", static_cast<double>(s.disturbance_shapes.size()),
           "rows: must give one per iteration (" + std::to_string(s.iterations) + ")");
    for (size_t k = 0; k < s.disturbance_shapes.size(); ++k) {
      const Mat& w = s.disturbance_shapes[k];
      const std::string f = "run.disturbance_shapes[" + std::to_string(k) + "]";
      length(f, w.rows(), n);
      if (w.cols() < 2 || w.cols() != s.disturbance_shapes[0].cols())
        fail(f, static_cast<double>(w.cols()), "knots: need at least 2, the same in every iteration");
      for (Eigen::Index j = 0; j < w.rows(); ++j)
        for (Eigen::Index i = 0; i < w.cols(); ++i)
          if (!(std::abs(w(j, i)) <= 1.0))
            fail(f + "[" + std::to_string(j) + "][" + std::to_string(i) + "]", w(j, i),
                 "must be in [-1, 1]: the shape is scaled by the bound d_{j,m}");
    }
  }
  // Stored signals: about (14 n + m + 1) doubles per grid point and stored iteration, per scheme.
  const double bytes = 2.0 * static_cast<double>(stored_iterations(s).size()) * (N + 1) *
                       (14.0 * n + 4) * sizeof(double);
  if (bytes > kMaxSignalBytes)
    fail("run.store", static_cast<double>(stored_iterations(s).size()),
         "stored iterations at this grid would need more than 4 GiB");
}

}  // namespace

void validate(const Scenario& s) {
  validate_arm(s);
  const int n = s.dof();
  validate_references(s, n);
  fields::describe_initial_state(FieldValidator("initial_state.", n), s.initial_state);
  validate_disturbance(s, n);
  fields::describe_controller(FieldValidator("controller.", n), s.controller);
  const double N = validate_time(s.time);
  validate_solver(s.solver, s.time);
  validate_run(s, n, N);
  fields::describe_limits(FieldValidator("limits.", n), s.limits);
  if (!valid_scenario_name(s.name))
    throw InputError("scenario: name = '" + s.name + "': " + kScenarioNameRule);
  check_mass_matrix(s);
}

std::vector<std::string> broken_assumptions(const Scenario& s) {
  std::vector<std::string> out;
  const Gains& g = s.controller.gains;
  if (s.arm.type == ArmType::kCustom && s.arm.model && s.arm.model->has_friction())
    out.push_back("the arm model " + s.arm.model->name() + " has friction: the plant (1) of the proof has none "
                  "and the adaptive law does not model it");
  if (s.arm.chain)  // (1) has no friction: say what happens to the URDF's rather than stay silent
    for (const JointSpec& j : s.arm.chain->joints)
      if (j.damping != 0.0 || j.friction != 0.0) {
        std::string v;
        append_number(v, j.damping);
        v += ", friction ";
        append_number(v, j.friction);
        out.push_back("joint '" + j.name + "' has URDF <dynamics> friction (damping " + v +
                      (s.arm.friction == ArmFriction::kSimulate
                           ? "): simulated, but the plant (1) of the proof has none and the adaptive law does "
                             "not model it"
                           : "): not simulated, as in the plant (1) (arm.friction: simulate includes it)"));
      }
  const auto arm = make_arm(s.arm);
  const Vec theta = arm->theta();
  const std::vector<std::string> names = arm->parameter_names();
  for (Eigen::Index i = 0; i < theta.size(); ++i)
    if (std::abs(theta[i]) > g.thetabar) {
      std::string v;
      append_number(v, theta[i]);
      out.push_back("|theta_" + std::to_string(i + 1) + "| (" + names[static_cast<size_t>(i)] + ") = " + v +
                    " exceeds controller.thetabar: the projection step (24) of the proof fails");
    }
  for (Eigen::Index j = 0; j < s.disturbance.bound.size(); ++j)
    if (s.disturbance.bound[j] > g.dbar) {
      std::string v;
      append_number(v, s.disturbance.bound[j]);
      out.push_back("disturbance.bound[" + std::to_string(j) + "] = " + v +
                    " exceeds controller.dbar: the projection step (26) of the proof fails");
    }
  return out;
}

std::shared_ptr<const Manipulator> make_arm(const ArmSpec& spec) {
  if (spec.type == ArmType::kPlanar2Link) return std::make_shared<Planar2Link>(spec.planar_2link);
  if (spec.type == ArmType::kUrdf && spec.chain) {
    return std::make_shared<SerialChain>(arm_chain(spec), "urdf:" + spec.tip_link,
                                         spec.parameters == ArmParameters::kStandard
                                             ? SerialChain::Parameters::kStandard
                                             : SerialChain::Parameters::kBase);
  }
  if (spec.type == ArmType::kCustom && spec.model) return spec.model;
  throw InputError("scenario: arm.type = " + to_string(spec.type) +
                   ": must be planar_2link, urdf (with its chain loaded) or custom (with its model)");
}

std::vector<int> stored_iterations(const Scenario& s) {
  if (!s.store.empty()) return s.store;
  std::vector<int> v;
  for (int k = std::max(0, s.iterations - 2); k < s.iterations; ++k) v.push_back(k);
  return v;
}

Scenario refined(const Scenario& s) {
  Scenario r = s;
  r.solver.rtol /= 10;
  r.solver.atol /= 10;
  r.time.grid_step /= 2;
  r.solver.rk4_step /= 2;  // rk4 has no tolerance: its refinement is the step
  return r;
}

}  // namespace ilc
