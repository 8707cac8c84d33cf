// The NLopt wrapper (opt/): known optima of synthetic functions, bounds, constraints (native and
// by penalty), log scale, the global+local pair, failed points, exceptions, bad names.
#define BOOST_TEST_MODULE search
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "ilc/opt/search.hpp"

using ilc::Vec;
using ilc::opt::Evaluation;
using ilc::opt::SearchOptions;
using ilc::opt::minimize;

namespace {

Vec v2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

// Rosenbrock: minimum 0 at (1, 1).
double rosenbrock(const Vec& x) { return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2); }

}  // namespace

// Local algorithms from a start far from the optimum; the tolerance 1e-3 on x is what a
// derivative-free method with a 2000-evaluation budget reaches on Rosenbrock's valley with room
// to spare (measured: below 1e-5), and far below the distance of the start (2.2).
BOOST_AUTO_TEST_CASE(finds_the_rosenbrock_minimum) {
  for (const char* a : {"LN_SBPLX", "LN_BOBYQA", "LN_NELDERMEAD"}) {
    SearchOptions o;
    o.algorithm = a;
    o.max_evaluations = 2000;
    const auto r = minimize(rosenbrock, v2(-3, -3), v2(3, 3), v2(-1.2, 1.0), o);
    BOOST_TEST_INFO(a);
    BOOST_TEST(std::abs(r.x[0] - 1) < 1e-3);
    BOOST_TEST(std::abs(r.x[1] - 1) < 1e-3);
    BOOST_TEST(r.evaluations <= 2000);
  }
}

// Two wells: a local one around (3, 3) with f = 1, where a local search from (3.7, 3.9) ends, and
// the global one at (-3, -2) with f = 0. The global+local pairs land in the global well and
// polish it (5e-4 in x: the local stage's default tolerances on a quadratic bowl).
BOOST_AUTO_TEST_CASE(global_then_local_finds_the_global_minimum) {
  auto wells = [](const Vec& x) {
    const double a = std::pow(x[0] - 3, 2) + std::pow(x[1] - 3, 2) + 1;
    const double b = 2 * (std::pow(x[0] + 3, 2) + std::pow(x[1] + 2, 2));
    return std::min(a, b);
  };
  SearchOptions local;
  local.algorithm = "LN_SBPLX";
  const auto l = minimize(wells, v2(-5, -5), v2(5, 5), v2(3.7, 3.9), local);
  BOOST_TEST(std::abs(l.f - 1) < 1e-6);  // the local well: the global stage below is needed
  for (const char* a : {"GN_DIRECT_L+LN_SBPLX", "GN_CRS2_LM+LN_BOBYQA", "GN_ISRES+LN_SBPLX"}) {
    SearchOptions o;
    o.algorithm = a;
    o.max_evaluations = 600;
    int global = 0, loc = 0;
    o.on_stage = [&](const std::string& st) { (st == "global" ? global : loc)++; };
    const auto r = minimize(wells, v2(-5, -5), v2(5, 5), v2(3.7, 3.9), o);
    BOOST_TEST_INFO(a);
    BOOST_TEST(global == 1);
    BOOST_TEST(loc == 1);
    BOOST_TEST(r.evaluations <= 600);
    BOOST_TEST(r.f < 1e-6);
    BOOST_TEST((r.x - v2(-3, -2)).norm() < 5e-4);
  }
}

// The optimum lies outside the box: the search stops on its face, and no point it evaluates
// leaves the box.
BOOST_AUTO_TEST_CASE(respects_bounds) {
  for (const char* a : {"LN_SBPLX", "LN_COBYLA", "GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES"}) {
    bool outside = false;
    auto f = [&](const Vec& x) {
      if (x[0] < 0.5 || x[0] > 2 || x[1] < -1 || x[1] > 1) outside = true;
      return std::pow(x[0] - 5, 2) + std::pow(x[1], 2);
    };
    SearchOptions o;
    o.algorithm = a;
    o.max_evaluations = 800;
    const auto r = minimize(f, v2(0.5, -1), v2(2, 1), v2(1, 0.5), o);
    BOOST_TEST_INFO(a);
    BOOST_TEST(!outside);
    // On the face x0 = 2, at x1 = 0; ISRES, an evolution strategy, is given 0.15 in x1 (measured
    // 0.10 with this seed and budget), the others 1e-3.
    const double tol = std::string(a) == "GN_ISRES" ? 0.15 : 1e-3;
    BOOST_TEST(std::abs(r.x[0] - 2) < tol / 10);
    BOOST_TEST(std::abs(r.x[1]) < tol);
  }
}

