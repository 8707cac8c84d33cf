/// \file
/// \brief The core's sections of a scenario file, one field table each (the vocabulary and the
/// visitors' members are in ilc/core/fields.hpp).
///
/// Every function below names every key of its section; the reader, the writer, validate() and
/// the key reference all visit these, so a new key is one line here. The order of the lines is
/// the order in which files are written. Each describe function takes its section as T& with T
/// the section's type, const or not.
#pragma once

#include <vector>

#include "ilc/core/fields.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc::fields {

/// \brief The arm's type words; a custom arm (ArmType::kCustom) has no file form.
inline constexpr Choice<ArmType> kArmTypes[] = {{"planar_2link", ArmType::kPlanar2Link}, {"urdf", ArmType::kUrdf}};

/// \brief `arm`, type planar_2link: the paper's point masses at the link ends.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam A ArmSpec, const or not
/// \param v the visitor
/// \param a the section
template <class V, class A>
void describe_planar_2link(V&& v, A& a) {
  auto& p = a.planar_2link;
  v.choice("type", a.type, kArmTypes, Need::kRequired, "planar_2link: theta = [(m1+m2) r1^2, m2 r2^2, m2 r1 r2]");
  v.number("m1", p.m1, Need::kRequired, Rule::kPositive, "kg, mass of link 1 (at its tip)");
  v.number("m2", p.m2, Need::kRequired, Rule::kPositive, "kg, mass of link 2 (at its tip)");
  v.number("r1", p.r1, Need::kRequired, Rule::kPositive, "m, length of link 1");
  v.number("r2", p.r2, Need::kRequired, Rule::kPositive, "m, length of link 2");
  v.number("g", p.g, Need::kRequired, Rule::kNonNegative, "m/s^2, gravity, along -y of the plane");
}

/// \brief The words of arm.parameters.
inline constexpr Choice<ArmParameters> kArmParameters[] = {{"base", ArmParameters::kBase},
                                                           {"standard", ArmParameters::kStandard}};
/// \brief The words of arm.friction.
inline constexpr Choice<ArmFriction> kArmFriction[] = {{"ignore", ArmFriction::kIgnore},
                                                       {"simulate", ArmFriction::kSimulate}};

/// \brief `arm`, type urdf: the serial chain base_link -> tip_link of a URDF file.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam A ArmSpec, const or not
/// \param v the visitor
/// \param a the section
template <class V, class A>
void describe_urdf_arm(V&& v, A& a) {
  v.choice("type", a.type, kArmTypes, Need::kRequired, "urdf: the chain's inertias and joints from the file");
  v.text("file", a.urdf_file, Need::kRequired,
         "the URDF file, absolute or relative to the scenario file's folder");
  v.text("base_link", a.base_link, Need::kRequired, "the link the chain starts from (fixed to the world)");
  v.text("tip_link", a.tip_link, Need::kRequired, "the link the chain ends at; every movable joint between is a joint");
  v.vector("gravity", a.gravity, Size::kThree, Rule::kFinite, Need::kOptional, "m/s^2, in the base frame (x, y, z)");
  v.choice("parameters", a.parameters, kArmParameters, Need::kOptional,
           "the adaptive law's theta: the base parameters (identifiable combinations) or all 10 per link");
  v.vector("armature", a.armature, Size::kPerJoint, Rule::kNonNegative, Need::kOptional,
           "kg m^2, reflected rotor inertia per joint; absent: none");
  v.choice("friction", a.friction, kArmFriction, Need::kOptional,
           "the URDF's <dynamics> damping and friction: left out of the plant, as the paper's (1), or simulated");
  v.number("friction_smoothing", a.friction_smoothing, Need::kOptional, Rule::kPositive,
           "rad/s: simulated Coulomb friction is F tanh(q' / this)");
}

/// \brief The words of a sinusoid's function: cos or sin (JointReference::use_sin and the
/// disturbance's use_sin).
inline constexpr Choice<bool> kWave[] = {{"cos", false}, {"sin", true}};
/// \brief The words of a joint reference's type.
inline constexpr Choice<JointReference::Kind> kReferenceKinds[] = {{"sinusoid", JointReference::Kind::kSinusoid},
                                                                  {"polynomial", JointReference::Kind::kPolynomial}};

