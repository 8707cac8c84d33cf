#include "ilc/front/starting_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace ilc {
namespace {

// v rounded to two significant digits, so that the file reads as chosen, not computed.
double two_digits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", v);
  return std::strtod(text, nullptr);
}

// v to six significant digits: a sum of two-digit values without its rounding noise.
double six_digits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return std::strtod(text, nullptr);
}

// v > 0 rounded down to two significant digits: an amplitude stays within the bounds it was
// chosen under.
double two_digits_down(double v) {
  const double r = two_digits(v);
  return r <= v ? r : two_digits(r - std::pow(10.0, std::floor(std::log10(r)) - 1));  // again: no noise
}

// The smallest of 1, 2, 5 x 10^k at least v.
double round_up(double v) {
  double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double f : {1.0, 2.0, 5.0, 10.0})
    if (f * p >= v) return f * p;
  return 10 * p;
}

JointReference cosine(double offset, double amplitude, double omega) {
  JointReference r;
  r.kind = JointReference::Kind::kSinusoid;
  r.offset = two_digits(offset);
  r.amplitude = two_digits_down(amplitude);
  r.omega = omega;
  return r;
}

// The references and the initial states about them, per joint, from the joint's limits.
void choose_references(const ChainSpec& chain, Scenario& s) {
  const int n = chain.dof();
  const double omega = two_digits(2 * M_PI / s.time.T * 1.5);  // 1.5 periods in the trial
  const double omega2 = two_digits(2 * omega);
  ReferenceSet a, b;
  for (const JointSpec& j : chain.joints) {
    const bool prismatic = j.type == JointType::prismatic;
    const bool bounded = std::isfinite(j.lower) && std::isfinite(j.upper);
    const double middle = bounded ? 0.5 * (j.lower + j.upper) : 0.0;
    double amplitude = std::min(bounded ? 0.25 * (j.upper - j.lower) / 2 : 0.5, prismatic ? 0.05 : 0.5);
    double second = 0.6 * amplitude;  // at twice the frequency
    if (std::isfinite(j.velocity)) {
      amplitude = std::min(amplitude, 0.5 * j.velocity / omega);
      second = std::min(second, 0.5 * j.velocity / omega2);
    }
    a.push_back(cosine(middle, amplitude, omega));
    b.push_back(cosine(middle, second, omega2));
  }
  s.references.kind = ReferenceSchedule::Kind::kAlternating;
  s.references.sets = {a, b};
  InitialStateSpec& I = s.initial_state;
  I.q_base.resize(n);
  I.q_spread.resize(n);
  I.dq_base = Vec::Constant(n, -0.025);
  I.dq_spread = Vec::Constant(n, 0.05);
  for (int j = 0; j < n; ++j) {
    const double spread = chain.joints[static_cast<size_t>(j)].type == JointType::prismatic ? 0.005 : 0.05;
    I.q_spread[j] = spread;
    I.q_base[j] = six_digits(a[static_cast<size_t>(j)].offset + a[static_cast<size_t>(j)].amplitude - spread / 2);
  }
}

// The disturbance from the gravity loads at q_d(0), and the projection bounds from the arm.
void choose_disturbance_and_bounds(const ChainSpec& chain, Scenario& s) {
  const auto arm = make_arm(s.arm);
  const int n = arm->dof();
  Vec G(n);
  arm->gravity(s.initial_state.q_base, G);
  s.disturbance.joints.clear();
  s.disturbance.bound.resize(n);
  for (int j = 0; j < n; ++j) {
    const double effort = chain.joints[static_cast<size_t>(j)].effort;
    const double floor = std::isfinite(effort) ? 0.01 * effort : 0.01;
    const double amplitude = two_digits(std::max(0.03 * std::abs(G[j]), floor));
    s.disturbance.joints.push_back({amplitude, 1.0, 0.0, j % 2 == 1});
    s.disturbance.bound[j] = amplitude;
  }
  Gains& g = s.controller.gains;
  g.thetabar = round_up(2 * arm->theta().cwiseAbs().maxCoeff());
  g.dbar = round_up(2 * s.disturbance.bound.maxCoeff());
}

void choose_tuning(tuner::TuningSpec& T) {
  T.parameters = {{"mu", 0.5, 500}, {"gamma1", 0.01, 1000}, {"gamma2", 0.01, 1000}, {"alpha", 0.5, 50},
                  {"phi", 1e-6, 0.01}};
  T.max_evals = 40 * static_cast<int>(T.parameters.size());
  T.draws = 2;
  T.holdout_draws = 4;
}

}  // namespace

ScenarioFile starting_scenario(const std::string& urdf_file, const std::string& base_link,
                               const std::string& tip_link, const std::string& name) {
  ScenarioFile f = paper_scenario_file();  // the paper's gains, time, solver and run
  Scenario& s = f.scenario;
  s.name = name;
  s.limits = {};
  s.arm = ArmSpec{};
  s.arm.type = ArmType::kUrdf;
  s.arm.urdf_file = urdf_file;
  s.arm.base_link = base_link;
  s.arm.tip_link = tip_link;
  s.arm.chain = std::make_shared<const ChainSpec>(load_urdf_chain(urdf_file, base_link, tip_link));
  const ChainSpec& chain = *s.arm.chain;
  s.arm.gravity = chain.gravity;
  choose_references(chain, s);
  choose_disturbance_and_bounds(chain, s);
  choose_tuning(f.tuning);
  f.identification = {};
  return f;
}

}  // namespace ilc
