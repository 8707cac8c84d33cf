#include "ilc/plant/arm_ode.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace ilc {

void SampledSignal::at(double t, double* out) const {
  const Eigen::Index n = values.cols(), rows = values.rows();
  const double u = (t - t0) / dt;
  if (!(u > 0.0) || rows == 1) {
    for (Eigen::Index j = 0; j < n; ++j) out[j] = values(0, j);
    return;
  }
  const Eigen::Index i = static_cast<Eigen::Index>(std::floor(u));
  if (i >= rows - 1) {
    for (Eigen::Index j = 0; j < n; ++j) out[j] = values(rows - 1, j);
    return;
  }
  const double w = u - static_cast<double>(i);
  for (Eigen::Index j = 0; j < n; ++j) out[j] = (1.0 - w) * values(i, j) + w * values(i + 1, j);
}

ArmOde::ArmOde(const Manipulator& arm, Vec theta, Vec kp, Vec kd, Reference ref,
               SampledSignal ff, Sensitivities sens)
    : arm_(arm),
      n_(arm.dof()),
      m_(arm.num_params()),
      theta_(std::move(theta)),
      kp_(std::move(kp)),
      kd_(std::move(kd)),
      ref_(std::move(ref)),
      ff_(std::move(ff)),
      sens_(sens) {
  check_size("theta", theta_.size(), m_);
  check_size("kp", kp_.size(), n_);
  check_size("kd", kd_.size(), n_);
  if (!ref_ && (kp_.cwiseAbs().maxCoeff() > 0.0 || kd_.cwiseAbs().maxCoeff() > 0.0))
    throw InputError("ArmOde: feedback gains need a reference trajectory");
  if (ff_.values.size() > 0) check_size("feedforward torque columns", ff_.values.cols(), n_);
  for (Vec* v : {&q_, &dq_, &zero_, &e_, &qd_, &dqd_, &tau_, &h_, &a_, &y_, &y0_, &r_})
    v->setZero(n_);
  for (Mat* M : {&M_, &Yq_, &Ydq_, &Yv_, &Ydv_}) M->setZero(n_, n_);
  W_.setZero(n_, m_);
  llt_ = Eigen::LLT<Mat>(n_);
}

void ArmOde::sens_init(double* S0) const {
  const int nx = 2 * n_, ns = sens_dim();
  std::fill(S0, S0 + nx * ns, 0.0);
  if (sens_ == Sensitivities::kThetaAndInitialState)
    for (int j = 0; j < nx; ++j) S0[(m_ + j) * nx + j] = 1.0;  // dx0/dx0 = I
}

Vec ArmOde::params() const {
  Vec p(m_ + 2 * n_);
  p << theta_, kp_, kd_;
  return p;
}

void ArmOde::torque(double t, const double* x, double* tau) const {
  Vec qd(n_), dqd(n_);  // outputs only: allocation is fine here
  torque_law(t, x, qd.data(), dqd.data(), tau);
}

// tau = tau_ff(t) + Kp (q_d - q) + Kd (q_d' - q'); q_d, q_d' are left in qd, dqd (when there is
// a reference) for the sensitivities.
void ArmOde::torque_law(double t, const double* x, double* qd, double* dqd, double* tau) const {
  if (ff_.values.size() == 0)
    std::fill(tau, tau + n_, 0.0);
  else
    ff_.at(t, tau);
  if (!ref_) return;
  ref_(t, qd, dqd);
  for (int j = 0; j < n_; ++j) tau[j] += kp_[j] * (qd[j] - x[j]) + kd_[j] * (dqd[j] - x[n_ + j]);
}

void ArmOde::mass_and_bias(const double* x) {
  for (int j = 0; j < n_; ++j) {
    q_[j] = x[j];
    dq_[j] = x[n_ + j];
  }
  // Property 2 at v = v' = 0 gives G; at v' = e_j the j-th column of M on top; at v = q' the bias.
  arm_.regressor(q_, zero_, zero_, zero_, W_);
  y0_.noalias() = W_ * theta_;
  for (int j = 0; j < n_; ++j) {
    e_.setZero();
    e_[j] = 1.0;
    arm_.regressor(q_, zero_, zero_, e_, W_);
    M_.col(j).noalias() = W_ * theta_;
    M_.col(j) -= y0_;
  }
  arm_.regressor(q_, dq_, dq_, zero_, W_);
  h_.noalias() = W_ * theta_;
}

int ArmOde::rhs(double t, const double* x, double* xdot) {
  for (int j = 0; j < 2 * n_; ++j)
    if (!std::isfinite(x[j])) return 1;  // recoverable: CVODES retries with a smaller step
  mass_and_bias(x);
  torque_law(t, x, qd_.data(), dqd_.data(), tau_.data());
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success) {
    std::ostringstream os;
    os.precision(17);
    os << "ArmOde: M(q; theta) is not positive definite at t = " << t << ", q = [" << q_.transpose()
       << "], theta = [" << theta_.transpose() << "]: not a physical arm";
    throw SolverError(os.str());
  }
  r_ = tau_ - h_;
  a_ = llt_.solve(r_);
  for (int j = 0; j < n_; ++j) {
    xdot[j] = x[n_ + j];
    xdot[n_ + j] = a_[j];
  }
  return 0;
}

// Differentiating W(q, q', q', q'') theta = tau(t, q, q'; p) along (S_q, S_v) and p_j:
//   M dq''_j = dtau_j - Y_q S_q - (Y_q' + Y_v) S_v - [j < m] W(q, q', q', q'') e_j.
int ArmOde::sens_rhs(double t, const double* x, const double* xdot, const double* const* S,
                     double* const* Sdot) {
  mass_and_bias(x);
  for (int j = 0; j < n_; ++j) a_[j] = xdot[n_ + j];
  arm_.regressor_partials(q_, dq_, dq_, a_, theta_, Yq_, Ydq_, Yv_, Ydv_);
  arm_.regressor(q_, dq_, dq_, a_, W_);
  Ydq_ += Yv_;
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success) return -1;
  if (ref_) ref_(t, qd_.data(), dqd_.data());
  const int np = sens_dim();
  for (int k = 0; k < np; ++k) {
    const Eigen::Map<const Vec> sq(S[k], n_), sv(S[k] + n_, n_);
    r_.noalias() = -(Yq_ * sq);
    r_.noalias() -= Ydq_ * sv;
    r_ -= kp_.cwiseProduct(sq) + kd_.cwiseProduct(sv);
    if (k < m_) {
      r_ -= W_.col(k);
    } else if (!ref_ || sens_ == Sensitivities::kThetaAndInitialState) {
      // the gains without feedback, or the initial state: no explicit dependence of f
    } else if (k < m_ + n_) {
      const int i = k - m_;
      r_[i] += qd_[i] - x[i];
    } else {
      const int i = k - m_ - n_;
      r_[i] += dqd_[i] - x[n_ + i];
    }
    a_ = llt_.solve(r_);
    for (int j = 0; j < n_; ++j) {
      Sdot[k][j] = S[k][n_ + j];
      Sdot[k][n_ + j] = a_[j];
    }
  }
  return 0;
}

}  // namespace ilc
