/// \file
/// \brief One iteration of one scheme in closed loop with the arm: the ODE CVODES integrates.
///
/// State x = (q, q') of length 2n; the learned thetahat_k(t), d*_k(t) are algebraic functions of
/// the state at t (laws (18), (19) are pointwise in time), not ODE states.
/// Its quadratures, for the Lyapunov functional (21) and an integral error, are ClosedLoop::Quad.
#pragma once

#include <Eigen/Cholesky>
#include <memory>
#include <string>

#include "ilc/control/adaptive_law.hpp"
#include "ilc/control/learned_signals.hpp"
#include "ilc/model/manipulator.hpp"
#include "ilc/plant/disturbance.hpp"
#include "ilc/plant/ode_system.hpp"
#include "ilc/trajectory/desired_error.hpp"
#include "ilc/trajectory/rectified_reference.hpp"
#include "ilc/trajectory/reference.hpp"

namespace ilc {

/// \brief The two schemes of the paper.
enum class Scheme {
  kErrorTracking,     ///< the error-tracking scheme (7)-(19): tracks q_d + q~* from the initial error
  kInitialRectifying  ///< the initial-rectifying scheme (49)-(55) it is compared with
};
/// \brief The scheme's name.
/// \param s the scheme
/// \return "error-tracking" or "initial-rectifying"
std::string to_string(Scheme s);

/// \brief How a scheme is run: its gains, and where the code may read the printed paper otherwise.
struct SchemeOptions {
  Gains gains;  ///< the laws' gains
  /// (17) prints W thetahat_k; true uses the saturated theta_k that the proof needs.
  bool saturated_theta_in_control = true;
  /// (53) prints W(q, q', q_r', q_r'') ("as-printed"); "sliding" (false) uses
  /// v = q_r' - alpha (q - q_r), v' = q_r'' - alpha (q' - q_r'), the analogue of (11) that the
  /// Lyapunov argument needs.
  bool rectify_regressor_as_printed = false;
  /// Ablation, to stress the scheme (and to prove the verifier can fail); defaults to the paper's
  /// design. false: q~* = 0 from t = 0, so characteristic (a) fails and V_k(0) != 0 (Remark 2).
  bool desired_error_from_initial_error = true;
  /// Ablation; defaults to the paper's design. false: (18)-(19) without the projection of the
  /// previous estimate: the stored signals are thetahat_k and d*_k themselves, not sat(.) of them;
  /// the control still uses sat(.).
  bool project_stored_estimates = true;
};

/// \brief What iteration k is given: its reference, initial state and disturbance draws.
struct IterationInputs {
  int k = 0;                                ///< the iteration
  const ReferenceSet* reference = nullptr;  ///< its reference set
  ///@{
  Vec q0, dq0;     ///< x_k(0), from (45)
  ///@}
  Vec dist_scale;  ///< r_j(k) of the disturbance
  /// An explicit shape (n x M knots on [0, T], values in [-1, 1], times d_{j,m}) instead of the
  /// disturbance model; null: the model.
  const Mat* dist_shape = nullptr;
  double T = 0.0;  ///< trial length, for the knots of dist_shape
};

/// \brief Every signal of the closed loop at one (t, x); what the rhs uses and what records keep.
struct ClosedLoopPoint {
  double t = 0.0;  ///< time, s
  ///@{
  Vec q, dq, ddq;            ///< state and the plant's acceleration
  ///@}
  ///@{
  Vec qd, dqd, ddqd;         ///< reference of iteration k
  ///@}
  ///@{
  Vec qr, dqr, ddqr;         ///< tracked trajectory: q_d + q~* (error-tracking) or q_r (rectifying)
  ///@}
  ///@{
  /// z = q - q_r, z' and the sliding variable s = z' + alpha z (7); s_phi, the dead zone of s
  /// (8); sat_s = sat_1(s / phi), used by (17)
  Vec z, dz, s, s_phi, sat_s;
  ///@}
  ///@{
  Vec v, dv;                 ///< regressor velocity arguments
  ///@}
  ///@{
  Vec theta_prev, d_prev;    ///< sat(thetahat_{k-1})(t), sat(d*_{k-1})(t)
  ///@}
  ///@{
  /// the learned thetahat_k and theta_k = sat(thetahat_k) (18), d*_k and dhat_k = sat(d*_k) (19)
  Vec thetahat, theta, dstar, dhat;
  ///@}
  ///@{
  Vec tau, dist;  ///< the control torque (17) and the disturbance d_k(t) of (1)
  ///@}
  ///@{
  Mat M, W;  ///< M(q) and the regressor W of (15)
  ///@}
  Vec cdq;  ///< C(q, q') q'
  Vec tau_f;  ///< the plant's joint friction (zero for a model without)
  Vec G;  ///< G(q)
};

/// \brief One iteration of one scheme in closed loop with the arm, as an OdeSystem for the plant.
class ClosedLoop final : public OdeSystem {
 public:
  /// \brief Where each quadrature sits in CVODES's vector (quad_rhs's qdot, the sampler's q).
  enum Quad : int {
    kQuadThetaErr,  ///< int_0^t |theta_k - theta|^2, of L_k (21)
    kQuadDbarErr,   ///< int_0^t sum_j (d_{j,m} - dhat_{j,k})^2, of L_k (21)
    kQuadSPhiSq,    ///< int_0^t s_phi^T s_phi
    kQuadQErrSq,    ///< int_0^t |q~|^2, the integral error
    kNumQuad        ///< the number of quadratures
  };

