// CvodesPlant on systems with known solutions, its sampling contract, its error reporting, and
// reuse of one plant for several integrations (the CVodeReInit path).
#define BOOST_TEST_MODULE test_plant
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ilc/core/types.hpp"
#include "ilc/plant/cvodes_plant.hpp"
#include "ilc/plant/ode_system.hpp"
#include "ilc/plant/rk4_plant.hpp"
#include "test_support.hpp"

namespace {

// x'' + 2 zeta w x' + w^2 x = 0 as x = (x, v), with three quadratures of known integrals:
//   Q0 = int v^2 = (E(t0) - E(t)) / (2 zeta w),  E = (v^2 + w^2 x^2) / 2   (energy balance)
//   Q1 = int x   = -(v(t) - v(t0) + 2 zeta w (x(t) - x(t0))) / w^2        (integrated ODE)
//   Q2 = int cos t = sin t - sin t0                                         (depends on t only)
class Oscillator : public ilc::OdeSystem {
 public:
  Oscillator(double zeta, double w) : zeta_(zeta), w_(w) {}
  int state_dim() const override { return 2; }
  int quad_dim() const override { return 3; }
  int rhs(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -2 * zeta_ * w_ * x[1] - w_ * w_ * x[0];
    return 0;
  }
  int quad_rhs(double t, const double* x, double* q) override {
    q[0] = x[1] * x[1];
    q[1] = x[0];
    q[2] = std::cos(t);
    return 0;
  }

  // Closed-form solution from (x0, v0) at t0.
  void exact(double t0, double x0, double v0, double t, double* x, double* q) const {
    const double s = zeta_ * w_, wd = w_ * std::sqrt(1 - zeta_ * zeta_), u = t - t0;
    const double A = x0, B = (v0 + s * x0) / wd, e = std::exp(-s * u);
    const double c = std::cos(wd * u), sn = std::sin(wd * u);
    x[0] = e * (A * c + B * sn);
    x[1] = e * ((-s * A + wd * B) * c + (-s * B - wd * A) * sn);
    const double E0 = 0.5 * (v0 * v0 + w_ * w_ * x0 * x0);
    const double E = 0.5 * (x[1] * x[1] + w_ * w_ * x[0] * x[0]);
    q[0] = (E0 - E) / (2 * s);
    q[1] = -(x[1] - v0 + 2 * s * (x[0] - x0)) / (w_ * w_);
    q[2] = std::sin(t) - std::sin(t0);
  }

 private:
  double zeta_, w_;
};

struct Sample {
  int i;
  double t;
  std::vector<double> x, q;
};

std::vector<Sample> run(ilc::Plant& plant, ilc::OdeSystem& sys, const std::vector<double>& x0,
                        const std::vector<double>& grid) {
  std::vector<Sample> out;
  const int nx = sys.state_dim(), nq = sys.quad_dim();
  plant.integrate(sys, x0.data(), grid, [&](int i, double t, const double* x, const double* q) {
    out.push_back({i, t, std::vector<double>(x, x + nx),
                   q ? std::vector<double>(q, q + nq) : std::vector<double>()});
  });
  return out;
}

ilc::SolverOptions tight() {
  ilc::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  return o;
}

// A non-uniform grid on [t0, t1]: sorted random interior points plus the ends.
std::vector<double> random_grid(std::mt19937_64& gen, double t0, double t1, int n) {
  std::vector<double> g{t0};
  for (int i = 1; i < n - 1; ++i) g.push_back(ilc_test::uniform(gen, t0, t1));
  g.push_back(t1);
  std::sort(g.begin() + 1, g.end() - 1);
  return g;
}

// With rtol = 1e-10, atol = 1e-12 CVODES keeps each step's local error below ~1e-10 |x|; over
// the few hundred steps of this damped (contracting) system the global error stays within
// 1e3 local tolerances. The quadratures are integrated on the same steps by the same BDF
// formulas (not error-controlled, so give them the same bound).
constexpr double kTolSolution = 1e-7;

}  // namespace

