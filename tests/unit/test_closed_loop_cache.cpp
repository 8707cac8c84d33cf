// ClosedLoop::evaluate caches what depends on t alone and the whole point for a repeated (t, x).
// A reused loop must give bit for bit what a fresh loop gives at every (t, x), whatever came
// before: repeated t with new states, repeated (t, x), and a new iteration (new initial state,
// reference and learned signals) at an old t.
#define BOOST_TEST_MODULE closed_loop_cache
#include <boost/test/unit_test.hpp>

#include <memory>
#include <random>

#include "ilc/control/closed_loop.hpp"
#include "ilc/model/planar_2link.hpp"

using namespace ilc;

namespace {

struct Case {
  IterationInputs in;
  LearnedSignals prev;
};

Case random_case(std::mt19937_64& gen, const ReferenceSchedule& sched, int k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  c.in.k = k;
  c.in.reference = &sched.set_for(k);
  c.in.q0 = Vec{{0.8 + 0.1 * u(gen), 0.82 + 0.1 * u(gen)}};
  c.in.dq0 = Vec{{0.05 + 0.05 * u(gen), 0.05 * u(gen)}};
  c.in.dist_scale = Vec{{u(gen), u(gen)}};
  c.prev = LearnedSignals(4.0, 400, 3, 2);
  for (int i = 0; i < c.prev.num_samples(); ++i)
    c.prev.set(i, Vec{{2 * u(gen) - 1, 2 * u(gen) - 1, 2 * u(gen) - 1}}, Vec{{u(gen), u(gen)}});
  c.prev.finish();
  return c;
}

void expect_same(const ClosedLoopPoint& a, const ClosedLoopPoint& b, int step) {
  const std::pair<const Vec*, const Vec*> vs[] = {
      {&a.ddq, &b.ddq}, {&a.qr, &b.qr}, {&a.s, &b.s}, {&a.s_phi, &b.s_phi}, {&a.theta, &b.theta},
      {&a.dhat, &b.dhat}, {&a.tau, &b.tau}, {&a.dist, &b.dist}, {&a.theta_prev, &b.theta_prev}};
  for (const auto& [x, y] : vs)
    BOOST_CHECK_MESSAGE((*x == *y), "step " << step << ": reused " << x->transpose() << " vs fresh "
                                            << y->transpose());
}

}  // namespace

BOOST_AUTO_TEST_CASE(reused_loop_equals_fresh_loop) {
  auto arm = std::make_shared<Planar2Link>(Planar2LinkParams{});
  const ReferenceSchedule sched = paper_reference_schedule();
  std::mt19937_64 gen(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Scheme scheme : {Scheme::kErrorTracking, Scheme::kInitialRectifying}) {
    ClosedLoop reused(arm, scheme, SchemeOptions{}, paper_disturbance(), 0.6);
    Case current = random_case(gen, sched, 0);
    reused.begin_iteration(current.in, current.prev);
    double t = 0.3;
    double x[4] = {0.85, 0.87, 0.06, 0.02};
    for (int step = 0; step < 2000; ++step) {
      const double r = u(gen);
      if (r < 0.05) {  // a new iteration; t is kept, so the t-only cache would be stale
        current = random_case(gen, sched, step);
        reused.begin_iteration(current.in, current.prev);
      } else if (r < 0.45) {
        t = 4.0 * u(gen);  // new t
      }                    // else: same t (Newton iterations, Jacobian columns, quadratures)
      if (u(gen) < 0.8)    // new state (else the exact same (t, x) again)
        for (double& xi : x) xi += 0.01 * (2 * u(gen) - 1);
      reused.evaluate(t, x);
      ClosedLoop fresh(arm, scheme, SchemeOptions{}, paper_disturbance(), 0.6);
      fresh.begin_iteration(current.in, current.prev);
      fresh.evaluate(t, x);
      expect_same(reused.point(), fresh.point(), step);
    }
  }
}
