/// \file
/// \brief Excitation trajectories for identification: a finite Fourier series per joint.
///
/// Swevers et al., the usual choice in robot identification, periodic with period 2 pi / omega,
/// so that measurements can be averaged over periods and q, q', q'' are known in closed form.
///
///     q_j(t) = q0_j + sum_{l=1..L} a_jl / (omega l) sin(omega l t) - b_jl / (omega l) cos(omega l t)
#pragma once

#include <cstdint>
#include <string>

#include "ilc/core/types.hpp"
#include "ilc/model/manipulator.hpp"

namespace ilc::identify {

/// \brief The Fourier series above, one per joint.
struct FourierExcitation {
  double omega = 0.0;  ///< rad/s, the base frequency
  Vec q0;              ///< n, the offset
  ///@{
  Mat a, b;            ///< n x L, velocity amplitudes of the sine and cosine terms (rad/s)
  ///@}
  /// \brief The number of joints. \return n
  int dof() const { return static_cast<int>(q0.size()); }
  /// \brief The number of harmonics. \return L
  int harmonics() const { return static_cast<int>(a.cols()); }
  /// \brief The period. \return 2 pi / omega, s
  double period() const;
  /// \brief q, q', q'' at t (n entries each).
  /// \param t time, s
  /// \param[out] q q(t)
  /// \param[out] dq q'(t)
  /// \param[out] ddq q''(t)
  void at(double t, double* q, double* dq, double* ddq) const;
};

/// \brief What the excitation design is asked for: the harmonics, the period, the limits.
struct ExcitationSpec {
  int harmonics = 5;      ///< L
  double period = 10.0;   ///< s
  ///@{
  Vec q_min, q_max;       ///< n, joint position limits (rad)
  ///@}
  Vec dq_max;             ///< n, joint speed limits (rad/s)
  int samples = 200;      ///< points per period at which the regressor and the limits are evaluated
  int max_evaluations = 3000;  ///< of the search
  std::uint64_t seed = 1; ///< of the random start
  /// \brief InputError naming the field (`excitation.<name>`).
  void validate() const;
};

/// \brief A designed excitation and how the search went.
struct ExcitationDesign {
  FourierExcitation excitation;   ///< the design
  double condition_number = 0.0;  ///< of the stacked regressor over one period
  double start_condition_number = 0.0;  ///< of the seeded random start
  int evaluations = 0;            ///< of the search
  std::string stop_reason;        ///< why the search stopped
};

/// \brief Stacked regressor [W(q(t_i), q'(t_i), q'(t_i), q''(t_i))]_i over `samples` points of
/// one period.
/// \param arm the model
/// \param e the excitation
/// \param samples the number of points
/// \return (samples n) x m
Mat stacked_regressor(const Manipulator& arm, const FourierExcitation& e, int samples);

/// \brief The coefficients (a, b, q0) minimising the condition number of the stacked regressor
/// within the position and speed limits.
///
/// The limits are met on the evaluation points by construction; NLopt LN_SBPLX from a seeded
/// random start.
/// \param arm the model
/// \param spec the harmonics, period, limits and search budget
/// \return the design
ExcitationDesign design_excitation(const Manipulator& arm, const ExcitationSpec& spec);

}  // namespace ilc::identify
