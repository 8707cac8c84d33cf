#include "ilc/tuner/tune.hpp"

#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "ilc/core/interrupt.hpp"
#include "ilc/io/csv.hpp"
#include "ilc/opt/search.hpp"

namespace ilc::tuner {
namespace {

using Clock = std::chrono::steady_clock;

std::string num_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::vector<std::string> parameter_names(const TuningSpec& spec) {
  std::vector<std::string> p;
  for (const auto& t : spec.parameters) p.push_back(t.name);
  return p;
}

// What the search sees: log10 of the objective (the errors span decades), the limits as
// constraints; a failed candidate has a non-finite f.
opt::Evaluation as_search(const Scenario& s, const CandidateResult& r) {
  opt::Evaluation e;
  e.f = r.status == CandidateResult::Status::kFailed ? std::nan("")
                                                      : std::log10(std::max(r.objective, 1e-300));
  e.g = constraints(s.limits, r);
  return e;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec& a, const Vec& b) {
  return a.size() == b.size() && (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

// The figures of two evaluations, bit for bit (their wall times and reasons aside).
bool same_figures(const CandidateResult& a, const CandidateResult& b) {
  bool same = a.status == b.status && same_bits(a.objective, b.objective) && same_bits(a.peak_torque, b.peak_torque) &&
              same_bits(a.torque_rate, b.torque_rate) && same_bits(a.torque_rms, b.torque_rms) &&
              a.per_draw.size() == b.per_draw.size();
  for (size_t d = 0; same && d < a.per_draw.size(); ++d) same = same_bits(a.per_draw[d], b.per_draw[d]);
  return same;
}

// The stages whose figures summary.json reports run as ilc simulate does (with the quadratures),
// so that `ilc simulate tuned.yaml` reproduces them bit for bit; the search runs without.
bool reported(const std::string& stage) { return stage == "final" || stage.rfind("holdout", 0) == 0; }

bool is_repeat(const HistoryRow& h) { return h.result.reason.rfind("repeat of evaluation ", 0) == 0; }

// Every evaluation of the run goes through here, numbered: replayed from history.csv on
// --resume (checked to be the same point), reused when the same point was already evaluated
// at the same tolerance and draws, else simulated; each is reported to the observer.
class Evaluator {
 public:
  Evaluator(const Scenario& s, const TuningSpec& t, const TuneOptions& o, const std::vector<HistoryRow>& replay,
            TuneObserver* observer, TuneResult& res)
      : s_(s), t_(t), o_(o), replay_(replay), observer_(observer), res_(res), start_(Clock::now()) {}

  std::string stage = "start";

  CandidateResult operator()(const Scenario& sc, const Vec& x, const DrawSet& set, double* search_value) {
    HistoryRow row;
    row.eval = ++count_;
    row.stage = stage;
    row.rtol = sc.solver.rtol;
    row.atol = sc.solver.atol;
    row.x = x;
    std::string key = num_text(row.rtol) + "," + num_text(row.atol) + "," + std::to_string(set.first_seed) +
                      "," + std::to_string(set.count) + (set.scenario_draws_first ? "s" : "h") +
                      (reported(stage) ? "q" : "");  // with the quadratures: another result
    for (Eigen::Index i = 0; i < x.size(); ++i) key += "," + num_text(x[i]);
    const size_t r = static_cast<size_t>(count_ - 1);
    const auto seen = memo_.find(key);
    CandidateResult result;
    if (r < replay_.size()) {
      const HistoryRow& h = replay_[r];
      if (h.stage != row.stage || h.rtol != row.rtol || h.atol != row.atol || h.x != row.x)
        throw InputError("--resume: evaluation " + std::to_string(count_) + " of history.csv (stage " + h.stage +
                         ") is not the point this run evaluates (stage " + row.stage +
                         "): the interrupted run was made with another setup or stopped on wall time");
      // A repeat is a repeat of what the run met before, with its figures; nothing else is one.
      const bool repeat_ok =
          seen == memo_.end() ? !is_repeat(h)
                              : h.result.reason == "repeat of evaluation " + std::to_string(seen->second.first) &&
                                    same_figures(h.result, seen->second.second);
      if (!repeat_ok)
        throw InputError("--resume: history.csv evaluation " + std::to_string(count_) +
                         " does not follow from the evaluations before it (a repeat of an earlier point must "
                         "say so and give its figures): it was edited, so the run cannot be resumed");
    }
    if (seen != memo_.end()) {  // the same point, tolerance and draws: the same result
      result = seen->second.second;
      row.result = result;
      row.result.wall_seconds = 0.0;
      row.result.reason = "repeat of evaluation " + std::to_string(seen->second.first);
      ++res_.reused;
    } else {
      if (r >= replay_.size()) {
        throw_if_interrupted();
        const double el = std::chrono::duration<double>(Clock::now() - start_).count();
        if (t_.max_seconds > 0 && el > t_.max_seconds)
          throw TimeLimitReached("tuning.max_seconds = " + short_num(t_.max_seconds) + " s passed after " +
                                 std::to_string(count_ - 1) + " evaluations (" + std::to_string(simulated_) +
                                 " simulated in this invocation)");
      }
      result = r < replay_.size() ? replay_[r].result : evaluate_candidate(sc, t_, set, o_.threads, reported(stage));
      row.result = result;
      if (r >= replay_.size()) {
        ++simulated_;
        sim_seconds_ += result.wall_seconds;
      }
      count_done(set);
      memo_.emplace(key, std::make_pair(count_, result));
    }
    row.search_value = opt::penalized(as_search(s_, result), kInfeasibleSearchBase);
    if (r < replay_.size() && !same_bits(row.search_value, replay_[r].search_value))
      throw InputError("--resume: history.csv evaluation " + std::to_string(count_) +
                       ": its search_value does not follow from its objective, status and limits: it was edited, "
                       "so the run cannot be resumed");
    if (search_value) *search_value = row.search_value;
    ++res_.evaluations;
    if (row.result.status == CandidateResult::Status::kFailed) ++res_.failed;
    if (row.result.status == CandidateResult::Status::kInfeasible) ++res_.infeasible;
    if (stage == "start" || stage == "global" || stage == "local") {
      ++res_.search_evaluations;
      if (row.search_value < best_) best_ = row.search_value;
      res_.best_so_far.emplace_back(count_, best_);
      count_tried(x);
    }
    if (observer_) {
      TuneProgress p;
      p.replayed = r < replay_.size();
      p.search_evaluations = std::max(0, res_.search_evaluations - 1);  // the start is not the search's
      p.search_budget = t_.max_evals;
      p.remaining_evaluations = std::max(0, t_.max_evals - p.search_evaluations) + polish_left_ + after_left_;
      p.best_search_value = best_;
      p.simulated = simulated_;
      p.simulated_seconds = sim_seconds_;
      p.elapsed_seconds = std::chrono::duration<double>(Clock::now() - start_).count();
      observer_->evaluated(row, p);
    }
    return result;
  }

  // A polish of `budget` evaluations begins (a tolerance check moved the objective).
  void polish(int budget) { polish_left_ = budget; }

 private:
  // What is left after the search, in training evaluations: the tolerance check's tighter run,
  // the start at the final tolerance, and the two held-out runs (holdout / training draws each).
  void count_done(const DrawSet& set) {
    if (stage == "polish") polish_left_ = std::max(0, polish_left_ - 1);
    if (stage == "check" || stage == "final" || stage.rfind("holdout", 0) == 0)
      after_left_ = std::max(0.0, after_left_ - static_cast<double>(set.count) / t_.draws);
  }

  // The distinct values of each gain the search has tried (how finely it resolved each).
  void count_tried(const Vec& x) {
    tried_.resize(static_cast<size_t>(x.size()));
    res_.distinct_values.resize(tried_.size());
    for (size_t i = 0; i < tried_.size(); ++i) {
      tried_[i].insert(x[static_cast<Eigen::Index>(i)]);
      res_.distinct_values[i] = static_cast<int>(tried_[i].size());
    }
  }

  const Scenario& s_;
  const TuningSpec& t_;
  const TuneOptions& o_;
  const std::vector<HistoryRow>& replay_;
  TuneObserver* observer_;
  TuneResult& res_;
  Clock::time_point start_;
  std::vector<std::set<double>> tried_;
  int polish_left_ = 0;
  double after_left_ = 2.0 + 2.0 * t_.holdout_draws / t_.draws;
  std::map<std::string, std::pair<int, CandidateResult>> memo_;  // key -> (first evaluation, result)
  int count_ = 0, simulated_ = 0;
  double sim_seconds_ = 0.0, best_ = HUGE_VAL;
};

Scenario with_tolerance(const Scenario& s, double rtol, double atol) {
  Scenario c = s;
  c.solver.rtol = rtol;
  c.solver.atol = atol;
  return c;
}

// A resumed run re-derives what its result rests on. Every row's search value must follow from
// its figures (the replay checks that, and that repeats are what they say); the best evaluation
// so far, the last one, and every one the summary reports (tolerance checks, final, held-out)
// are simulated again and must give the same figures, bit for bit (runs are deterministic; an
// edited row that kept its checksum, or a history written by another build, does not).
void recheck_history(const Scenario& s, const TuningSpec& t, const std::vector<HistoryRow>& rows, const DrawSet& train,
                     const DrawSet& hold, const TuneOptions& o, TuneObserver* observer) {
  const HistoryRow *best = nullptr, *last = nullptr;
  double best_value = HUGE_VAL;
  for (const HistoryRow& r : rows) {
    if (is_repeat(r)) continue;  // checked against the row it repeats during the replay
    const double v = opt::penalized(as_search(s, r.result), kInfeasibleSearchBase);
    if (!best || v < best_value) {
      best = &r;
      best_value = v;
    }
    last = &r;
  }
  // ... and every row whose figures the summary reports as they are: the tolerance checks, the
  // final figures and the held-out ones.
  std::vector<const HistoryRow*> picks;
  const auto add = [&](const HistoryRow* r) {
    if (r && std::find(picks.begin(), picks.end(), r) == picks.end()) picks.push_back(r);
  };
  add(best);
  add(last);
  for (const HistoryRow& r : rows)
    if (!is_repeat(r) && (r.stage == "check" || r.stage == "final" || r.stage.rfind("holdout", 0) == 0)) add(&r);
  for (const HistoryRow* pick : picks) {
    if (observer) observer->rechecking(*pick, pick == best ? "the best so far" : pick == last ? "the last" : pick->stage);
    const bool held_out = pick->stage.rfind("holdout", 0) == 0;
    const Scenario c = with_tolerance(with_gains(s, t, pick->x), pick->rtol, pick->atol);
    const CandidateResult now = evaluate_candidate(c, t, held_out ? hold : train, o.threads, reported(pick->stage));
    const CandidateResult& was = pick->result;
    if (!same_figures(now, was))
      throw InputError("--resume: history.csv evaluation " + std::to_string(pick->eval) + " (" + pick->stage +
                       "), simulated again, gives objective " + num_text(now.objective) + " (" +
                       to_string(now.status) + ") where the row says " + num_text(was.objective) + " (" +
                       to_string(was.status) +
                       "): the history was edited or written by another build of ilc, so it cannot be resumed");
  }
}

std::string local_algorithm(const std::string& a) {
  const auto plus = a.find('+');
  if (plus != std::string::npos) return a.substr(plus + 1);
  return a[0] == 'L' ? a : "LN_SBPLX";
}

}  // namespace

void TuneOptions::validate() const {
  if (threads < 0) throw InputError("--threads " + std::to_string(threads) + ": must be >= 0 (0: all cores)");
}

void check_setup(const Scenario& s, const TuningSpec& t) {
  if (t.parameters.empty())
    throw InputError("scenario: tuning.parameters: missing: the scenario names no gains to tune "
                     "(see examples/paper_2link/scenario.yaml, section tuning)");
  validate(s);
  validate(t, s);
  if (s.solver.method != SolverOptions::Method::kBdf)
    throw InputError("scenario: solver.method = rk4: ilc tune needs the error-controlled plant (bdf) for its "
                     "tolerance check; rk4 is for comparisons (bench/peers)");
  opt::check_algorithm(t.algorithm, "tuning.algorithm (--algorithm)");
  const Vec x0 = gains_of(s, t);
  for (size_t i = 0; i < t.parameters.size(); ++i) {
    const TunedParameter& p = t.parameters[i];
    const double v = x0[static_cast<Eigen::Index>(i)];
    if (!(v >= p.lower && v <= p.upper))
      throw InputError("scenario: controller." + p.name + " = " + num_text(v) +
                       ": is the tuner's starting point and must lie within tuning.parameters." + p.name +
                       " [" + num_text(p.lower) + ", " + num_text(p.upper) + "]");
  }
}

TuneSetup setup_of(const Scenario& s, const TuningSpec& t) {
  TuneSetup c{s, t};
  c.scenario.store.clear();
  c.tuning.max_seconds = 0.0;  // only stops a run (resumable): no part of what the result depends on
  return c;
}

TuneResult tune(const Scenario& s_in, const TuningSpec& t, const TuneOptions& o,
                const std::vector<HistoryRow>& replay, TuneObserver* observer) {
  const auto t0 = Clock::now();
  o.validate();
  check_setup(s_in, t);
  Scenario s = s_in;
  s.store.clear();
  const auto names = parameter_names(t);
  const DrawSet train{s.seed, t.draws, true};
  const DrawSet hold{s.seed + static_cast<std::uint64_t>(t.draws), t.holdout_draws, false};
  if (!replay.empty()) recheck_history(s, t, replay, train, hold, o, observer);

  TuneResult res;
  res.training = train;
  res.holdout = hold;
  Evaluator eval(s, t, o, replay, observer, res);
  const int np = static_cast<int>(names.size());
  Vec lower(np), upper(np);
  std::vector<bool> log_scale;
  for (int i = 0; i < np; ++i) {
    lower[i] = t.parameters[static_cast<size_t>(i)].lower;
    upper[i] = t.parameters[static_cast<size_t>(i)].upper;
    log_scale.push_back(t.parameters[static_cast<size_t>(i)].log_scale);
  }
  res.start_x = gains_of(s, t);

  // The scenario's own gains first, whatever the algorithm: the baseline of every factor.
  Scenario cur = s;
  eval.stage = "start";
  eval(with_gains(cur, t, res.start_x), res.start_x, train, nullptr);

  auto search = [&](const std::string& algorithm, int budget, const Vec& x0) {
    opt::SearchOptions so;
    so.algorithm = algorithm;
    so.max_evaluations = budget;
    so.local_fraction = t.local_fraction;
    so.max_seconds = 0.0;  // a wall-time limit stops the whole run (Evaluator), never the search alone
    so.seed = s.seed;
    so.log_scale = log_scale;
    so.xtol_abs = 1e-4;  // gains to 0.01% on a log scale, 1e-4 of the range on a linear one
    so.infeasible_base = kInfeasibleSearchBase;
    so.on_stage = [&](const std::string& st) {
      if (eval.stage != "check" && eval.stage != "polish") eval.stage = st;
    };
    auto f = [&](const Vec& x) {
      double v = 0;
      const CandidateResult r = eval(with_gains(cur, t, x), x, train, &v);
      return as_search(s, r);
    };
    return opt::minimize(f, num_constraints(s.limits), lower, upper, x0, so);
  };
  eval.stage = "global";
  opt::SearchResult best = search(t.algorithm, t.max_evals, res.start_x);
  res.stop_reason = best.stop_reason;

  // Integration error must not be what the search exploits: re-evaluate the best point ten
  // times tighter; if the objective moves by more than 5%, tighten and polish again.
  for (int round = 0; round < 4; ++round) {
    ToleranceCheck c;
    c.rtol = cur.solver.rtol;
    c.rtol_check = c.rtol / 10;
    c.atol_check = cur.solver.atol / 10;
    eval.stage = "check";
    const Scenario tight = with_tolerance(cur, cur.solver.rtol / 10, cur.solver.atol / 10);
    const CandidateResult at = eval(with_gains(cur, t, best.x), best.x, train, nullptr);
    if (at.status == CandidateResult::Status::kFailed) break;  // nothing to check: no point ran
    const CandidateResult ck = eval(with_gains(tight, t, best.x), best.x, train, nullptr);
    c.objective = at.objective;
    c.objective_check = ck.objective;
    c.change = std::abs(ck.objective - at.objective) / at.objective;
    c.status_changed = ck.status != at.status;  // e.g. within the limits only at the looser tolerance
    c.passed = std::isfinite(c.change) && c.change <= kToleranceCheckChange && !c.status_changed;
    res.checks.push_back(c);
    if (c.passed || round == 3 || c.rtol_check < 1e-12) break;
    if (observer) observer->polishing(c, ck.status);
    cur = tight;
    eval.stage = "polish";
    const int budget = std::max(10, static_cast<int>(std::lround(t.max_evals * t.local_fraction / 2)));
    eval.polish(budget);
    best = search(local_algorithm(t.algorithm), budget, best.x);  // starts at best.x: never worse
  }

  res.best_x = best.x;
  // The results reported, and tuned.yaml, use the check's tolerance: the objective agreed there,
  // but the per-joint errors converge later (at the paper run's tuned gains, max|q~_1| moves by
  // 62% from rtol 1e-7 to 1e-10, and by 0.4% from 1e-8).
  if (!res.checks.empty()) cur = with_tolerance(cur, res.checks.back().rtol_check, res.checks.back().atol_check);
  eval.stage = "final";
  res.best = eval(with_gains(cur, t, best.x), best.x, train, nullptr);
  res.start = eval(with_gains(cur, t, res.start_x), res.start_x, train, nullptr);
  res.feasible = res.best.status == CandidateResult::Status::kOk;
  if (hold.count > 0) {
    eval.stage = "holdout-start";
    res.holdout_start = eval(with_gains(cur, t, res.start_x), res.start_x, hold, nullptr);
    eval.stage = "holdout-tuned";
    res.holdout_best = eval(with_gains(cur, t, best.x), best.x, hold, nullptr);
  }

  res.tuned = with_gains(cur, t, best.x);
  res.tuned.seed = hold.first_seed;  // `ilc verify tuned.yaml --draws H` checks the held-out draws
  res.tuned.draws.clear();
  res.tuned.disturbance_shapes.clear();
  res.tuned.store = s_in.store;
  res.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  return res;
}

}  // namespace ilc::tuner
