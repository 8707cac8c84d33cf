// Synthetic identification data: the true arm tracks an excitation under a PD law (the plant's
// ArmOde, CVODES), sampled on a uniform grid; measured q and tau get seeded Gaussian noise.
#pragma once

#include <cstdint>
#include <random>

#include "ilc/identify/excitation.hpp"
#include "ilc/identify/measurement.hpp"
#include "ilc/plant/arm_ode.hpp"
#include "ilc/plant/cvodes_plant.hpp"

namespace ilc::identify {

struct PdLaw {
  Vec kp, kd;  // n each: tau = Kp (q_d - q) + Kd (q_d' - q')
};

struct SyntheticSpec {
  double duration = 0.0;     // s; 0: one period of the excitation
  double sample_step = 2e-3; // s
  PdLaw pd;
  double q_noise = 1e-4;     // rad, standard deviation of the position noise
  double tau_noise = 1e-2;   // N m, of the torque noise
  std::uint64_t seed = 1;    // of the noise
  SolverOptions solver;      // of the simulation (rtol 1e-10 by default here: data, not a test)
  SyntheticSpec() {
    solver.rtol = 1e-10;
    solver.atol = 1e-12;
  }
  void validate(int n) const;  // InputError naming the field (synthetic.<name>)
};

struct SyntheticData {
  Measurement measured;      // noisy q and tau, no velocities
  Measurement truth;         // noiseless q, tau and dq
  Mat ddq;                   // noiseless q'' (samples x n)
  Vec x0;                    // initial state [q, q'] (the excitation's at t = 0)
};

// The PD law tracking e, as the reference ArmOde reads.
ArmOde::Reference tracking(const FourierExcitation& e);

// Simulates arm (with parameters theta) from the excitation's initial state.
SyntheticData simulate_excitation(const Manipulator& arm, const Vec& theta,
                                  const FourierExcitation& e, const SyntheticSpec& s);

// Standard normal numbers from a std::mt19937_64 by Box-Muller on 53-bit uniforms: the same
// numbers with every standard library (std::normal_distribution is not portable).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : gen_(seed) {}
  double operator()();

 private:
  std::mt19937_64 gen_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ilc::identify
