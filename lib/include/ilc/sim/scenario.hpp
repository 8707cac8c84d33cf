/// \file
/// \brief A scenario holds everything one run needs.
///
/// It is validated once (validate()), after which every other part trusts it. The paper's
/// Section V ships as examples/paper_2link/scenario.yaml and is embedded in the library as the
/// default.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ilc/control/closed_loop.hpp"
#include "ilc/model/planar_2link.hpp"
#include "ilc/model/urdf_chain.hpp"
#include "ilc/plant/cvodes_plant.hpp"
#include "ilc/plant/disturbance.hpp"
#include "ilc/sim/arm_limits.hpp"
#include "ilc/trajectory/reference.hpp"

namespace ilc {

/// \brief The most iterations a scenario may have (run.iterations).
constexpr long kMaxIterations = 100000;
constexpr long kMaxSeed = 9007199254740992L;  ///< 2^53: every seed is exact in YAML, JSON and CSV
/// \brief The most grid intervals T / grid_step.
constexpr long kMaxGridIntervals = 1000000;
/// \brief The most graded nodes below the first grid point (time.layer_levels): 2^-30 of a grid
/// step is already below any time scale of the loop.
constexpr int kMaxLayerLevels = 30;
constexpr double kMaxSignalBytes = 4.0 * (1 << 30);  ///< stored signal tables of one run, bytes

/// \brief The arm's model.
enum class ArmType {
  kPlanar2Link,  ///< the paper's planar 2-link arm
  kUrdf,         ///< a serial chain of a URDF file
  kCustom        ///< the user's own Manipulator
};
/// \brief The adaptive law's theta of a URDF arm.
enum class ArmParameters {
  kBase,     ///< the base parameters (identifiable combinations)
  kStandard  ///< all 10 per link
};
/// \brief The URDF's `<dynamics>` friction in the plant.
enum class ArmFriction {
  kIgnore,   ///< left out, as the paper's plant (1)
  kSimulate  ///< simulated
};
/// \brief The scenario file's word for an arm type.
/// \param t the type
/// \return planar_2link | urdf | custom
std::string to_string(ArmType t);
/// \brief The scenario file's word for a parameter set.
/// \param p the parameter set
/// \return base | standard
std::string to_string(ArmParameters p);
/// \brief The scenario file's word for the friction's treatment.
/// \param f the treatment
/// \return ignore | simulate
std::string to_string(ArmFriction f);

/// \brief The scenario's `arm` section: which arm, and its data.
struct ArmSpec {
  ArmType type = ArmType::kPlanar2Link;  ///< the arm's model
  Planar2LinkParams planar_2link;  ///< type planar_2link: its masses, lengths and gravity
  ///@{
  /// \brief type urdf: the serial chain base_link -> tip_link of a URDF file (absolute, or
  /// relative to the scenario file when read from one), loaded once when the scenario is parsed.
  std::string urdf_file, base_link, tip_link;
  ///@}
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< m/s^2, in the base frame
  ArmParameters parameters = ArmParameters::kBase;  ///< the adaptive law's theta of a URDF arm
  Vec armature;                              ///< reflected rotor inertia per joint; empty: none
  ArmFriction friction = ArmFriction::kIgnore;  ///< the URDF's `<dynamics>` friction in the plant
  double friction_smoothing = 0.01;          ///< rad/s: Coulomb friction as tanh(q' / this)
  std::shared_ptr<const ChainSpec> chain;  ///< type urdf: the chain, loaded from urdf_file
  /// type custom: the user's own model (any Manipulator, such as one wrapping another dynamics
  /// library), which every algorithm uses as it uses the built-in arms. It has no scenario-file
  /// form: a program that writes scenarios refuses it.
  std::shared_ptr<const Manipulator> model;
};

/// \brief The arm spec of a user's own model: s.arm = custom_arm(std::make_shared<MyArm>(...)).
/// \param model the model
/// \return an ArmSpec of type custom
ArmSpec custom_arm(std::shared_ptr<const Manipulator> model);

/// \brief (45): x_j(0) = base_j + spread_j r, r uniform on [0, 1], for q and q'.
struct InitialStateSpec {
  ///@{
  Vec q_base, q_spread, dq_base, dq_spread;  ///< one per joint: base and spread of q(0), of q'(0)
  ///@}
};

/// \brief The scenario's `time` section: the trial and its grid.
struct TimeSpec {
  double T = 4.0;            ///< s, trial length
  double t_h = 0.6;          ///< s, end of the initial-error correction interval
  double grid_step = 0.001;  ///< s, spacing of the stored learned signals and of all records
  /// The learned signals' extra nodes grid_step / 2^j, j = 1..layer_levels, in the t = 0+ layer
  /// (LearnedSignals); records stay on the grid.
  int layer_levels = 12;
  /// \brief The number of grid intervals.
  /// \return N = T / grid_step (validated to be a whole number)
  int num_intervals() const;
};

/// \brief Everything one run needs, one member per section of a scenario file.
struct Scenario {
  std::string name = "scenario";  ///< names the output folders
  ArmSpec arm;  ///< the arm
  ReferenceSchedule references;  ///< the desired trajectories q_d
  InitialStateSpec initial_state;  ///< (45)
  DisturbanceModel disturbance;  ///< the disturbance model and its bound
  SchemeOptions controller;  ///< the gains and the ablation switches
  TimeSpec time;  ///< the trial and its grid
  SolverOptions solver;  ///< the integrator
  int iterations = 21;             ///< k = 0 .. iterations - 1
  std::uint64_t seed = 1;  ///< the seed of every random draw
  std::vector<int> store;          ///< iterations whose full signals are kept; empty: the last two
  /// Explicit random numbers, one row of 3n per iteration (sim/draws.hpp's order), instead of
  /// drawing from the seed: a falsifier's worst case replays exactly. Empty: from the seed.
  std::vector<Vec> draws;
  /// Explicit disturbance shapes, one n x M matrix per iteration: d_j(t) = d_{j,m} w_j(t), w_j
  /// linear between M equally spaced knots on [0, T] with values in [-1, 1], so |d_j| <= d_{j,m}.
  /// They replace the disturbance model (and its draws) in those iterations. Empty: the model.
  std::vector<Mat> disturbance_shapes;
  /// The tuner's constraints; also reported by `ilc simulate`. What `ilc tune` and `ilc identify`
  /// do (a scenario file's tuning and identification sections) is theirs: tuner::TuningSpec,
  /// identify::IdentificationSpec.
  ArmLimits limits;

