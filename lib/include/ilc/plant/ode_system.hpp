// What the CVODES plant integrates: x' = f(t, x) with optional quadratures q' = fQ(t, x).
// Callbacks keep CVODES's contract: 0 success, > 0 recoverable (CVODES retries with a smaller
// step, e.g. after a non-finite value), < 0 fatal.
//
// Forward sensitivities S = dx/dp with respect to a parameter vector p that rhs reads: a system
// with sens_dim() > 0 gives S(t0) and S' = (df/dx) S + df/dp; CvodesPlant::integrate_sens
// integrates them with CVODES's sensitivity module, under error control.
#pragma once

#include <algorithm>

namespace ilc {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int state_dim() const = 0;
  virtual int quad_dim() const { return 0; }
  virtual int rhs(double t, const double* x, double* xdot) = 0;
  virtual int quad_rhs(double /*t*/, const double* /*x*/, double* /*qdot*/) { return 0; }
  // The quadratures at the (t, x) of the last rhs() call: a system that keeps its evaluation
  // (the closed loop) skips recomputing it. For a plant that calls both at every stage (RK4).
  virtual int quad_rhs_at_last_rhs(double t, const double* x, double* qdot) { return quad_rhs(t, x, qdot); }

  // Number of parameters p_j with sensitivities; 0: none.
  virtual int sens_dim() const { return 0; }
  // S(t0), column j = dx0/dp_j, column-major state_dim x sens_dim. Default: x0 does not depend on p.
  virtual void sens_init(double* S0) const { std::fill(S0, S0 + state_dim() * sens_dim(), 0.0); }
  // Sdot_j = (df/dx)(t, x) S_j + (df/dp_j)(t, x) for every j; xdot = f(t, x). Same return contract.
  virtual int sens_rhs(double /*t*/, const double* /*x*/, const double* /*xdot*/,
                       const double* const* /*S*/, double* const* /*Sdot*/) {
    return -1;
  }
};

}  // namespace ilc
