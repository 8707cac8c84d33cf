/// \file
/// \brief What the CVODES plant integrates: x' = f(t, x) with optional quadratures q' = fQ(t, x).
///
/// Callbacks keep CVODES's contract: 0 success, > 0 recoverable (CVODES retries with a smaller
/// step, e.g. after a non-finite value), < 0 fatal.
///
/// Forward sensitivities S = dx/dp with respect to a parameter vector p that rhs reads: a system
/// with sens_dim() > 0 gives S(t0) and S' = (df/dx) S + df/dp; CvodesPlant::integrate_sens
/// integrates them with CVODES's sensitivity module, under error control.
#pragma once

#include <algorithm>

namespace ilc {

/// \brief An ODE x' = f(t, x) with optional quadratures and forward sensitivities.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// \brief The length of x. \return it
  virtual int state_dim() const = 0;
  /// \brief The number of quadratures. \return it; 0: none
  virtual int quad_dim() const { return 0; }
  /// \brief x' = f(t, x).
  /// \param t time, s
  /// \param x the state, state_dim() entries
  /// \param[out] xdot f(t, x), state_dim() entries
  /// \return 0 success, > 0 recoverable, < 0 fatal
  virtual int rhs(double t, const double* x, double* xdot) = 0;
  /// \brief The quadratures' integrands q' = fQ(t, x), at time t and state x, into qdot
  /// (quad_dim() entries). Default: none.
  /// \return 0 success, > 0 recoverable, < 0 fatal
  virtual int quad_rhs(double /*t*/, const double* /*x*/, double* /*qdot*/) { return 0; }
  /// \brief The quadratures at the (t, x) of the last rhs() call.
  ///
  /// A system that keeps its evaluation (the closed loop) skips recomputing it. For a plant that
  /// calls both at every stage (RK4).
  /// \param t time of the last rhs() call, s
  /// \param x its state
  /// \param[out] qdot fQ(t, x), quad_dim() entries
  /// \return 0 success, > 0 recoverable, < 0 fatal
  virtual int quad_rhs_at_last_rhs(double t, const double* x, double* qdot) { return quad_rhs(t, x, qdot); }

  /// \brief Number of parameters p_j with sensitivities. \return it; 0: none
  virtual int sens_dim() const { return 0; }
  /// \brief S(t0). Default: x0 does not depend on p.
  /// \param[out] S0 column j = dx0/dp_j, column-major state_dim x sens_dim
  virtual void sens_init(double* S0) const { std::fill(S0, S0 + state_dim() * sens_dim(), 0.0); }
  /// \brief Sdot_j = (df/dx)(t, x) S_j + (df/dp_j)(t, x) for every j; xdot = f(t, x).
  ///
  /// The arguments, in order: t, x, xdot, the sens_dim() vectors S_j and the sens_dim() vectors
  /// Sdot_j to write, each of state_dim() entries. Default: fails (-1).
  /// \return the same contract as rhs()
  virtual int sens_rhs(double /*t*/, const double* /*x*/, const double* /*xdot*/,
                       const double* const* /*S*/, double* const* /*Sdot*/) {
    return -1;
  }
};

}  // namespace ilc