  /// \brief The closed loop of one scheme on one arm.
  /// \param model the arm
  /// \param scheme the scheme
  /// \param opt its gains and options
  /// \param disturbance the disturbance model d_k(t)
  /// \param t_h the length of the initial interval [0, t_h) (q~*, the rectifying quintic)
  /// \param quadratures integrate the kNumQuad integrals of Quad (quad_dim() is 0 otherwise)
  ClosedLoop(std::shared_ptr<const Manipulator> model, Scheme scheme, const SchemeOptions& opt,
             const DisturbanceModel& disturbance, double t_h, bool quadratures = true);

  /// \brief Binds iteration k.
  /// \param in the iteration's reference, initial state and draws
  /// \param prev the learned signals of iteration k - 1; must outlive the integration
  void begin_iteration(const IterationInputs& in, const LearnedSignals& prev);

  /// \brief Fills point() at (t, x = [q; q']). Recomputes only when (t, x) changed.
  /// \param t time, s
  /// \param x the state, 2n entries
  void evaluate(double t, const double* x);
  /// \brief The signals at the last evaluated point.
  /// \return them
  const ClosedLoopPoint& point() const { return p_; }

  /// \brief V_k = 1/2 s_phi^T M s_phi (12) at the last evaluated point.
  /// \return V_k
  double lyapunov_v() const;

  int state_dim() const override { return 2 * n_; }
  int quad_dim() const override { return quadratures_ ? kNumQuad : 0; }
  int rhs(double t, const double* x, double* xdot) override;
  int quad_rhs(double t, const double* x, double* qdot) override;
  int quad_rhs_at_last_rhs(double t, const double* x, double* qdot) override;

  /// \brief The arm.
  /// \return the model the loop was built with
  const Manipulator& model() const { return *model_; }
  /// \brief The scheme.
  /// \return the scheme the loop was built with
  Scheme scheme() const { return scheme_; }
  /// \brief The boundary-layer width of the scheme: phi (8) or nu (below (52)).
  /// \return the width
  double boundary_layer_width() const;

 private:
  std::shared_ptr<const Manipulator> model_;
  Scheme scheme_;
  SchemeOptions opt_;
  DisturbanceModel dist_;
  double t_h_;
  bool quadratures_;
  int n_, m_;
  Vec theta_true_;

  IterationInputs in_;
  const LearnedSignals* prev_ = nullptr;
  DesiredErrorTrajectory desired_;
  RectifiedReference rectified_;

  ClosedLoopPoint p_;
  Vec qs_, dqs_, ddqs_, rhs_acc_;
  Eigen::LLT<Mat> llt_;
  bool cached_ = false;
  bool friction_ = false;  // model_->has_friction()
};

}  // namespace ilc