BOOST_AUTO_TEST_CASE(damped_oscillator_matches_exact_solution) {
  std::mt19937_64 gen(501);
  Oscillator osc(0.1, 3.0);
  ilc::CvodesPlant plant(2, 3, tight());
  const std::vector<double> x0{1.0, 0.5};
  const std::vector<double> grid = random_grid(gen, 0.0, 6.0, 301);
  const std::vector<Sample> s = run(plant, osc, x0, grid);
  BOOST_REQUIRE_EQUAL(s.size(), grid.size());
  double worst = 0.0;
  for (size_t k = 0; k < s.size(); ++k) {
    double xe[2], qe[3];
    osc.exact(0.0, x0[0], x0[1], grid[k], xe, qe);
    for (int j = 0; j < 2; ++j) {
      ILC_CHECK_MIXED("grid point " << k << " t " << grid[k] << " x[" << j << "]", s[k].x[j], xe[j],
                      kTolSolution);
      worst = std::max(worst, ilc_test::mixed_error(s[k].x[j], xe[j]));
    }
    BOOST_REQUIRE_EQUAL(s[k].q.size(), 3u);
    for (int j = 0; j < 3; ++j) {
      ILC_CHECK_MIXED("grid point " << k << " t " << grid[k] << " quadrature " << j, s[k].q[j],
                      qe[j], kTolSolution);
      worst = std::max(worst, ilc_test::mixed_error(s[k].q[j], qe[j]));
    }
  }
  const ilc::SolverStats st = plant.stats();
  BOOST_CHECK_GT(st.steps, 0);
  BOOST_TEST_MESSAGE("oscillator: worst mixed error " << worst << " (tolerance " << kTolSolution
                                                      << "), " << st.steps << " steps");
}

BOOST_AUTO_TEST_CASE(sampler_called_once_per_grid_point_in_order) {
  std::mt19937_64 gen(502);
  Oscillator osc(0.3, 2.0);
  ilc::CvodesPlant plant(2, 3, ilc::SolverOptions{});
  // A fine uniform grid (several points per step), a coarse random one, and the two-point grid.
  std::vector<double> fine;
  for (int i = 0; i <= 4000; ++i) fine.push_back(4.0 * i / 4000);
  for (const std::vector<double>& grid :
       {fine, random_grid(gen, 0.25, 3.0, 17), std::vector<double>{0.0, 2.0}}) {
    const std::vector<double> x0{0.2, -1.0};
    const std::vector<Sample> s = run(plant, osc, x0, grid);
    BOOST_REQUIRE_EQUAL(s.size(), grid.size());
    for (size_t k = 0; k < s.size(); ++k) {
      BOOST_CHECK_MESSAGE(s[k].i == static_cast<int>(k), "call " << k << " got index " << s[k].i);
      // The sample time is the grid time itself, bit for bit (dense output at t_i).
      BOOST_CHECK_MESSAGE(s[k].t == grid[k], "call " << k << ": t " << s[k].t << " != grid "
                                                     << grid[k] << " (tolerance 0)");
    }
    // The first sample is the initial state and zero quadratures, exactly.
    BOOST_CHECK_EQUAL(s[0].x[0], x0[0]);
    BOOST_CHECK_EQUAL(s[0].x[1], x0[1]);
    for (double q : s[0].q) BOOST_CHECK_EQUAL(q, 0.0);
  }
}

