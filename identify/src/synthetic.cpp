#include "ilc/identify/synthetic.hpp"

#include <cmath>

namespace ilc::identify {

double Gaussian::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const auto uniform = [this] { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; };
  double u1 = uniform();
  while (u1 == 0.0) u1 = uniform();
  const double u2 = uniform(), r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

void SyntheticSpec::validate(int n) const {
  const auto fail = [](const std::string& field, const std::string& rule) {
    throw InputError("synthetic." + field + ": " + rule);
  };
  if (!(duration >= 0.0) || !std::isfinite(duration)) fail("duration", "must be >= 0 s (0: one period)");
  if (!(sample_step > 0.0) || !std::isfinite(sample_step)) fail("sample_step", "must be positive");
  if (!(q_noise >= 0.0) || !std::isfinite(q_noise)) fail("q_noise", "must be >= 0 and finite");
  if (!(tau_noise >= 0.0) || !std::isfinite(tau_noise)) fail("tau_noise", "must be >= 0 and finite");
  check_size("synthetic.kp", pd.kp.size(), n);
  check_size("synthetic.kd", pd.kd.size(), n);
  for (int j = 0; j < n; ++j)
    if (!(pd.kp[j] > 0.0) || !(pd.kd[j] > 0.0) || !std::isfinite(pd.kp[j]) || !std::isfinite(pd.kd[j]))
      fail("kp", "joint " + std::to_string(j + 1) + ": the PD gains must be positive and finite");
}

ArmOde::Reference tracking(const FourierExcitation& e) {
  return [e](double t, double* qd, double* dqd) {
    double ddq[64];  // n <= 64 is far above any arm here; the caller's size check guards it
    e.at(t, qd, dqd, ddq);
  };
}

SyntheticData simulate_excitation(const Manipulator& arm, const Vec& theta,
                                  const FourierExcitation& e, const SyntheticSpec& s) {
  const int n = arm.dof();
  if (n > 64) throw InputError("synthetic data: at most 64 joints");
  s.validate(n);
  const double T = s.duration > 0.0 ? s.duration : e.period();
  const int N = static_cast<int>(std::llround(T / s.sample_step));
  if (N < kMinSamples) throw InputError("synthetic.sample_step: fewer than " + std::to_string(kMinSamples) + " samples");
  std::vector<double> grid(static_cast<size_t>(N) + 1);
  for (int i = 0; i <= N; ++i) grid[static_cast<size_t>(i)] = s.sample_step * i;

  ArmOde ode(arm, theta, s.pd.kp, s.pd.kd, tracking(e), SampledSignal{});
  CvodesPlant plant(2 * n, 0, s.solver);
  SyntheticData d;
  d.x0.resize(2 * n);
  Vec ddq0(n);
  e.at(0.0, d.x0.data(), d.x0.data() + n, ddq0.data());
  Measurement& tr = d.truth;
  tr.t = grid;
  tr.q.resize(N + 1, n);
  tr.dq.resize(N + 1, n);
  tr.tau.resize(N + 1, n);
  d.ddq.resize(N + 1, n);
  std::vector<double> xdot(2 * static_cast<size_t>(n)), tau(static_cast<size_t>(n));
  plant.integrate(ode, d.x0.data(), grid, [&](int i, double t, const double* x, const double*) {
    ode.torque(t, x, tau.data());
    if (ode.rhs(t, x, xdot.data()) != 0) throw SolverError("synthetic data: non-finite state at t = " + std::to_string(t));
    for (int j = 0; j < n; ++j) {
      tr.q(i, j) = x[j];
      tr.dq(i, j) = x[n + j];
      tr.tau(i, j) = tau[static_cast<size_t>(j)];
      d.ddq(i, j) = xdot[static_cast<size_t>(n + j)];
    }
  });
  // Noise in a documented order: sample by sample, q1..qn then tau1..taun.
  Gaussian g(s.seed);
  Measurement& me = d.measured;
  me.t = grid;
  me.q = tr.q;
  me.tau = tr.tau;
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j < n; ++j) me.q(i, j) += s.q_noise * g();
    for (int j = 0; j < n; ++j) me.tau(i, j) += s.tau_noise * g();
  }
  return d;
}

}  // namespace ilc::identify