  /// \brief The arm's number of joints. \return n (0 for an arm whose chain or model is missing)
  int dof() const;
};

/// \brief Throws InputError naming the field, the value and the rule broken.
///
/// It checks last that the arm's M(q) is positive definite at both ends of (45),
/// initial_state.q.base and base + spread (a massless link would otherwise fail only inside the
/// integrator).
/// \param s the scenario
void validate(const Scenario& s);

/// \brief The assumptions Theorem 1's proof makes that a valid scenario may still break.
///
/// A user may break them on purpose, to see what happens: |theta_i| <= thetabar for (24),
/// d_{j,m} <= dbar for (26).
/// \param s the scenario, valid
/// \return one sentence per broken assumption; empty when all hold
std::vector<std::string> broken_assumptions(const Scenario& s);

/// \brief Whether `name` may name a scenario (and so its output folders): letters, digits, '_',
/// '-' and '.', not first. \param name the name \return true when it may
bool valid_scenario_name(const std::string& name);
/// The rule valid_scenario_name() checks, as messages state it.
inline constexpr const char* kScenarioNameRule =
    "must be letters, digits, '_', '-', '.' (not first): it names the output folder";

/// \brief The arm a spec describes.
///
/// Throws InputError for a URDF arm without its chain or a custom arm without its model.
/// \param spec the arm's spec
/// \return the model
std::shared_ptr<const Manipulator> make_arm(const ArmSpec& spec);

/// \brief The iterations whose signals are stored.
/// \param s the scenario
/// \return the scenario's list, or the last two
std::vector<int> stored_iterations(const Scenario& s);

/// \brief The same scenario with rtol and atol ten times tighter and half the grid spacing (and
/// half the rk4 step).
///
/// The convergence check docs/results/convergence.md reports and the verifier uses.
/// \param s the scenario
/// \return the refined scenario
Scenario refined(const Scenario& s);

}  // namespace ilc
