#include "ilc/identify/estimate.hpp"

#include <Eigen/SVD>
#include <ceres/ceres.h>

#include "ilc/identify/residuals.hpp"

#include <cmath>
#include <memory>
#include <optional>

namespace ilc::identify {

TorqueResidual::TorqueResidual(Mat W, Vec tau) : W_(std::move(W)), tau_(std::move(tau)) {
  set_num_residuals(static_cast<int>(W_.rows()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(W_.cols()));
}

bool TorqueResidual::Evaluate(double const* const* p, double* r, double** J) const {
  const Eigen::Map<const Vec> theta(p[0], W_.cols());
  Eigen::Map<Vec>(r, W_.rows()) = tau_ - W_ * theta;
  if (J && J[0])
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(J[0], W_.rows(), W_.cols()) = -W_;
  return true;
}

OutputResidual::OutputResidual(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o)
    : arm_(arm), m_(m), o_(o) {
  set_num_residuals(m.samples() * m.dof());
  mutable_parameter_block_sizes()->push_back(arm.num_params());
}

bool OutputResidual::Evaluate(double const* const* p, double* r, double** J) const {
  const Eigen::Map<const Vec> theta(p[0], arm_.num_params());
  Mat jac, q;
  try {
    q = simulate_output(arm_, m_, o_, theta, J && J[0] ? &jac : nullptr);
  } catch (const SolverError&) {
    return false;  // an unphysical theta or a failed simulation: Ceres shrinks its step
  }
  const int n = m_.dof();
  for (int i = 0; i < m_.samples(); ++i)
    for (int j = 0; j < n; ++j) r[i * n + j] = q(i, j) - m_.q(i, j);
  if (J && J[0])
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(J[0], jac.rows(), jac.cols()) = jac;
  return true;
}

namespace {

// Solves, then fills the estimate with Ceres's covariance scaled by the residual variance
// sigma^2 = 2 cost / (residuals - m) (Ceres assumes unit-variance residuals).
Estimate solve(ceres::Problem& problem, Vec& theta, int residuals, int max_iterations,
               const std::string& method) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  // Output error's cost is mostly measurement noise, so Ceres's default relative cost change
  // (1e-6) stops it early: measured 7 standard errors from its optimum. Stop on the step instead.
  so.function_tolerance = 1e-14;
  so.parameter_tolerance = 1e-10;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  Estimate e;
  e.method = method;
  e.theta = theta;
  e.residuals = residuals;
  e.iterations = static_cast<int>(summary.iterations.size()) - 1;
  e.seconds = summary.total_time_in_seconds;
  e.termination = summary.message;
  e.converged = summary.termination_type == ceres::CONVERGENCE;
  const int m = static_cast<int>(theta.size());
  const double dof = std::max(1, residuals - m);
  e.residual_rms = std::sqrt(2.0 * summary.final_cost / residuals);
  const double sigma2 = 2.0 * summary.final_cost / dof;
  e.covariance = Mat::Constant(m, m, NAN);
  e.std_error = Vec::Constant(m, NAN);
  // The Jacobian at the solution, for its condition number; Ceres's covariance only when it can
  // be evaluated (Ceres 2.1 crashes computing a covariance whose Jacobian evaluation fails).
  double cost = 0.0;
  ceres::CRSMatrix crs;
  if (summary.termination_type == ceres::FAILURE ||
      !problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, &crs)) {
    e.jacobian_condition = NAN;
    return e;
  }
  Mat J = Mat::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
  const Eigen::JacobiSVD<Mat> svd(J);
  const Vec& sv = svd.singularValues();
  e.jacobian_condition = sv[m - 1] > 0.0 ? sv[0] / sv[m - 1] : HUGE_VAL;
  if (!(e.jacobian_condition < 1e12)) return e;  // Ceres's own limit for a covariance is 1e14
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks{{theta.data(), theta.data()}};
  if (cov.Compute(blocks, &problem)) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(m, m);
    cov.GetCovarianceBlock(theta.data(), theta.data(), c.data());
    e.covariance = sigma2 * c;
  }
  e.std_error = e.covariance.diagonal().cwiseSqrt();
  return e;
}

}  // namespace

void LeastSquaresOptions::validate() const {
  if (loss != "none" && loss != "huber" && loss != "cauchy")
    throw InputError("least_squares.loss: expected none, huber or cauchy, got '" + loss + "'");
  if (!(loss_scale > 0.0) || !std::isfinite(loss_scale))
    throw InputError("least_squares.loss_scale: must be positive and finite");
}

int trimmed_samples(const FilterOptions& f, double dt) {
  const double settle = 4.0;  // periods of the cutoff: the filter's transient, measured
  return std::max(2 * filter_padlen(f), static_cast<int>(std::ceil(settle / (f.cutoff_hz * dt))));
}

Mat filtered_torque(const Measurement& m, const FilterOptions& f) {
  return filtfilt_lowpass(m.tau, (m.t.back() - m.t.front()) / (m.samples() - 1), f);
}

