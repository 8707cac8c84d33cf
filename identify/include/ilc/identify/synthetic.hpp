/// \file
/// \brief Synthetic identification data: the true arm tracks an excitation under a PD law.
///
/// The plant's ArmOde, CVODES, sampled on a uniform grid; measured q and tau get seeded Gaussian
/// noise.
#pragma once

#include <cstdint>
#include <random>

#include "ilc/identify/excitation.hpp"
#include "ilc/identify/measurement.hpp"
#include "ilc/plant/arm_ode.hpp"
#include "ilc/plant/cvodes_plant.hpp"

namespace ilc::identify {

/// \brief A PD tracking law.
struct PdLaw {
  ///@{
  Vec kp, kd;  ///< n each: tau = Kp (q_d - q) + Kd (q_d' - q')
  ///@}
};

/// \brief How the synthetic experiment is made: its length, sampling, law and noise.
struct SyntheticSpec {
  double duration = 0.0;     ///< s; 0: one period of the excitation
  double sample_step = 2e-3; ///< s
  PdLaw pd;                  ///< the tracking law
  double q_noise = 1e-4;     ///< rad, standard deviation of the position noise
  double tau_noise = 1e-2;   ///< N m, of the torque noise
  std::uint64_t seed = 1;    ///< of the noise
  SolverOptions solver;      ///< of the simulation (rtol 1e-10 by default here: data, not a test)
  /// \brief The defaults, with the solver at rtol 1e-10, atol 1e-12.
  SyntheticSpec() {
    solver.rtol = 1e-10;
    solver.atol = 1e-12;
  }
  /// \brief InputError naming the field (`synthetic.<name>`). \param n the arm's joints
  void validate(int n) const;
};

/// \brief A synthetic experiment: what is measured and the truth behind it.
struct SyntheticData {
  Measurement measured;      ///< noisy q and tau, no velocities
  Measurement truth;         ///< noiseless q, tau and dq
  Mat ddq;                   ///< noiseless q'' (samples x n)
  Vec x0;                    ///< initial state [q, q'] (the excitation's at t = 0)
};

/// \brief The PD law tracking e, as the reference ArmOde reads.
/// \param e the excitation
/// \return its q_d and q_d'
ArmOde::Reference tracking(const FourierExcitation& e);

/// \brief Simulates arm (with parameters theta) from the excitation's initial state.
/// \param arm the model
/// \param theta its parameters
/// \param e the excitation tracked
/// \param s the experiment's settings
/// \return the measured and the true records
SyntheticData simulate_excitation(const Manipulator& arm, const Vec& theta,
                                  const FourierExcitation& e, const SyntheticSpec& s);

/// \brief Standard normal numbers from a std::mt19937_64 by Box-Muller on 53-bit uniforms.
///
/// The same numbers with every standard library (std::normal_distribution is not portable).
class Gaussian {
 public:
  /// \brief A generator. \param seed the std::mt19937_64's seed
  explicit Gaussian(std::uint64_t seed) : gen_(seed) {}
  /// \brief The next number. \return a standard normal number
  double operator()();

 private:
  std::mt19937_64 gen_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ilc::identify
