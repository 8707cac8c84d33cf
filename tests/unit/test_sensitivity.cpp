// Forward sensitivities: the regressor's automatic partials against central differences, the
// plant's sensitivity module on a system with a known solution, and the identification plant
// (ArmOde) against central differences of whole integrations, open- and closed-loop.
#define BOOST_TEST_MODULE test_sensitivity
#include <cmath>
#include <random>
#include <vector>

#include "ilc/model/planar_2link.hpp"
#include "ilc/plant/arm_ode.hpp"
#include "ilc/plant/cvodes_plant.hpp"
#include "test_support.hpp"

using namespace ilc;
using ilc_test::uniform;

namespace {

// x' = -p x, x(0) = x0(p) = p: x = p e^{-p t}, dx/dp = (1 - p t) e^{-p t}.
class Decay : public OdeSystem {
 public:
  explicit Decay(double p) : p_(p) {}
  int state_dim() const override { return 1; }
  int sens_dim() const override { return 1; }
  int rhs(double, const double* x, double* xdot) override {
    xdot[0] = -p_ * x[0];
    return 0;
  }
  void sens_init(double* S0) const override { S0[0] = 1.0; }
  int sens_rhs(double, const double* x, const double*, const double* const* S,
               double* const* Sdot) override {
    Sdot[0][0] = -p_ * S[0][0] - x[0];
    return 0;
  }
  double p_;
};

std::vector<double> grid(double T, int n) {
  std::vector<double> g(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) g[static_cast<size_t>(i)] = T * i / n;
  return g;
}

Planar2Link paper_arm() { return Planar2Link(Planar2LinkParams{}); }

// y = W(q, q', v, v') theta as one vector function of the 4n inputs.
Vec regressor_times_theta(const Manipulator& arm, const Vec& in, const Vec& theta) {
  const int n = arm.dof();
  Mat W(n, arm.num_params());
  arm.regressor(in.segment(0, n), in.segment(n, n), in.segment(2 * n, n), in.segment(3 * n, n), W);
  return W * theta;
}

// Excitation-like reference and feed-forward for the ArmOde runs.
void reference(double t, double* qd, double* dqd) {
  qd[0] = 0.3 * std::sin(2.0 * t);
  dqd[0] = 0.6 * std::cos(2.0 * t);
  qd[1] = 0.5 - 0.4 * std::cos(3.0 * t);
  dqd[1] = 1.2 * std::sin(3.0 * t);
}

SampledSignal feedforward(double T, int samples) {
  SampledSignal s;
  s.dt = T / (samples - 1);
  s.values.resize(samples, 2);
  for (int i = 0; i < samples; ++i) {
    const double t = i * s.dt;
    s.values(i, 0) = 8.0 + 2.0 * std::sin(4.0 * t);  // about the gravity load of joint 1
    s.values(i, 1) = 1.5 * std::cos(5.0 * t);
  }
  return s;
}

// The final state of an ArmOde run with parameters p = [theta, kp, kd].
Vec final_state(const Manipulator& arm, const Vec& p, bool closed, const SolverOptions& o,
                double T) {
  const int n = arm.dof(), m = arm.num_params();
  ArmOde ode(arm, p.head(m), p.segment(m, n), p.segment(m + n, n),
             closed ? ArmOde::Reference(reference) : ArmOde::Reference(), closed ? SampledSignal{} : feedforward(T, 201));
  CvodesPlant plant(2 * n, 0, o);
  Vec x0(2 * n);
  x0 << 0.1, 0.4, 0.0, 0.2;
  Vec xT(2 * n);
  plant.integrate(ode, x0.data(), grid(T, 10), [&](int i, double, const double* x, const double*) {
    if (i == 10) xT = Eigen::Map<const Vec>(x, 2 * n);
  });
  return xT;
}

}  // namespace