/// \brief references.sets[k][j], type sinusoid.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam R JointReference, const or not
/// \param v the visitor
/// \param r the section
template <class V, class R>
void describe_sinusoid(V&& v, R& r) {
  v.choice("type", r.kind, kReferenceKinds, Need::kRequired, "sinusoid");
  v.number("offset", r.offset, Need::kOptional, Rule::kFinite, "rad, q_d = offset + amplitude f(omega t + phase)");
  v.number("amplitude", r.amplitude, Need::kRequired, Rule::kFinite, "rad");
  v.number("omega", r.omega, Need::kRequired, Rule::kFinite, "rad/s");
  v.number("phase", r.phase, Need::kOptional, Rule::kFinite, "rad");
  v.choice("function", r.use_sin, kWave, Need::kOptional, "f");
}

/// \brief references.sets[k][j], type polynomial.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam R JointReference, const or not
/// \param v the visitor
/// \param r the section
template <class V, class R>
void describe_polynomial(V&& v, R& r) {
  v.choice("type", r.kind, kReferenceKinds, Need::kRequired, "polynomial");
  v.vector("coefficients", r.coefficients, Size::kAny, Rule::kFinite, Need::kRequired,
           "c_0, c_1, ...: q_d = sum c_i t^i (rad, t in s)");
}

/// \brief The words of references.schedule.
inline constexpr Choice<ReferenceSchedule::Kind> kSchedules[] = {
    {"same", ReferenceSchedule::Kind::kSame},
    {"alternating", ReferenceSchedule::Kind::kAlternating},
    {"cycle", ReferenceSchedule::Kind::kCycle}};

/// \brief `references`: the schedule and the sets (each joint reference by describe_sinusoid() or
/// describe_polynomial()).
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam R ReferenceSchedule, const or not
/// \param v the visitor
/// \param r the section
template <class V, class R>
void describe_references(V&& v, R& r) {
  v.choice("schedule", r.kind, kSchedules, Need::kRequired,
           "which set iteration k tracks: the one set; set 0 at even k and set 1 at odd k; set k mod the count");
  v.structured("sets", Need::kRequired, "list of sets, each a list of one joint reference per joint",
               "the desired trajectories q_d; each joint's reference is a mapping with a type, sinusoid or "
               "polynomial; same needs 1 set, alternating 2, cycle any");
}

/// \brief `initial_state`: (45)'s bases and spreads of q(0) and q'(0).
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam I InitialStateSpec, const or not
/// \param v the visitor
/// \param s the section
template <class V, class I>
void describe_initial_state(V&& v, I& s) {
  const char* base = "rad (q) or rad/s (dq), one per joint: (45)'s x_j(0) = base_j + spread_j r, r uniform on [0, 1]";
  const char* spread = "one per joint; 0 gives the same initial state in every iteration";
  v.section("q", Need::kRequired, "the initial joint angles", [&](auto& w) {
    w.vector("base", s.q_base, Size::kPerJoint, Rule::kFinite, Need::kRequired, base);
    w.vector("spread", s.q_spread, Size::kPerJoint, Rule::kNonNegative, Need::kRequired, spread);
  });
  v.section("dq", Need::kRequired, "the initial joint velocities", [&](auto& w) {
    w.vector("base", s.dq_base, Size::kPerJoint, Rule::kFinite, Need::kRequired, base);
    w.vector("spread", s.dq_spread, Size::kPerJoint, Rule::kNonNegative, Need::kRequired, spread);
  });
}

/// \brief The disturbance section as the file has it, a list per key (DisturbanceModel keeps a
/// record per joint).
struct DisturbanceColumns {
  ///@{
  Vec amplitude, omega, phase, bound;  ///< per joint, the keys of the same names
  ///@}
  std::vector<bool> use_sin;  ///< per joint, the key `function`: sin (true) or cos
};
/// \brief The columns of a disturbance model.
/// \param d the model
/// \return its lists, one per key
DisturbanceColumns columns_of(const DisturbanceModel& d);
/// \brief The model of columns whose lists have one length (phase may be empty: zeros).
/// \param c the columns
/// \return the model
DisturbanceModel model_of(const DisturbanceColumns& c);

