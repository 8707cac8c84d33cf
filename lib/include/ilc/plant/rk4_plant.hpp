/// \file
/// \brief Classical fourth-order Runge-Kutta with a fixed step, the integrator most ILC papers use.
///
/// The comparison plant of bench/peers, so that "adaptive BDF against fixed-step RK4 at equal
/// accuracy" is measured on the same closed loop. The step divides the grid spacing, so every
/// grid point is a step end and is sampled exactly; between sampled points closer than the step
/// (the learned signals' t = 0+ layer nodes) it takes one step each. No error control: accuracy
/// is the user's to check (the benchmark does, against a tight CVODES reference).
#pragma once

#include <vector>

#include "ilc/plant/cvodes_plant.hpp"

namespace ilc {

/// \brief Fixed-step classical RK4 (SolverOptions::Method::kRk4).
class Rk4Plant : public Plant {
 public:
  /// \brief A plant for systems of these sizes.
  /// \param state_dim the length of x
  /// \param quad_dim the number of quadratures
  /// \param options its step (rk4_step, which must divide the grid step) and step limit
  Rk4Plant(int state_dim, int quad_dim, const SolverOptions& options);
  void integrate(OdeSystem& sys, const double* x0, const std::vector<double>& grid,
                 const Sampler& sample, bool quad_every_point = true,
                 const StepSampler* between = nullptr) override;
  SolverStats stats() const override { return stats_; }

 private:
  int nx_, nq_;
  SolverOptions opt_;
  SolverStats stats_;
  std::vector<double> x_, q_, k_[4], kq_[4], tmp_;  // work buffers, sized once
};

}  // namespace ilc
