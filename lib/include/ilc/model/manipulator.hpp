/// \file
/// \brief The arm model interface of (1): M(q) q'' + C(q, q') q' + G(q) = tau + d.
///
/// A model is immutable and shared between threads; every method writes into caller-owned
/// storage of the right size and allocates nothing, so it can run inside the integrator.
#pragma once

#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief An arm model: M, C, G of (1) and the regressor W of Property 2, for n joints and m
/// parameters.
///
/// Derive from it for your own arm (examples/custom_arm). A model is immutable and shared between
/// threads: scratch space must be per thread, not a mutable member.
class Manipulator {
 public:
  virtual ~Manipulator() = default;

  /// \brief The model's name, for outputs. \return it
  virtual std::string name() const = 0;
  /// \brief The number of joints. \return n
  virtual int dof() const = 0;
  /// \brief The number of parameters. \return m, the length of theta in Property 2
  virtual int num_params() const = 0;
  /// \brief The true parameters. \return the true parameter vector (dim m)
  virtual Vec theta() const = 0;
  /// \brief Names of theta's entries. \return m names (default: theta1..thetam)
  virtual std::vector<std::string> parameter_names() const;
  /// \brief Joint names, base to tip; a URDF arm gives its own. \return n names (default: q1..qn)
  virtual std::vector<std::string> joint_names() const {
    std::vector<std::string> v;
    for (int j = 1; j <= dof(); ++j) v.push_back("q" + std::to_string(j));
    return v;
  }

  /// \brief The mass matrix.
  /// \param q joint positions, n
  /// \param[out] M M(q), n x n
  virtual void mass(const Vec& q, Mat& M) const = 0;
  /// \brief dM/dt along q'.
  /// \param q joint positions, n
  /// \param dq joint velocities q', n
  /// \param[out] Mdot dM/dt, n x n
  virtual void mass_dot(const Vec& q, const Vec& dq, Mat& Mdot) const = 0;
  /// \brief The Christoffel C, so that Property 1 (Mdot - 2C skew) holds.
  /// \param q joint positions, n
  /// \param dq joint velocities q', n
  /// \param[out] C C(q, q'), n x n
  virtual void coriolis(const Vec& q, const Vec& dq, Mat& C) const = 0;
  /// \brief The gravity torques.
  /// \param q joint positions, n
  /// \param[out] G G(q), n
  virtual void gravity(const Vec& q, Vec& G) const = 0;
  /// \brief Property 2 (2): W(q, q', v, v') theta = M(q) v' + C(q, q') v + G(q).
  /// \param q joint positions, n
  /// \param dq joint velocities q', n
  /// \param v the velocity argument, n
  /// \param dv the acceleration argument v', n
  /// \param[out] W the regressor, n x m
  virtual void regressor(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                         Mat& W) const = 0;

  /// \brief Whether the plant feels joint friction tau_f(q') (friction()). Default: none.
  /// \return true when it does
  virtual bool has_friction() const { return false; }
  /// \brief Joint friction the plant feels, tau_f(q'), on the left of (1).
  ///
  /// M q'' + C q' + G + tau_f = tau + d. It is not in Property 2's W: the adaptive law does not
  /// model it, so it acts as an unmodelled, state-dependent disturbance. Default: none.
  /// \param dq joint velocities q', n
  /// \param[out] tau_f the friction torques, n
  virtual void friction(const Vec& dq, Vec& tau_f) const { (void)dq; tau_f.setZero(); }

  /// \brief The partial derivatives of y = W(q, q', v, v') theta (n x n each) for any theta (m).
  ///
  /// The sensitivity equations of the identification plant need them. Models provide them exactly
  /// (analytic or automatic differentiation); the default throws InputError naming the model.
  /// \param q joint positions, n
  /// \param dq joint velocities q', n
  /// \param v the velocity argument, n
  /// \param dv the acceleration argument v', n
  /// \param theta the parameters, m
  /// \param[out] Yq dy/dq
  /// \param[out] Ydq dy/dq'
  /// \param[out] Yv dy/dv
  /// \param[out] Ydv dy/dv'
  virtual void regressor_partials(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv,
                                  const Vec& theta, Mat& Yq, Mat& Ydq, Mat& Yv, Mat& Ydv) const;

  /// \brief M, the Coriolis vector cdq = C(q, q') q', G and W(q, q', v, v') at one state in one call.
  ///
  /// So a model can share work between them (the integrator's right-hand side needs all four).
  /// The default calls the methods above (C through a per-thread matrix, allocated once).
  /// \param q joint positions, n
  /// \param dq joint velocities q', n
  /// \param v the regressor's velocity argument, n
  /// \param dv its acceleration argument v', n
  /// \param[out] M M(q), n x n
  /// \param[out] cdq C(q, q') q', n
  /// \param[out] G G(q), n
  /// \param[out] W W(q, q', v, v'), n x m
  virtual void dynamics(const Vec& q, const Vec& dq, const Vec& v, const Vec& dv, Mat& M,
                        Vec& cdq, Vec& G, Mat& W) const;
};

}  // namespace ilc
