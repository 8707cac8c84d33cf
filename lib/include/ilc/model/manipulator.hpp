// The arm model interface of (1): M(q) q'' + C(q, q') q' + G(q) = tau + d.
// A model is immutable and shared between threads; every method writes into caller-owned
// storage of the right size and allocates nothing, so it can run inside the integrator.
#pragma once

#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

class Manipulator {
 public:
  virtual ~Manipulator() = default;

  virtual std::string name() const = 0;
  virtual int dof() const = 0;         // n
  virtual int num_params() const = 0;  // m, the length of theta in Property 2
  virtual Vec theta() const = 0;       // the true parameter vector (dim m)
  // Names of theta's entries (default: theta1..thetam).
  virtual std::vector<std::string> parameter_names() const;
  // Joint names, base to tip (default: q1..qn); a URDF arm gives its own.
  virtual std::vector<std::string> joint_names() const {
    std::vector<std::string> v;
    for (int j = 1; j <= dof(); ++j) v.push_back("q" + std::to_string(j));
    return v;
  }

  virtual void mass(const Vec& q, Mat& M) const = 0;                          // M(q), n x n
  virtual void mass_dot(const Vec& q, const Vec& dq, Mat& Mdot) const = 0;   // dM/dt along q'
  virtual void coriolis(const Vec& q, const Vec& dq, Mat& C) const = 0;      // Christoffel C
  virtual void gravity(const Vec& q, Vec& G) const = 0;                       // G(q), n
  // Property 2 (2): W(q, q', v, v') theta = M(q) v' + C(q, q') v + G(q); W is n x m.
  virtual void regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                         Mat& W) const = 0;

  // Joint friction the plant feels, tau_f(q'), on the left of (1): M q'' + C q' + G + tau_f =
  // tau + d. It is not in Property 2's W: the adaptive law does not model it, so it acts as an
  // unmodelled, state-dependent disturbance. Default: none.
  virtual bool has_friction() const { return false; }
  virtual void friction(const Vec& dq, Vec& tau_f) const { (void)dq; tau_f.setZero(); }

  // The partial derivatives of y = W(q, q', v, v') theta (n x n each) for any theta (m): the
  // sensitivity equations of the identification plant need them. Models provide them exactly
  // (analytic or automatic differentiation); the default throws InputError naming the model.
  virtual void regressor_partials(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                                  const Vec& theta, Mat& Yq, Mat& Ydq, Mat& Yv, Mat& Ydv) const;

  // M, the Coriolis vector cdq = C(q, q') q', G and W(q, q', v, v') at one state in one call,
  // so a model can share work between them (the integrator's right-hand side needs all four).
  // The default calls the methods above (C through a per-thread matrix, allocated once).
  virtual void dynamics(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv, Mat& M,
                        Vec& cdq, Vec& G, Mat& W) const;
};

}  // namespace ilc