/// \brief `disturbance`: d_j(t) per joint and its bound d_{j,m}.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam C DisturbanceColumns, const or not
/// \param v the visitor
/// \param c the section
template <class V, class C>
void describe_disturbance(V&& v, C& c) {
  v.vector("amplitude", c.amplitude, Size::kPerJoint, Rule::kFinite, Need::kRequired,
           "N m: d_j(t) = r_j(k) amplitude_j f_j(omega_j t + phase_j), r_j(k) uniform on [0, 1] per iteration");
  v.choice_list("function", c.use_sin, kWave, Size::kPerJoint, Need::kRequired, "f_j");
  v.vector("omega", c.omega, Size::kPerJoint, Rule::kFinite, Need::kRequired, "rad/s");
  v.vector("phase", c.phase, Size::kPerJoint, Rule::kFinite, Need::kOptional, "rad; absent: 0 for every joint");
  v.vector("bound", c.bound, Size::kPerJoint, Rule::kFinite, Need::kRequired,
           "N m, d_{j,m} of (20)-(21); must be >= |amplitude_j|");
}

/// \brief The words of controller.theta_in_control.
inline constexpr Choice<bool> kThetaInControl[] = {{"saturated", true}, {"unsaturated", false}};
/// \brief The words of controller.rectify_regressor.
inline constexpr Choice<bool> kRectifyRegressor[] = {{"as-printed", true}, {"sliding", false}};
/// \brief The words of controller.desired_error.
inline constexpr Choice<bool> kDesiredError[] = {{"from-initial-error", true}, {"zero", false}};
/// \brief The words on and off (controller.projection).
inline constexpr Choice<bool> kOnOff[] = {{"on", true}, {"off", false}};

/// \brief `controller`: the gains (a row of kGainFields each) and the ablation switches.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam S SchemeOptions, const or not
/// \param v the visitor
/// \param c the section
template <class V, class S>
void describe_controller(V&& v, S& c) {
  for (const GainField& f : kGainFields)
    v.number(f.key, c.gains.*f.member, f.required ? Need::kRequired : Need::kOptional, Rule::kPositive, f.meaning);
  v.choice("theta_in_control", c.saturated_theta_in_control, kThetaInControl, Need::kOptional,
           "(17) prints W thetahat_k; saturated uses sat(thetahat_k), which the proof needs");
  v.choice("rectify_regressor", c.rectify_regressor_as_printed, kRectifyRegressor, Need::kOptional,
           "initial-rectifying scheme: W as (53) prints it, or on the sliding analogue of (11)");
  v.choice("desired_error", c.desired_error_from_initial_error, kDesiredError, Need::kOptional,
           "ablation: the paper's q~*(t) from the initial error, or q~* = 0 (breaks characteristic (a))");
  v.choice("projection", c.project_stored_estimates, kOnOff, Need::kOptional,
           "ablation: off stores thetahat_k and d*_k without the projection of (18)-(19)");
}

/// \brief `time`: the trial length, the correction interval and the grid.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam T TimeSpec, const or not
/// \param v the visitor
/// \param t the section
template <class V, class T>
void describe_time(V&& v, T& t) {
  v.number("T", t.T, Need::kRequired, Rule::kPositive, "s, the trial length");
  v.number("t_h", t.t_h, Need::kRequired, Rule::kPositive,
           "s, end of the initial-error correction interval [0, t_h]; must be < T");
  v.number("grid_step", t.grid_step, Need::kRequired, Rule::kPositive,
           "s, spacing of the learned signals and of every record; must be <= t_h and divide T "
           "(at most 1000000 intervals)");
  v.integer("layer_levels", t.layer_levels, 0, kMaxLayerLevels, Need::kOptional,
            "extra nodes grid_step / 2^j, j = 1..this, of the learned signals in the t = 0+ layer");
}

