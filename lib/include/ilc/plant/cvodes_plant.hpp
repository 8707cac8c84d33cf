/// \file
/// \brief The plant integrator: SUNDIALS CVODES, BDF with Newton iterations and a dense direct
/// linear solver.
///
/// Difference-quotient Jacobian: an analytic one was measured not to pay on this loop, about 200
/// Jacobians per iteration. Every SUNDIALS handle is owned here (RAII); every return code is
/// checked and turned into a SolverError naming the call, the flag and the time.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "ilc/core/types.hpp"
#include "ilc/plant/ode_system.hpp"

namespace ilc {

/// \brief How the plant integrates: the method, tolerances and step limits.
struct SolverOptions {
  /// \brief The integrator.
  enum class Method {
    kBdf,  ///< CVODES, adaptive (the toolkit's plant)
    kRk4   ///< classical fixed-step Runge-Kutta, the integrator most papers use; only for
           ///< comparisons (bench/peers), it has no error control
  } method = Method::kBdf;  ///< the integrator
  double rk4_step = 0.0;   ///< s, kRk4's step; must divide the grid step
  double rtol = 1e-7;      ///< relative tolerance (states and quadratures)
  double atol = 1e-9;      ///< absolute tolerance, every component
  double max_step = 0.0;   ///< 0: no limit
  /// The step-size floor, s: a step that would have to be shorter fails (SolverError). With
  /// max_steps, what decides that a run failed, independently of the machine. 0: none.
  double min_step = 0.0;
  long max_steps = 200000; ///< per integrate() call; more is a SolverError
  int max_order = 5;       ///< BDF order limit, 1..5
};

/// \brief The integrator's counters over one integrate() call (CVODES's names).
struct SolverStats {
  ///@{
  /// \brief steps, right-hand-side evaluations, those for the difference-quotient Jacobian,
  /// error-test failures
  long steps = 0, rhs_evals = 0, rhs_evals_jac = 0, err_test_fails = 0;
  ///@}
  ///@{
  /// \brief Newton iterations, their convergence failures, Jacobian evaluations
  long nonlin_iters = 0, nonlin_conv_fails = 0, jac_evals = 0;
  ///@}
};

/// \brief What a plant does: integrate a system over a grid, sampling it at every grid point.
///
/// integrate() polls ilc::interrupted() after every step and throws ilc::Interrupted.
class Plant {
 public:
  /// sample(i, t_i, x(t_i), q(t_i)) is called once for every grid point, in order.
  using Sampler = std::function<void(int, double, const double*, const double*)>;
  /// between(t, x(t)) is called at the end of every internal step shorter than the grid interval
  /// it ends in, when t is not a grid point: where the solution moves faster than the grid
  /// resolves (such as the t = 0+ layer), so that a peak between grid points is seen.
  using StepSampler = std::function<void(double, const double*)>;
  virtual ~Plant() = default;
  /// \brief Integrates sys from x0 at grid.front() to grid.back(). Throws SolverError on any
  /// failure.
  /// \param sys the system
  /// \param x0 its state at grid.front()
  /// \param grid the times to sample at, increasing
  /// \param sample called at every grid point; the quadratures start at 0
  /// \param quad_every_point pass the quadratures to sample() at every grid point; false: only at
  ///        the last one (nullptr before)
  /// \param between called between grid points (StepSampler); nullptr: not
  virtual void integrate(OdeSystem& sys, const double* x0, const std::vector<double>& grid,
                         const Sampler& sample, bool quad_every_point = true,
                         const StepSampler* between = nullptr) = 0;
  /// \brief The counters. \return those of the last integrate()
  virtual SolverStats stats() const = 0;
};

/// \brief The plant options.method asks for.
/// \param state_dim the length of the systems' state
/// \param quad_dim their number of quadratures
/// \param options the method and its settings
/// \return a CvodesPlant or an Rk4Plant
std::unique_ptr<Plant> make_plant(int state_dim, int quad_dim, const SolverOptions& options);

/// \brief SUNDIALS CVODES (SolverOptions::Method::kBdf), with forward sensitivities.
///
/// x and q passed to the sampler come from CVODES's dense output between steps, so sampling
/// does not shorten the steps.
class CvodesPlant : public Plant {
 public:
  /// \brief A plant for systems of these sizes.
  /// \param state_dim the length of x
  /// \param quad_dim the number of quadratures
  /// \param options tolerances and step limits
  /// \param sens_dim > 0 prepares integrate_sens (quadratures and sensitivities are not combined)
  CvodesPlant(int state_dim, int quad_dim, const SolverOptions& options, int sens_dim = 0);
  ~CvodesPlant() override;
  /// \brief Moves the solver's handles.
  CvodesPlant(CvodesPlant&&) noexcept;
  /// \brief Moves the solver's handles. \return *this
  CvodesPlant& operator=(CvodesPlant&&) noexcept;
  CvodesPlant(const CvodesPlant&) = delete;
  CvodesPlant& operator=(const CvodesPlant&) = delete;

  /// \copydoc Plant::integrate
  ///
  /// Dense output of the quadratures costs as much as of the state: hence quad_every_point.
  void integrate(OdeSystem& sys, const double* x0, const std::vector<double>& grid,
                 const Sampler& sample, bool quad_every_point = true,
                 const StepSampler* between = nullptr) override;

  /// sample(i, t_i, x(t_i), S(t_i)) with S column-major, state_dim x sens_dim.
  using SensSampler = std::function<void(int, double, const double*, const double*)>;
  /// \brief Integrates the state and its forward sensitivities.
  ///
  /// Staggered corrector, the sensitivities under the same error control as the state.
  /// \param sys the system, sys.sens_dim() > 0 (fixed at construction)
  /// \param x0 its state at grid.front(); S(t0) from sys.sens_init()
  /// \param grid the times to sample at, increasing
  /// \param pbar CVODES's estimate of each parameter's size, which scales its sensitivity's
  ///        error control: |p_j| or 1
  /// \param sample called at every grid point
  void integrate_sens(OdeSystem& sys, const double* x0, const std::vector<double>& grid,
                      const std::vector<double>& pbar, const SensSampler& sample);
  SolverStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ilc
