#include "ilc/opt/search.hpp"

#include <nlopt.hpp>

#include <cmath>

namespace ilc::opt {
namespace {

struct Context {
  const std::function<double(const Vec&)>* f;
  SearchResult* best;
  Vec x;
};

double call(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* c = static_cast<Context*>(data);
  c->x = Eigen::Map<const Vec>(x, static_cast<Eigen::Index>(n));
  const double v = (*c->f)(c->x);
  ++c->best->evaluations;
  if (v < c->best->f || c->best->x.size() == 0) {
    c->best->f = v;
    c->best->x = c->x;
  }
  return std::isfinite(v) ? v : HUGE_VAL;  // a failed candidate is the worst possible value
}

std::string reason(nlopt::result r) {
  switch (r) {
    case nlopt::STOPVAL_REACHED: return "reached the target value";
    case nlopt::FTOL_REACHED: return "function tolerance reached";
    case nlopt::XTOL_REACHED: return "step tolerance reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time budget used";
    default: return "converged";
  }
}

}  // namespace

SearchResult minimize(const std::function<double(const Vec&)>& f, const Vec& lower,
                      const Vec& upper, const Vec& x0, const SearchOptions& o) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(o.algorithm.c_str());
  if (static_cast<int>(a) < 0)
    throw InputError("--algorithm " + o.algorithm + ": not an NLopt algorithm (e.g. LN_SBPLX, GN_ISRES)");
  const auto n = static_cast<unsigned>(x0.size());
  if (lower.size() != x0.size() || upper.size() != x0.size() || !(lower.array() <= upper.array()).all())
    throw InputError("search bounds: lower and upper must match x0 in size, with lower <= upper");
  nlopt::opt opt(static_cast<nlopt::algorithm>(a), n);
  opt.set_lower_bounds(std::vector<double>(lower.data(), lower.data() + n));
  opt.set_upper_bounds(std::vector<double>(upper.data(), upper.data() + n));
  opt.set_maxeval(o.max_evaluations);
  if (o.max_seconds > 0) opt.set_maxtime(o.max_seconds);
  opt.set_stopval(o.stop_at);
  nlopt::srand(o.seed);
  SearchResult best;
  Context ctx{&f, &best, Vec(x0.size())};
  opt.set_min_objective(&call, &ctx);
  std::vector<double> x(x0.data(), x0.data() + n);
  double fx = 0;
  try {
    best.stop_reason = reason(opt.optimize(x, fx));
  } catch (const nlopt::roundoff_limited&) {
    best.stop_reason = "stopped by roundoff";
  } catch (const nlopt::forced_stop&) {
    best.stop_reason = "forced stop";
  }
  return best;
}

}  // namespace ilc::opt