// Automatic differentiation is exact to rounding; central differences with step h have
// truncation error ~ h^2 |y'''| / 6 (~1e-12 here) plus rounding ~ eps |y| / h (~1e-10): 1e-8.
BOOST_AUTO_TEST_CASE(regressor_partials_match_central_differences) {
  const Planar2Link arm = paper_arm();
  std::mt19937_64 gen(42);
  const double h = 1e-6;
  for (int point = 0; point < 50; ++point) {
    Vec in(8), theta(3);
    for (int k = 0; k < 8; ++k) in[k] = uniform(gen, -3.0, 3.0);
    for (int k = 0; k < 3; ++k) theta[k] = uniform(gen, 0.1, 2.0);
    Mat Yq(2, 2), Ydq(2, 2), Yv(2, 2), Ydv(2, 2);
    arm.regressor_partials(in.segment(0, 2), in.segment(2, 2), in.segment(4, 2), in.segment(6, 2),
                           theta, Yq, Ydq, Yv, Ydv);
    const Mat* blocks[4] = {&Yq, &Ydq, &Yv, &Ydv};
    for (int k = 0; k < 8; ++k) {
      Vec up = in, dn = in;
      up[k] += h;
      dn[k] -= h;
      const Vec fd = (regressor_times_theta(arm, up, theta) - regressor_times_theta(arm, dn, theta)) / (2 * h);
      for (int i = 0; i < 2; ++i)
        ILC_CHECK_MIXED("point " << point << " input " << k << " row " << i, (*blocks[k / 2])(i, k % 2),
                        fd[i], 1e-8);
    }
    // dy/dv' is M(q) and dy/dv is C(q, q') at the true theta (Property 2).
    Mat M(2, 2), C(2, 2);
    arm.mass(in.segment(0, 2), M);
    arm.coriolis(in.segment(0, 2), in.segment(2, 2), C);
    arm.regressor_partials(in.segment(0, 2), in.segment(2, 2), in.segment(4, 2), in.segment(6, 2),
                           arm.theta(), Yq, Ydq, Yv, Ydv);
    BOOST_CHECK_SMALL((Ydv - M).cwiseAbs().maxCoeff(), 1e-13);
    BOOST_CHECK_SMALL((Yv - C).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// The sensitivity module itself, against the exact solution: the error control is rtol 1e-10 on
// both, so 1e-8 leaves the usual factor of 100 between local tolerance and global error.
BOOST_AUTO_TEST_CASE(plant_sensitivity_of_a_known_solution) {
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  CvodesPlant plant(1, 0, o, 1);
  for (double p : {0.5, 2.0}) {
    Decay sys(p);
    const double x0 = p;
    int samples = 0;
    plant.integrate_sens(sys, &x0, grid(2.0, 20), {p}, [&](int, double t, const double* x, const double* S) {
      ILC_CHECK_MIXED("x at t = " << t, x[0], p * std::exp(-p * t), 1e-8);
      ILC_CHECK_MIXED("dx/dp at t = " << t, S[0], (1.0 - p * t) * std::exp(-p * t), 1e-8);
      ++samples;
    });
    BOOST_CHECK_EQUAL(samples, 21);
  }
}

// One plant with sensitivities used for plain runs before and after a sensitivity run: each call
// gives bit for bit what a fresh plant gives (CVODES re-initialised; the sensitivities off for
// plain runs).
BOOST_AUTO_TEST_CASE(sensitivity_plant_reused_for_plain_runs) {
  SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  const auto plain = [&](CvodesPlant& plant, double p) {
    Decay sys(p);
    const double x0 = p;
    double xT = 0;
    plant.integrate(sys, &x0, grid(2.0, 20), [&](int i, double, const double* x, const double*) {
      if (i == 20) xT = x[0];
    });
    return xT;
  };
  const auto with_sens = [&](CvodesPlant& plant, double p) {
    Decay sys(p);
    const double x0 = p;
    double ST = 0;
    plant.integrate_sens(sys, &x0, grid(2.0, 20), {p}, [&](int i, double, const double*, const double* S) {
      if (i == 20) ST = S[0];
    });
    return ST;
  };
  CvodesPlant shared(1, 0, o, 1);
  CvodesPlant fresh_plain(1, 0, o), fresh_sens(1, 0, o, 1);
  const double a = plain(shared, 0.5), b = with_sens(shared, 2.0), c = plain(shared, 0.5), d = with_sens(shared, 2.0);
  BOOST_TEST(a == plain(fresh_plain, 0.5));
  BOOST_TEST(c == a);
  BOOST_TEST(b == with_sens(fresh_sens, 2.0));
  BOOST_TEST(d == b);
}

// With the true theta the identification plant's acceleration is M^-1 (tau - C q' - G) from the
// model's own M, C, G: a path that does not go through the regressor. Rounding only: 1e-12.
BOOST_AUTO_TEST_CASE(arm_ode_acceleration_is_the_forward_dynamics) {
  const Planar2Link arm = paper_arm();
  Vec kp(2), kd(2);
  kp << 40, 25;
  kd << 8, 5;
  ArmOde ode(arm, arm.theta(), kp, kd, reference, feedforward(1.0, 11));
  std::mt19937_64 gen(7);
  for (int point = 0; point < 20; ++point) {
    const double t = uniform(gen, 0.0, 1.0);
    double x[4], xdot[4], tau[2];
    for (double& v : x) v = uniform(gen, -2.0, 2.0);
    BOOST_REQUIRE_EQUAL(ode.rhs(t, x, xdot), 0);
    ode.torque(t, x, tau);
    Mat M(2, 2), C(2, 2);
    Vec G(2), q(2), dq(2), u(2);
    q << x[0], x[1];
    dq << x[2], x[3];
    u << tau[0], tau[1];
    arm.mass(q, M);
    arm.coriolis(q, dq, C);
    arm.gravity(q, G);
    const Vec a = M.llt().solve(u - C * dq - G);
    for (int j = 0; j < 2; ++j) ILC_CHECK_MIXED("point " << point << " q''_" << j, xdot[2 + j], a[j], 1e-12);
  }
}

// Sensitivities of the final state to p = [theta, kp, kd] against central differences of whole
// integrations. With relative step h, the difference has truncation error ~ h^2 |x'''_p| and
// solver noise ~ rtol |x| / h; at h = 1e-4 and rtol = 1e-11 both are ~1e-7 of |x|: tolerance 1e-5
// relative to the column's largest entry (plus 1e-7 absolute for entries that vanish).
void check_arm_sensitivities(bool closed) {
  const Planar2Link arm = paper_arm();
  const double T = 1.5;
  Vec p(7);
  p << arm.theta(), 40.0, 25.0, 8.0, 5.0;
  if (!closed) p.tail(4).setZero();
  SolverOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  ArmOde ode(arm, p.head(3), p.segment(3, 2), p.segment(5, 2),
             closed ? ArmOde::Reference(reference) : ArmOde::Reference(), closed ? SampledSignal{} : feedforward(T, 201),
             ArmOde::Sensitivities::kAll);
  BOOST_REQUIRE_EQUAL(ode.sens_dim(), 7);
  CvodesPlant plant(4, 0, o, 7);
  Vec x0(4);
  x0 << 0.1, 0.4, 0.0, 0.2;
  Mat S(4, 7);
  Vec xT(4);
  std::vector<double> pbar(p.data(), p.data() + p.size());
  plant.integrate_sens(ode, x0.data(), grid(T, 10), pbar, [&](int i, double, const double* x, const double* s) {
    if (i == 10) {
      xT = Eigen::Map<const Vec>(x, 4);
      S = Eigen::Map<const Mat>(s, 4, 7);
    }
  });
  // Same state with and without sensitivities, up to two step sequences' global errors: the
  // open-loop arm is an unstable double pendulum that amplifies rtol about 1e3-fold, so 1e4 rtol.
  BOOST_CHECK_SMALL((xT - final_state(arm, p, closed, o, T)).cwiseAbs().maxCoeff(), 1e4 * o.rtol);
  const int columns = closed ? 7 : 3;  // open loop: the gains do not act
  for (int j = 0; j < columns; ++j) {
    const double h = 1e-4 * std::max(std::abs(p[j]), 1.0);
    Vec up = p, dn = p;
    up[j] += h;
    dn[j] -= h;
    const Vec fd = (final_state(arm, up, closed, o, T) - final_state(arm, dn, closed, o, T)) / (2 * h);
    const double scale = std::max(fd.cwiseAbs().maxCoeff(), 1e-2);
    for (int i = 0; i < 4; ++i)
      BOOST_CHECK_MESSAGE(std::abs(S(i, j) - fd[i]) <= 1e-5 * scale + 1e-7,
                          (closed ? "closed" : "open") << " loop dx_" << i << "/dp_" << j << ": "
                          << S(i, j) << " against central difference " << fd[i]);
  }
  if (!closed) BOOST_CHECK_SMALL(S.rightCols(4).cwiseAbs().maxCoeff(), 1e-300);
}

BOOST_AUTO_TEST_CASE(arm_sensitivities_open_loop) { check_arm_sensitivities(false); }
BOOST_AUTO_TEST_CASE(arm_sensitivities_closed_loop) { check_arm_sensitivities(true); }