BOOST_AUTO_TEST_CASE(reused_plant_equals_fresh_plant) {
  std::mt19937_64 gen(503);
  Oscillator a(0.05, 4.0), b(0.2, 1.5);
  const std::vector<double> grid1 = random_grid(gen, 0.0, 5.0, 101);
  const std::vector<double> grid2 = random_grid(gen, 1.0, 7.0, 151);
  const std::vector<double> x0a{0.3, 2.0}, x0b{-1.0, 0.25};

  ilc::CvodesPlant reused(2, 3, tight());
  run(reused, a, x0a, grid1);                                  // first integration: CVodeInit
  const std::vector<Sample> second = run(reused, b, x0b, grid2);  // CVodeReInit path
  const std::vector<Sample> third = run(reused, b, x0b, grid2);   // and once more

  ilc::CvodesPlant fresh(2, 3, tight());
  const std::vector<Sample> ref = run(fresh, b, x0b, grid2);

  BOOST_REQUIRE_EQUAL(second.size(), ref.size());
  BOOST_REQUIRE_EQUAL(third.size(), ref.size());
  double worst = 0.0;
  for (size_t k = 0; k < ref.size(); ++k) {
    double xe[2], qe[3];
    b.exact(grid2.front(), x0b[0], x0b[1], grid2[k], xe, qe);
    for (int j = 0; j < 2; ++j) {
      // A reinitialised solver must redo the fresh solver's arithmetic; any state carried over
      // (step size, order, Jacobian) shows as a difference of the order of rtol, so the bound is
      // a thousandth of rtol rather than the solution tolerance.
      ILC_CHECK_MIXED("point " << k << " x[" << j << "] reused vs fresh", second[k].x[j], ref[k].x[j], 1e-13);
      ILC_CHECK_MIXED("point " << k << " x[" << j << "] third vs fresh", third[k].x[j], ref[k].x[j], 1e-13);
      ILC_CHECK_MIXED("point " << k << " x[" << j << "] vs exact", second[k].x[j], xe[j], kTolSolution);
      worst = std::max(worst, std::abs(second[k].x[j] - ref[k].x[j]));
    }
    for (int j = 0; j < 3; ++j) {
      // Quadratures restart at 0 on every integration.
      ILC_CHECK_MIXED("point " << k << " quadrature " << j << " reused vs fresh", second[k].q[j],
                      ref[k].q[j], 1e-13);
      ILC_CHECK_MIXED("point " << k << " quadrature " << j << " vs exact", second[k].q[j], qe[j],
                      kTolSolution);
      worst = std::max(worst, std::abs(second[k].q[j] - ref[k].q[j]));
    }
  }
  BOOST_TEST_MESSAGE("reused vs fresh plant: largest difference " << worst);
}

// ------------------------------------------------------------------------ failures

namespace {

enum class Failure {
  kFatalRhs, kRecoverableRhs, kNonFiniteRhs, kThrowingRhs, kFatalQuad, kFatalAtStart, kRecoverableAtStart
};

class Failing : public ilc::OdeSystem {
 public:
  explicit Failing(Failure f) : f_(f) {}
  int state_dim() const override { return 2; }
  int quad_dim() const override { return 1; }
  int rhs(double t, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -x[0];
    if (f_ == Failure::kFatalAtStart) return -1;
    if (f_ == Failure::kRecoverableAtStart) return 1;
    if (t <= 0.5) return 0;
    switch (f_) {
      case Failure::kFatalRhs: return -1;
      case Failure::kRecoverableRhs: return 1;
      case Failure::kNonFiniteRhs: xdot[1] = std::numeric_limits<double>::quiet_NaN(); return 0;
      case Failure::kThrowingRhs: throw std::runtime_error("rhs exploded");
      default: return 0;
    }
  }
  int quad_rhs(double t, const double* x, double* q) override {
    q[0] = x[0];
    return f_ == Failure::kFatalQuad && t > 0.5 ? -1 : 0;
  }

 private:
  Failure f_;
};

const char* name(Failure f) {
  switch (f) {
    case Failure::kFatalRhs: return "fatal rhs";
    case Failure::kRecoverableRhs: return "always-recoverable rhs";
    case Failure::kNonFiniteRhs: return "non-finite rhs";
    case Failure::kThrowingRhs: return "throwing rhs";
    case Failure::kFatalQuad: return "fatal quadrature";
    case Failure::kFatalAtStart: return "fatal rhs at t0";
    case Failure::kRecoverableAtStart: return "recoverable rhs from t0";
  }
  return "?";
}

}  // namespace