/// \brief The words of solver.method.
inline constexpr Choice<SolverOptions::Method> kMethods[] = {{"bdf", SolverOptions::Method::kBdf},
                                                             {"rk4", SolverOptions::Method::kRk4}};

/// \brief `solver`: the integrator and its tolerances and budgets.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam O SolverOptions, const or not
/// \param v the visitor
/// \param o the section
template <class V, class O>
void describe_solver(V&& v, O& o) {
  v.choice("method", o.method, kMethods, Need::kOptional,
           "bdf: CVODES, adaptive (the toolkit's plant); rk4: fixed-step Runge-Kutta, for comparisons only");
  v.number("rk4_step", o.rk4_step, Need::kOptional, Rule::kNonNegative,
           "s, rk4's step; with rk4 it must be > 0 and divide grid_step");
  v.number("rtol", o.rtol, Need::kOptional, Rule::kOpenUnit, "relative tolerance (states and quadratures)");
  v.number("atol", o.atol, Need::kOptional, Rule::kPositive, "absolute tolerance, every component");
  v.number("max_step", o.max_step, Need::kOptional, Rule::kNonNegative, "s; 0: no limit");
  v.number("min_step", o.min_step, Need::kOptional, Rule::kNonNegative,
           "s, the step-size floor: a shorter step fails the run (the same on any machine); 0: none; "
           "must be < grid_step and <= max_step (when > 0)");
  v.integer("max_steps", o.max_steps, 1, 1000000000L, Need::kOptional,
            "solver steps per iteration; more fails the run (with min_step, what decides a failure on any machine)");
  v.integer("max_order", o.max_order, 1, 5, Need::kOptional, "BDF order limit");
}

/// \brief `run`: the iterations, the seed, what is stored, explicit draws and disturbance shapes.
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam S Scenario (the section's fields are the scenario's own), const or not
/// \param v the visitor
/// \param s the section
template <class V, class S>
void describe_run(V&& v, S& s) {
  v.integer("iterations", s.iterations, 1, kMaxIterations, Need::kRequired, "k = 0 .. iterations - 1");
  v.integer("seed", s.seed, 0, kMaxSeed, Need::kRequired,
            "the seed of every random draw (initial states (45), disturbance scales)");
  v.structured("store", Need::kOptional, "list of iterations",
               "iterations whose full signals are kept (signals_<k>.csv, plots); absent: the last two");
  v.structured("draws", Need::kOptional, "list of rows of 3 n numbers in [0, 1]",
               "explicit random numbers, one row per iteration (disturbance scales, then q(0), q'(0) per "
               "joint), instead of drawing from the seed: a falsifier's worst case replays exactly");
  v.structured("disturbance_shapes", Need::kOptional, "list of n x M knot lists in [-1, 1]",
               "explicit disturbance shapes, one per iteration: d_j(t) = d_{j,m} w_j(t), w_j linear between M "
               "equally spaced knots on [0, T]; they replace the disturbance model in those iterations");
}

/// \brief `limits`: what the arm can do (ArmLimits).
/// \tparam V a visitor of ilc/core/fields.hpp's vocabulary
/// \tparam L ArmLimits, const or not
/// \param v the visitor
/// \param l the section
template <class V, class L>
void describe_limits(V&& v, L& l) {
  v.vector("torque", l.torque, Size::kPerJoint, Rule::kPositive, Need::kOptional,
           "N m, peak |tau_j| on [0, T]; absent: a URDF arm's effort limits, when every joint has one");
  v.vector("torque_rate", l.torque_rate, Size::kPerJoint, Rule::kPositive, Need::kOptionalOff,
           "N m/s, max |tau_j(t_i+1) - tau_j(t_i)| / grid_step; absent: 2 pi 50 Hz x torque (a 50 Hz torque "
           "bandwidth), off: none");
  v.vector("torque_rms", l.torque_rms, Size::kPerJoint, Rule::kPositive, Need::kOptional,
           "N m, RMS of tau_j over an iteration (motor heating)");
}

}  // namespace ilc::fields