// min (x-2)^2 + (y-2)^2 subject to x + y <= 2: the optimum (1, 1) lies on the constraint. COBYLA
// and ISRES take the constraint natively; SBPLX and BOBYQA through the penalty. The penalty's
// optimum is the same point (f is continuous there and infeasible points rank above every
// feasible one), so 2e-3 is the accuracy of the searches, not of the formulation.
BOOST_AUTO_TEST_CASE(respects_constraints) {
  for (const char* a : {"LN_COBYLA", "LN_SBPLX", "GN_ISRES", "GN_DIRECT_L+LN_SBPLX"}) {
    auto f = [&](const Vec& x) {
      Evaluation e;
      e.f = std::pow(x[0] - 2, 2) + std::pow(x[1] - 2, 2);
      e.g = Vec::Constant(1, x[0] + x[1] - 2);
      return e;
    };
    SearchOptions o;
    o.algorithm = a;
    o.max_evaluations = std::string(a) == "GN_ISRES" ? 6000 : 1500;
    o.infeasible_base = 100;
    const auto r = minimize(f, 1, v2(-3, -3), v2(3, 3), v2(-1, 0), o);
    BOOST_TEST_INFO(a);
    BOOST_TEST(r.feasible);
    BOOST_TEST(r.best.g[0] <= 0);
    BOOST_TEST(std::abs(r.x[0] - 1) < (std::string(a) == "GN_ISRES" ? 3e-2 : 2e-3));
    BOOST_TEST(std::abs(r.x[1] - 1) < (std::string(a) == "GN_ISRES" ? 3e-2 : 2e-3));
  }
}

// On a log scale the search sees log x: a minimum at x = 1e-4 in [1e-8, 1] is found to 0.1%
// relative, and the points evaluated stay positive and within the bounds.
BOOST_AUTO_TEST_CASE(log_scale) {
  bool bad = false;
  auto f = [&](const Vec& x) {
    if (!(x[0] >= 1e-8 && x[0] <= 1)) bad = true;
    return std::pow(std::log10(x[0]) + 4, 2);
  };
  SearchOptions o;
  o.algorithm = "LN_BOBYQA";
  o.max_evaluations = 200;
  o.log_scale = {true};
  const auto r = minimize(f, Vec::Constant(1, 1e-8), Vec::Constant(1, 1.0), Vec::Constant(1, 0.5), o);
  BOOST_TEST(!bad);
  BOOST_TEST(std::abs(r.x[0] / 1e-4 - 1) < 1e-3);
}

// A failed point (non-finite f) ranks below every infeasible one; the search goes on around it.
// The minimum, at 0.45, lies next to the region x > 0.5 where every evaluation fails.
BOOST_AUTO_TEST_CASE(failed_points_are_skipped) {
  int failed = 0;
  auto f = [&](const Vec& x) {
    Evaluation e;
    e.g = Vec::Constant(1, -1.0);
    if (x[0] > 0.5) {
      ++failed;
      e.f = std::nan("");
    } else {
      e.f = std::pow(x[0] - 0.45, 2);
    }
    return e;
  };
  SearchOptions o;
  o.algorithm = "GN_DIRECT_L+LN_SBPLX";
  o.max_evaluations = 300;
  const auto r = minimize(f, 1, Vec::Constant(1, -1.0), Vec::Constant(1, 1.0), Vec::Constant(1, 0.0), o);
  BOOST_TEST(failed >= 1);
  BOOST_TEST(r.feasible);
  BOOST_TEST(std::abs(r.x[0] - 0.45) < 1e-3);
  Evaluation e;
  e.f = std::nan("");
  Evaluation g;
  g.f = 0;
  g.g = Vec::Constant(1, 1e9);
  BOOST_TEST(ilc::opt::penalized(e, 1e3) > ilc::opt::penalized(g, 1e3));
}

BOOST_AUTO_TEST_CASE(exceptions_from_the_objective_propagate) {
  auto f = [](const Vec&) -> double { throw std::runtime_error("boom"); };
  SearchOptions o;
  BOOST_CHECK_EXCEPTION(minimize(f, v2(0, 0), v2(1, 1), v2(0.5, 0.5), o), std::runtime_error,
                        [](const std::runtime_error& e) { return std::string(e.what()) == "boom"; });
}

BOOST_AUTO_TEST_CASE(bad_names_are_refused) {
  for (const char* a : {"LN_NOPE", "LD_MMA", "GN_DIRECT_L+GN_CRS2_LM", "LN_SBPLX+LN_BOBYQA", "AUGLAG", ""}) {
    BOOST_TEST_INFO(a);
    BOOST_CHECK_THROW(ilc::opt::check_algorithm(a, "tuning.algorithm"), ilc::InputError);
  }
  try {
    ilc::opt::check_algorithm("LN_NOPE", "tuning.algorithm");
  } catch (const ilc::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("tuning.algorithm = LN_NOPE") != std::string::npos);
  }
  BOOST_CHECK_NO_THROW(ilc::opt::check_algorithm("GN_DIRECT_L+LN_SBPLX", "x"));
}
