// Excitation trajectories for identification: a finite Fourier series per joint (Swevers et al.,
// the usual choice in robot identification), periodic with period 2 pi / omega, so that
// measurements can be averaged over periods and q, q', q'' are known in closed form.
//   q_j(t) = q0_j + sum_{l=1..L} a_jl / (omega l) sin(omega l t) - b_jl / (omega l) cos(omega l t)
#pragma once

#include <cstdint>
#include <string>

#include "ilc/core/types.hpp"
#include "ilc/model/manipulator.hpp"

namespace ilc::identify {

struct FourierExcitation {
  double omega = 0.0;  // rad/s, the base frequency
  Vec q0;              // n, the offset
  Mat a, b;            // n x L, velocity amplitudes of the sine and cosine terms (rad/s)
  int dof() const { return static_cast<int>(q0.size()); }
  int harmonics() const { return static_cast<int>(a.cols()); }
  double period() const;
  // q, q', q'' at t (n entries each).
  void at(double t, double* q, double* dq, double* ddq) const;
};

struct ExcitationSpec {
  int harmonics = 5;
  double period = 10.0;   // s
  Vec q_min, q_max;       // n, joint position limits (rad)
  Vec dq_max;             // n, joint speed limits (rad/s)
  int samples = 200;      // points per period at which the regressor and the limits are evaluated
  int max_evaluations = 3000;
  std::uint64_t seed = 1; // of the random start
  void validate() const;  // InputError naming the field (excitation.<name>)
};

struct ExcitationDesign {
  FourierExcitation excitation;
  double condition_number = 0.0;  // of the stacked regressor over one period
  double start_condition_number = 0.0;  // of the seeded random start
  int evaluations = 0;
  std::string stop_reason;
};

// Stacked regressor [W(q(t_i), q'(t_i), q'(t_i), q''(t_i))]_i over `samples` points of one period.
Mat stacked_regressor(const Manipulator& arm, const FourierExcitation& e, int samples);

// The coefficients (a, b, q0) minimising the condition number of the stacked regressor within
// the position and speed limits (met on the evaluation points by construction), by NLopt
// LN_SBPLX from a seeded random start.
ExcitationDesign design_excitation(const Manipulator& arm, const ExcitationSpec& spec);

}  // namespace ilc::identify