BOOST_AUTO_TEST_CASE(failures_throw_solver_error_naming_the_call) {
  const std::vector<double> grid{0.0, 0.25, 1.0, 2.0};
  const double x0[2] = {1.0, 0.0};
  for (Failure f : {Failure::kFatalRhs, Failure::kRecoverableRhs, Failure::kNonFiniteRhs,
                    Failure::kThrowingRhs, Failure::kFatalQuad, Failure::kFatalAtStart,
                    Failure::kRecoverableAtStart}) {
    Failing sys(f);
    ilc::CvodesPlant plant(2, 1, ilc::SolverOptions{});  // default max_steps = 200000
    int samples = 0;
    bool threw = false;
    try {
      plant.integrate(sys, x0, grid, [&](int, double, const double*, const double*) { ++samples; });
    } catch (const ilc::SolverError& e) {
      threw = true;
      const std::string msg = e.what();
      BOOST_TEST_MESSAGE(name(f) << ": SolverError \"" << msg << "\"");
      // The failing call is CVode itself (the stepping call), named as a word. A system that
      // only ever returns recoverable errors (or NaN) need not make CVode fail: CVODES can creep
      // towards the failure point with ever smaller successful steps, and then it is the
      // plant's own step limit that stops it, which must say so (max_steps).
      const bool names_call = msg.find(" CVode ") != std::string::npos;
      const bool names_limit = msg.find("CVODES") != std::string::npos &&
                               msg.find("max_steps") != std::string::npos;
      const bool may_creep = f == Failure::kRecoverableRhs || f == Failure::kNonFiniteRhs;
      BOOST_CHECK_MESSAGE(names_call || (may_creep && names_limit),
                          name(f) << ": message names neither the CVode call nor the step limit: "
                                  << msg);
    } catch (const std::exception& e) {
      BOOST_ERROR(name(f) << ": threw a non-SolverError: " << e.what());
      threw = true;
    }
    BOOST_CHECK_MESSAGE(threw, name(f) << ": integrate() returned normally after " << samples
                                       << " samples");
    // Grid points before the failure (t <= 0.5) were still delivered, none after it.
    if (f != Failure::kFatalAtStart && f != Failure::kRecoverableAtStart)
      BOOST_CHECK_MESSAGE(samples >= 2 && samples < static_cast<int>(grid.size()),
                          name(f) << ": " << samples << " samples before the failure");
  }
}

BOOST_AUTO_TEST_CASE(bad_arguments_throw_solver_error) {
  Oscillator osc(0.1, 1.0);
  const double x0[2] = {1.0, 0.0};
  auto ignore = [](int, double, const double*, const double*) {};
  ilc::CvodesPlant wrong_dims(3, 3, ilc::SolverOptions{});
  BOOST_CHECK_THROW(wrong_dims.integrate(osc, x0, {0.0, 1.0}, ignore), ilc::SolverError);
  ilc::CvodesPlant wrong_quad(2, 1, ilc::SolverOptions{});
  BOOST_CHECK_THROW(wrong_quad.integrate(osc, x0, {0.0, 1.0}, ignore), ilc::SolverError);
  ilc::CvodesPlant plant(2, 3, ilc::SolverOptions{});
  BOOST_CHECK_THROW(plant.integrate(osc, x0, {0.0}, ignore), ilc::SolverError);
}

// RK4 (the comparison plant of bench/peers) on the oscillator: fourth order. Its global error at
// t = 4 against the exact solution falls by 2^4 = 16 when the step halves; between 1/40 and
// 1/80 s the ratio is measured 15.9-16.1, so [14, 18] checks the order and tolerates the
// pre-asymptotic part. The quadratures are integrated on the same stages: the same order. Steps
// and evaluations are counted exactly: 4 evaluations per step.
BOOST_AUTO_TEST_CASE(rk4_plant_is_fourth_order) {
  Oscillator osc(0.1, 3.0);
  std::vector<double> grid;
  for (int i = 0; i <= 40; ++i) grid.push_back(0.1 * i);
  const std::vector<double> x0{1.0, -0.5};
  double ex[2], eq[3];
  osc.exact(0.0, 1.0, -0.5, 4.0, ex, eq);
  double err[2];
  for (int r = 0; r < 2; ++r) {
    ilc::SolverOptions o;
    o.method = ilc::SolverOptions::Method::kRk4;
    o.rk4_step = r == 0 ? 0.1 / 4 : 0.1 / 8;
    ilc::Rk4Plant plant(2, 3, o);
    const auto out = run(plant, osc, x0, grid);
    BOOST_REQUIRE_EQUAL(out.size(), grid.size());
    BOOST_TEST(out.back().t == 4.0);
    BOOST_REQUIRE_EQUAL(out.back().q.size(), 3u);
    err[r] = std::max({std::abs(out.back().x[0] - ex[0]), std::abs(out.back().x[1] - ex[1]),
                       std::abs(out.back().q[0] - eq[0]), std::abs(out.back().q[1] - eq[1])});
    const long steps = 40L * (r == 0 ? 4 : 8);
    BOOST_TEST(plant.stats().steps == steps);
    BOOST_TEST(plant.stats().rhs_evals == 4 * steps);
  }
  BOOST_TEST(err[0] / err[1] > 14.0);
  BOOST_TEST(err[0] / err[1] < 18.0);
  BOOST_TEST(err[1] < 1e-6);
}