Estimate least_squares(const Manipulator& arm, const Measurement& m, const LeastSquaresOptions& o,
                       const Vec& theta0) {
  o.validate();
  const int n = arm.dof(), mp = arm.num_params();
  check_size("measurement joints", m.dof(), n);
  check_size("theta0", theta0.size(), mp);
  const Kinematics k = estimate_kinematics(m, o.filter);
  // A robust loss sees the raw torque: filtering would smear an outlier over its neighbours into
  // a bump the loss cannot tell from data (measured: Huber then did worse than plain).
  const Mat tau = o.loss == "none" ? filtered_torque(m, o.filter) : m.tau;
  const int trim = trimmed_samples(o.filter, (m.t.back() - m.t.front()) / (m.samples() - 1));
  if (m.samples() <= 2 * trim + mp)
    throw InputError("measurement: " + std::to_string(m.samples()) + " samples, but the filter's ends drop " +
                     std::to_string(2 * trim) + " and " + std::to_string(mp) + " parameters need more");
  Vec theta = theta0;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  Mat W(n, mp);
  int residuals = 0;
  for (int i = trim; i < m.samples() - trim; ++i) {
    arm.regressor(k.q.row(i).transpose(), k.dq.row(i).transpose(), k.dq.row(i).transpose(),
                  k.ddq.row(i).transpose(), W);
    ceres::LossFunction* loss = nullptr;
    if (o.loss == "huber") loss = new ceres::HuberLoss(o.loss_scale);
    if (o.loss == "cauchy") loss = new ceres::CauchyLoss(o.loss_scale);
    problem.AddResidualBlock(new TorqueResidual(W, tau.row(i).transpose()), loss, theta.data());
    residuals += n;
  }
  return solve(problem, theta, residuals, 100, "least-squares");
}

Mat simulate_output(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o,
                    const Vec& theta, Mat* jacobian) {
  const int n = arm.dof(), mp = arm.num_params(), N = m.samples();
  const double dt = (m.t.back() - m.t.front()) / (N - 1);
  const bool segmented = o.segment_seconds > 0.0;
  std::optional<Kinematics> k;
  if (segmented || o.x0.size() == 0) k = estimate_kinematics(m, o.filter);
  if (!segmented && o.x0.size() > 0) check_size("output_error.x0", o.x0.size(), 2 * n);
  const bool closed = o.pd.kp.size() > 0;
  SampledSignal ff;
  if (!closed) {
    ff.t0 = m.t.front();
    ff.dt = dt;
    ff.values = m.tau;
  }
  const Vec kp = closed ? o.pd.kp : Vec::Zero(n), kd = closed ? o.pd.kd : Vec::Zero(n);
  const auto sens = jacobian ? ArmOde::Sensitivities::kTheta : ArmOde::Sensitivities::kNone;
  ArmOde ode(arm, theta, kp, kd, closed ? o.reference : ArmOde::Reference(), ff, sens);
  CvodesPlant plant(2 * n, 0, o.solver, jacobian ? mp : 0);
  std::vector<double> pbar(theta.data(), theta.data() + mp);
  Mat q(N, n);
  if (jacobian) jacobian->resize(N * n, mp);
  const int per = segmented ? std::max(2, static_cast<int>(std::lround(o.segment_seconds / dt))) : N;
  for (int first = 0; first < N; first += per) {
    const int count = std::min(per, N - first);
    if (count < 2) {  // a last lone sample: its own initial state
      for (int j = 0; j < n; ++j) q(first, j) = k->q(first, j);
      if (jacobian) jacobian->middleRows(first * n, n).setZero();
      continue;
    }
    Vec x0(2 * n);
    if (!segmented && o.x0.size() > 0)
      x0 = o.x0;
    else
      x0 << k->q.row(first).transpose(), k->dq.row(first).transpose();
    const std::vector<double> grid(m.t.begin() + first, m.t.begin() + first + count);
    if (jacobian) {
      plant.integrate_sens(ode, x0.data(), grid, pbar, [&](int i, double, const double* x, const double* S) {
        for (int j = 0; j < n; ++j) {
          q(first + i, j) = x[j];
          for (int c = 0; c < mp; ++c) (*jacobian)((first + i) * n + j, c) = S[c * 2 * n + j];
        }
      });
    } else {
      plant.integrate(ode, x0.data(), grid, [&](int i, double, const double* x, const double*) {
        for (int j = 0; j < n; ++j) q(first + i, j) = x[j];
      });
    }
  }
  return q;
}

Estimate output_error(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o,
                      const Vec& theta0) {
  check_size("measurement joints", m.dof(), arm.dof());
  check_size("theta0", theta0.size(), arm.num_params());
  if (o.pd.kp.size() > 0 && !o.reference)
    throw InputError("output_error: a PD law needs its reference trajectory");
  Vec theta = theta0;
  ceres::Problem problem;
  problem.AddResidualBlock(new OutputResidual(arm, m, o), nullptr, theta.data());
  return solve(problem, theta, m.samples() * m.dof(), o.max_iterations, "output-error");
}

Vec torque_rmse(const Manipulator& arm, const Measurement& m, const FilterOptions& f,
                const Vec& theta) {
  const int n = arm.dof();
  const Kinematics k = estimate_kinematics(m, f);
  const Mat tau = filtered_torque(m, f);
  const int trim = trimmed_samples(f, (m.t.back() - m.t.front()) / (m.samples() - 1));
  Mat W(n, arm.num_params());
  Vec sum = Vec::Zero(n);
  int count = 0;
  for (int i = trim; i < m.samples() - trim; ++i, ++count) {
    arm.regressor(k.q.row(i).transpose(), k.dq.row(i).transpose(), k.dq.row(i).transpose(),
                  k.ddq.row(i).transpose(), W);
    sum += (W * theta - tau.row(i).transpose()).cwiseAbs2();
  }
  return (sum / std::max(count, 1)).cwiseSqrt();
}

}  // namespace ilc::identify
