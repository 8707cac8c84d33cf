// The cost of forward sensitivities, and of the two identification methods, on the synthetic
// experiment of `ilc identify` (the paper's arm, a 10 s excitation sampled every 2 ms, PD law):
// one plant run without sensitivities, with theta's (3) and with all of p = [theta, kp, kd] (7),
// closed loop and open loop (measured torque, 0.5 s segments); then least squares and output
// error. Medians of R runs, all from one invocation (compare figures within a run only).
//   build/bench/bench_identify [R=9]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "ilc/identify/estimate.hpp"
#include "ilc/identify/excitation.hpp"
#include "ilc/identify/synthetic.hpp"
#include "ilc/model/planar_2link.hpp"
#include "median.hpp"

using namespace ilc;
using namespace ilc::identify;

namespace {

double time_median(int R, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < R; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return median(t);
}

// One plant run of ArmOde over the record's times with the given sensitivities.
void plant_run(const Manipulator& arm, const Measurement& m, const OutputErrorOptions& o, bool closed,
               ArmOde::Sensitivities sens) {
  const int n = arm.dof();
  SampledSignal ff;
  if (!closed) {
    ff.dt = m.t[1] - m.t[0];
    ff.values = m.tau;
  }
  ArmOde ode(arm, arm.theta(), closed ? o.pd.kp : Vec::Zero(n), closed ? o.pd.kd : Vec::Zero(n),
             closed ? o.reference : ArmOde::Reference(), ff, sens);
  CvodesPlant plant(2 * n, 0, o.solver, ode.sens_dim());
  const int ns = ode.sens_dim();
  const double horizon = closed ? m.t.back() : 0.5;  // open loop: one segment
  std::vector<double> grid;
  for (double t : m.t)
    if (t <= horizon) grid.push_back(t);
  Vec x0 = o.x0;  // closed loop: the excitation's start; open loop: the same true state
  if (ns == 0) {
    plant.integrate(ode, x0.data(), grid, [](int, double, const double*, const double*) {});
  } else {
    const Vec p = ode.params();
    std::vector<double> pbar(p.data(), p.data() + ns);
    plant.integrate_sens(ode, x0.data(), grid, pbar, [](int, double, const double*, const double*) {});
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int R = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  const Planar2Link arm{Planar2LinkParams{}};
  ExcitationSpec es;
  es.q_min = Vec::Constant(2, -1.5);
  es.q_max = Vec::Constant(2, 1.5);
  es.dq_max = Vec::Constant(2, 3.0);
  const ExcitationDesign d = design_excitation(arm, es);
  SyntheticSpec ss;
  ss.pd.kp = Vec::Constant(2, 400.0);
  ss.pd.kd = Vec::Constant(2, 40.0);
  const SyntheticData data = simulate_excitation(arm, arm.theta(), d.excitation, ss);
  OutputErrorOptions o;
  o.pd = ss.pd;
  o.reference = tracking(d.excitation);
  o.x0 = data.x0;
  std::printf("synthetic record: %d samples over %.1f s; plant rtol %.0e, atol %.0e; medians of %d runs\n\n",
              data.measured.samples(), data.measured.t.back(), o.solver.rtol, o.solver.atol, R);
  std::printf("%-28s %12s %12s %12s %14s %14s\n", "plant run", "none [s]", "theta (3)", "all (7)", "ratio theta", "ratio all");
  for (bool closed : {true, false}) {
    double t[3];
    int i = 0;
    for (auto s : {ArmOde::Sensitivities::kNone, ArmOde::Sensitivities::kTheta, ArmOde::Sensitivities::kAll})
      t[i++] = time_median(R, [&] { plant_run(arm, data.measured, o, closed, s); });
    std::printf("%-28s %12.5f %12.5f %12.5f %14.2f %14.2f\n", closed ? "closed loop, 10 s" : "open loop, one 0.5 s segment",
                t[0], t[1], t[2], t[1] / t[0], t[2] / t[0]);
  }
  ss.q_noise = 1e-4;
  ss.tau_noise = 1e-2;
  const SyntheticData noisy = simulate_excitation(arm, arm.theta(), d.excitation, ss);
  LeastSquaresOptions lo;
  lo.filter.cutoff_hz = 5.0;
  Estimate ls, oe;
  const double tls = time_median(R, [&] { ls = least_squares(arm, noisy.measured, lo, Vec::Zero(3)); });
  const double toe = time_median(R, [&] { oe = output_error(arm, noisy.measured, o, ls.theta); });
  std::printf("\n%-16s %12s %12s %12s\n", "method", "wall [s]", "Ceres [s]", "iterations");
  std::printf("%-16s %12.4f %12.4f %12d\n", "least squares", tls, ls.seconds, ls.iterations);
  std::printf("%-16s %12.4f %12.4f %12d\n", "output error", toe, oe.seconds, oe.iterations);
  return 0;
}