// A non-finite state is an error naming the time, as with CVODES.
BOOST_AUTO_TEST_CASE(rk4_plant_reports_blow_up) {
  Oscillator unstable(0.1, 3.0);
  ilc::SolverOptions o;
  o.method = ilc::SolverOptions::Method::kRk4;
  o.rk4_step = 2.0;  // w h = 6: far outside RK4's stability region
  ilc::Rk4Plant plant(2, 3, o);
  std::vector<double> grid;
  for (int i = 0; i <= 2000; ++i) grid.push_back(2.0 * i);
  BOOST_CHECK_EXCEPTION(run(plant, unstable, {1.0, 0.0}, grid), ilc::SolverError, [](const ilc::SolverError& e) {
    return std::string(e.what()).find("non-finite") != std::string::npos;
  });
}

// The between-grid sampler: called only at step ends strictly between grid points, in time
// order, with the solution there (against the exact one); never on a grid that is finer than
// the steps; and the RK4 plant calls it at its substeps inside each grid interval.
BOOST_AUTO_TEST_CASE(steps_between_grid_points_are_sampled_with_the_solution) {
  Oscillator osc(0.1, 20.0);  // 3.2 Hz: on a 0.5 s grid every step is shorter than the interval
  const std::vector<double> x0{1.0, 0.0};
  auto check = [&](ilc::Plant& plant, const std::vector<double>& grid, double tol, int& calls, double t_max = 1e9) {
    double last = grid.front();
    size_t g = 1;
    const ilc::Plant::StepSampler between = [&](double t, const double* x) {
      ++calls;
      BOOST_CHECK(t > last);  // in time order
      BOOST_CHECK(t <= t_max);
      last = t;
      while (g < grid.size() && grid[g] < t) ++g;
      BOOST_CHECK(g < grid.size() && t < grid[g] && t > grid[g - 1]);  // strictly between grid points
      double e[2], q[3];
      osc.exact(grid.front(), x0[0], x0[1], t, e, q);
      ILC_CHECK_ABS("x(" << t << ")", x[0], e[0], tol);
      ILC_CHECK_ABS("v(" << t << ")", x[1], e[1], 20.0 * tol);
    };
    plant.integrate(osc, x0.data(), grid, [](int, double, const double*, const double*) {}, true, &between);
  };
  std::vector<double> coarse;
  for (int i = 0; i <= 4; ++i) coarse.push_back(0.5 * i);
  ilc::CvodesPlant cv(2, 3, tight());
  int calls = 0;
  check(cv, coarse, kTolSolution, calls);
  BOOST_TEST(calls > 100);  // hundreds of steps, all inside the 4 intervals
  BOOST_TEST_MESSAGE("CVODES: " << calls << " step ends between 5 grid points, " << cv.stats().steps << " steps");
  // a grid finer than the steps: only the solver's short start-up steps (it begins at about
  // 1e-6 s and grows) are shorter than the 0.1 ms intervals
  std::vector<double> fine;
  for (int i = 0; i <= 20000; ++i) fine.push_back(2.0 * i / 20000);
  int fine_calls = 0;
  check(cv, fine, kTolSolution, fine_calls, 0.01);
  BOOST_TEST(fine_calls < calls / 20);
  BOOST_TEST_MESSAGE("CVODES on a 0.1 ms grid: " << fine_calls << " step ends between grid points, "
                                                   << cv.stats().steps << " steps");
  ilc::SolverOptions o;
  o.method = ilc::SolverOptions::Method::kRk4;
  o.rk4_step = 1e-3;
  ilc::Rk4Plant rk(2, 3, o);
  int rk_calls = 0;
  // RK4 at h = 1 ms on w = 20: global error about (T / h) (w h)^5 / 120 = 5e-8 (measured 1e-9)
  check(rk, coarse, 1e-7, rk_calls);
  BOOST_TEST(rk_calls == 4 * 499);  // 500 substeps per interval, the last one on the grid point
}
