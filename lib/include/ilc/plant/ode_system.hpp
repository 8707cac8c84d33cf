// What the CVODES plant integrates: x' = f(t, x) with optional quadratures q' = fQ(t, x).
// Callbacks keep CVODES's contract: 0 success, > 0 recoverable (CVODES retries with a smaller
// step, e.g. after a non-finite value), < 0 fatal.
//
// Forward sensitivities (issue "ilc identify") extend this interface with a parameter vector p
// that rhs reads and a sensitivity right-hand side; CvodesPlant then calls CVodeSensInit on the
// same solver memory. Nothing else in the plant changes.
#pragma once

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
};

}  // namespace ilc
