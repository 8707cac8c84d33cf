// The tuner (tuner/): the tuning section's validation, the objective's definitions, common
// random numbers independent of the thread count, failed candidates recorded and skipped,
// history.csv round trips, and --resume reaching the uninterrupted run's result, in process and
// after a real SIGKILL of the ilc program.
#define BOOST_TEST_MODULE tune
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../app/cli_harness.hpp"
#include "ilc/io/checksum.hpp"
#include "ilc/front/scenario_file.hpp"
#include "ilc/front/tune_history.hpp"
#include "ilc/front/tune_run.hpp"

namespace fs = std::filesystem;
using namespace ilc;
using namespace ilc::tuner;

namespace {

std::string paper_with(const std::string& from, const std::string& to) {
  std::string y = paper_scenario_yaml();
  const size_t start = y.find(from);
  BOOST_REQUIRE_MESSAGE(start != std::string::npos, "no line " + from);
  return y.substr(0, start) + to + y.substr(y.find('\n', start));
}

void refused(const std::string& yaml, const std::string& message) {
  try {
    const Scenario s = parse_scenario(yaml, "test.yaml");
    BOOST_ERROR("accepted; expected: " + message);
  } catch (const InputError& e) {
    BOOST_TEST_INFO(e.what());
    BOOST_TEST(std::string(e.what()).find(message) != std::string::npos);
  }
}

// The paper scenario made small: 1 s trials, 3 iterations, a 2 ms grid, 2 + 2 draws. A candidate
// costs a few tens of milliseconds, and the search still has a landscape to climb.
ScenarioFile small() {
  ScenarioFile f = paper_scenario_file();
  Scenario& s = f.scenario;
  s.time.T = 1.0;
  s.time.t_h = 0.3;
  s.time.grid_step = 0.002;
  s.iterations = 3;
  s.store.clear();
  f.tuning.draws = 2;
  f.tuning.holdout_draws = 2;
  f.tuning.max_evals = 24;
  s.limits.torque = Vec::Constant(2, 100.0);
  validate(s);
  validate(f.tuning, s);
  return f;
}

using cli::TempDir;  // the app tests' temporary folder (tests/app/cli_harness.hpp)

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// history.csv without its wall_seconds column, which no two runs share, and the row checksums
// that cover it.
std::string without_wall_times(const std::string& history) {
  std::istringstream in(history);
  std::string out, line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) head.push_back(c);
  const size_t wall = static_cast<size_t>(std::find(head.begin(), head.end(), "wall_seconds") - head.begin());
  while (std::getline(in, line)) {
    std::string kept;
    size_t col = 0, p = 0;
    for (; col < head.size() - 2; ++col) {
      const size_t c = line.find(',', p);
      if (col != wall) kept += line.substr(p, c - p) + ",";
      p = c + 1;
    }
    const std::string rest = line.substr(p);  // reason,crc32
    out += kept + rest.substr(0, rest.rfind(',')) + "\n";
  }
  return out;
}

TuneRunOptions quiet(const std::string& out) {
  TuneRunOptions o;
  o.out = out;
  o.progress = false;
  o.plots = false;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(bad_tuning_sections_are_refused) {
  const std::string mu = "    mu:     {lower: 0.5, upper: 500}";
  refused(paper_with(mu, "    mu:     {lower: 600, upper: 500}"), "tuning.parameters.mu.lower = 600: must be <= upper");
  refused(paper_with(mu, "    mu:     {lower: 0, upper: 500}"), "tuning.parameters.mu.lower = 0: must be > 0 on a log scale");
  refused(paper_with(mu, "    mu:     {lower: -1, upper: 500, scale: linear}"),
          "tuning.parameters.mu.lower = -1: must be > 0");
  refused(paper_with(mu, "    nu:     {lower: 0.5, upper: 500}"), "tuning.parameters.nu: unknown key");
  refused(paper_with(mu, "    mu:     {lower: 0.5, upper: 500, scale: cubic}"),
          "tuning.parameters.mu.scale = 'cubic': must be one of linear, log");
  refused(paper_with(mu, "    mu:     {lower: 0.5, upper: .nan}"), "tuning.parameters.mu.upper = .nan: must be a finite number");
  refused(paper_with("  aggregate: mean", "  aggregate: median"), "tuning.aggregate = 'median'");
  refused(paper_with("  quantile: 0.9", "  quantile: 1.5"), "tuning.quantile = 1.5: must be in (0, 1]");
  refused(paper_with("  draws: 4", "  draws: 0"), "tuning.draws = 0: must be in 1..100000");
  refused(paper_with("  max_seconds: 0", "  run_seconds: 60"), "tuning.run_seconds: removed: a candidate now fails only by solver.max_steps");
  refused(paper_with("  torque: [23, 8.2]", "  torque: [23]"), "limits.torque has 1 entries: must have one per joint (2)");
  refused(paper_with("  torque: [23, 8.2]", "  torque: [23, -1]"), "limits.torque[1] = -1: must be > 0");
  refused(paper_with("  torque_rate: off", "  torque_rate: fast"), "limits.torque_rate");
  refused(paper_with("  parameters:", "  parameterz:"), "tuning.parameterz: unknown key");

  // The algorithm is an NLopt name, checked before anything runs.
  ScenarioFile f = small();
  Scenario& s = f.scenario;
  f.tuning.algorithm = "GN_NOPE+LN_SBPLX";
  TempDir d;
  BOOST_CHECK_EXCEPTION(tune_in_folder(f, quiet(d / "out")), InputError, [](const InputError& e) {
    return std::string(e.what()).find("tuning.algorithm (--algorithm) = GN_NOPE") != std::string::npos;
  });
  BOOST_TEST(!fs::exists(d / "out"));  // refused before the output folder is made

  // The fixed-step comparison plant has no tolerance for the check to tighten.
  f = small();
  s.solver.method = SolverOptions::Method::kRk4;
  s.solver.rk4_step = 0.0005;
  BOOST_CHECK_EXCEPTION(tune_in_folder(f, quiet(d / "out")), InputError, [](const InputError& e) {
    return std::string(e.what()).find("solver.method = rk4: ilc tune needs the error-controlled plant") !=
           std::string::npos;
  });

  // The start (the controller's gains) must lie in the box; only the tuner asks for that, so a
  // user may simulate other gains with the same tuning section.
  f = small();
  f.tuning.parameters[0].lower = 10;
  BOOST_CHECK_NO_THROW(validate(s));
  BOOST_CHECK_NO_THROW(validate(f.tuning, s));
  BOOST_CHECK_EXCEPTION(tune_in_folder(f, quiet(d / "out")), InputError, [](const InputError& e) {
    return std::string(e.what()).find("controller.mu = 5: is the tuner's starting point and must lie within "
                                      "tuning.parameters.mu [10, 500]") != std::string::npos;
  });
}

// The program: a bad tuning section or algorithm is exit code 2 with the field named, before
// anything runs or is written.
// The library refuses options a C++ caller got wrong, naming the option, before any simulation.
BOOST_AUTO_TEST_CASE(tune_options_are_validated) {
  const ScenarioFile f = small();
  TuneOptions o;
  o.threads = -1;
  BOOST_CHECK_EXCEPTION(tune(f.scenario, f.tuning, o), InputError, [](const InputError& e) {
    return std::string(e.what()).find("--threads -1: must be >= 0") != std::string::npos;
  });
  o.threads = 0;
  BOOST_CHECK_NO_THROW(o.validate());
}

BOOST_AUTO_TEST_CASE(the_program_refuses_bad_input_with_exit_code_2) {
  TempDir d;
  fs::create_directories(d.path);
  std::ofstream(d / "bad.yaml") << paper_with("    phi:    {lower: 1.0e-6, upper: 0.01}",
                                              "    phi:    {lower: 0.02, upper: 0.01}");
  auto run = [&](const std::string& args, std::string& out) {
    const std::string cmd = std::string(ILC_BINARY) + " tune " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    out.clear();
    for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    const int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  std::string out;
  BOOST_TEST(run(d / "bad.yaml" + " --out " + d / "o1", out) == 2);
  BOOST_TEST(out.find("tuning.parameters.phi.lower = 0.02: must be <= upper") != std::string::npos, out);
  BOOST_TEST(run("--algorithm GN_NOPE --out " + d / "o2", out) == 2);
  BOOST_TEST(out.find("GN_NOPE: not an NLopt algorithm") != std::string::npos, out);
  BOOST_TEST(!fs::exists(d / "o1"));
  BOOST_TEST(!fs::exists(d / "o2"));
}

BOOST_AUTO_TEST_CASE(limits_and_tuning_round_trip) {
  const ScenarioFile s = paper_scenario_file();
  BOOST_TEST(s.scenario.limits.torque_rate.size() == 0);  // off in the paper scenario
  const std::string y = scenario_to_yaml(s);
  const ScenarioFile r = parse_scenario_file(y, "round trip");
  BOOST_TEST(scenario_to_yaml(r) == y);
  BOOST_TEST(r.tuning.parameters.size() == 5u);
  BOOST_TEST(r.tuning.parameters[4].name == "phi");
  // Without the torque_rate line, the documented default: 2 pi 50 Hz x the peak torque.
  const Scenario d = parse_scenario(paper_with("  torque_rate: off", ""), "default");
  BOOST_REQUIRE(d.limits.torque_rate.size() == 2);
  BOOST_TEST(d.limits.torque_rate[1] == 2 * M_PI * 50 * 8.2);
}

// The objective's definitions on a hand-made record (exact arithmetic on exact inputs).
BOOST_AUTO_TEST_CASE(objective_definitions) {
  IterationRecord r;
  r.max_abs_q_err = Vec(2);
  r.max_abs_q_err << 3e-4, 1e-4;
  r.max_abs_dq_err = Vec(2);
  r.max_abs_dq_err << 1e-3, 4e-3;
  r.rms_q_err = Vec(2);
  r.rms_q_err << 3e-5, 4e-5;
  r.rms_dq_err = Vec(2);
  r.rms_dq_err << 1e-4, 2e-4;
  r.max_norm_q_err = 3.1e-4;
  r.max_norm_dq_err = 4.2e-3;
  Gains g;
  g.phi = 5e-4;
  g.alpha = 5;
  TuningSpec t;
  BOOST_TEST(draw_objective(t, g, r) == 3e-4);
  t.joints = JointCombination::kEuclidean;
  BOOST_TEST(draw_objective(t, g, r) == 3.1e-4);
  t.measure = ErrorMeasure::kRms;
  BOOST_TEST(std::abs(draw_objective(t, g, r) - 5e-5) < 1e-20);
  t.joints = JointCombination::kWorst;
  t.velocity_weight = 0.5;
  BOOST_TEST(std::abs(draw_objective(t, g, r) - (4e-5 + 0.5 * 2e-4)) < 1e-20);
  t.objective = TuningObjective::kBoundRatio;  // max(3e-4 / 1e-4, 4e-3 / 1e-3) = 4
  BOOST_TEST(std::abs(draw_objective(t, g, r) - 4.0) < 1e-12);

  TuningSpec a;
  const std::vector<double> v{4, 1, 3, 2};
  BOOST_TEST(aggregate(a, v) == 2.5);
  a.aggregate = DrawAggregate::kWorst;
  BOOST_TEST(aggregate(a, v) == 4);
  a.aggregate = DrawAggregate::kQuantile;
  a.quantile = 0.5;  // nearest rank: ceil(0.5 * 4) = 2nd smallest
  BOOST_TEST(aggregate(a, v) == 2);
  a.quantile = 0.51;
  BOOST_TEST(aggregate(a, v) == 3);
  a.quantile = 1.0;
  BOOST_TEST(aggregate(a, v) == 4);
  std::vector<double> fifty(50);
  for (int i = 0; i < 50; ++i) fifty[static_cast<size_t>(i)] = i + 1;
  a.quantile = 0.14;  // ceil(7) = 7, although 0.14 * 50 = 7.000000000000001 in floating point
  BOOST_TEST(aggregate(a, fifty) == 7);
  a.objective = TuningObjective::kBoundRatio;  // always the worst draw
  a.quantile = 0.5;
  BOOST_TEST(aggregate(a, v) == 4);
}

// Common random numbers: the same draws for every candidate, so the objective is a function of
// the gains; and the same bits whatever the thread count.
BOOST_AUTO_TEST_CASE(candidates_are_deterministic_and_thread_independent) {
  ScenarioFile f = small();
  Scenario& s = f.scenario;
  f.tuning.draws = 3;
  const DrawSet set{s.seed, 3, true};
  const CandidateResult one = evaluate_candidate(s, f.tuning, set, 1, false);
  const CandidateResult two = evaluate_candidate(s, f.tuning, set, 2, false);
  const CandidateResult again = evaluate_candidate(s, f.tuning, set, 2, false);
  BOOST_TEST(to_string(one.status) == "ok");
  BOOST_TEST(one.per_draw.size() == 3u);
  BOOST_TEST(one.objective == two.objective);
  BOOST_TEST(one.objective == again.objective);
  BOOST_TEST(one.per_draw == two.per_draw);
  BOOST_TEST((one.peak_torque.array() == two.peak_torque.array()).all());
  BOOST_TEST((one.torque_rate.array() == two.torque_rate.array()).all());
  BOOST_TEST((one.torque_rms.array() == two.torque_rms.array()).all());
  BOOST_TEST(one.per_draw[0] != one.per_draw[1]);  // different draws, different errors
  // Over a limit: infeasible, with the limit and the amount named.
  s.limits.torque = one.peak_torque * 0.9;
  const CandidateResult over = evaluate_candidate(s, f.tuning, set, 2, false);
  BOOST_TEST(to_string(over.status) == "infeasible");
  BOOST_TEST(over.reason.find("torque_1 by 11.1") != std::string::npos, over.reason);
  BOOST_TEST(constraints(s.limits, over)[0] > 0);
}

// A candidate the solver cannot finish is a failed point with its reason, never an abort; the
// search goes on and returns a point that works.
BOOST_AUTO_TEST_CASE(failed_candidates_are_recorded_and_skipped) {
  ScenarioFile file = small();
  Scenario& s = file.scenario;
  const DrawSet set{s.seed, 1, true};
  Scenario starved = s;
  starved.solver.max_steps = 50;
  const CandidateResult f = evaluate_candidate(starved, file.tuning, set, 1, false);
  BOOST_TEST(to_string(f.status) == "failed");
  BOOST_TEST(f.reason.find("solver.max_steps = 50") != std::string::npos, f.reason);

  // A step budget of exactly what the start needs (max over its iterations): candidates whose
  // gains make CVODES work harder fail, the others run.
  long steps = 0;
  {
    SchemeRunner run(s, Scheme::kErrorTracking, RunOptions{});
    const Draws dr = scenario_draws(s);
    for (int k = 0; k < s.iterations; ++k)
      steps = std::max(steps, run.run_iteration(k, dr.r[static_cast<size_t>(k)], false).stats.steps);
  }
  s.solver.max_steps = steps;
  file.tuning.draws = 1;
  file.tuning.parameters = {{"mu", 0.5, 5000, true}, {"phi", 1e-9, 1e-2, true}};
  file.tuning.max_evals = 30;
  TempDir d;
  const TuneResult r = tune_in_folder(file, quiet(d / "out"));
  const std::string h = read(d / "out/history.csv");
  BOOST_TEST(r.failed >= 1, "no candidate failed: the test no longer exercises failures\n" << h);
  BOOST_TEST(h.find(",failed,") != std::string::npos);
  BOOST_TEST(h.find("max_steps") != std::string::npos);
  BOOST_TEST(to_string(r.best.status) == "ok");
  BOOST_TEST(r.best.objective < r.start.objective);
  BOOST_TEST(fs::exists(d / "out/tuned.yaml"));
}

// At a loose tolerance the check moves the objective by more than 5%: the tuner tightens rtol
// and polishes again, and tuned.yaml carries the tolerance that passed.
BOOST_AUTO_TEST_CASE(a_loose_tolerance_is_refined) {
  // High gains and a thin layer (near what the paper run's tuning finds), where the final error is
  // small enough for rtol 1e-4 to matter.
  ScenarioFile f = small();
  Scenario& s = f.scenario;
  s.iterations = 6;
  Gains& g = s.controller.gains;
  g.mu = 27;
  g.gamma1 = 800;
  g.gamma2 = 500;
  g.alpha = 45;
  g.phi = 2e-6;
  s.solver.rtol = 1e-4;
  s.solver.atol = 1e-6;
  f.tuning.parameters = {{"mu", 10, 50, true}, {"phi", 1e-6, 1e-5, true}};
  f.tuning.max_evals = 12;
  TempDir d;
  const TuneResult r = tune_in_folder(f, quiet(d / "out"));
  BOOST_REQUIRE(!r.checks.empty());
  BOOST_TEST(!r.checks.front().passed, "rtol 1e-4 moved the objective by only " << r.checks.front().change);
  BOOST_TEST(r.checks.size() >= 2u);
  BOOST_TEST(r.tuned.solver.rtol < 1e-4);
  BOOST_TEST(r.tuned.solver.rtol == r.checks.back().rtol_check);  // the tolerance the results are reported at
  BOOST_TEST(read(d / "out/history.csv").find(",polish,") != std::string::npos);
  BOOST_TEST(load_scenario_file(d / "out/tuned.yaml").scenario.solver.rtol == r.tuned.solver.rtol);
}

BOOST_AUTO_TEST_CASE(history_rows_round_trip) {
  HistoryRow h;
  h.eval = 7;
  h.stage = "global";
  h.rtol = 1e-7;
  h.atol = 1e-9;
  h.x = Vec(2);
  h.x << 0.1 + 0.2, 1.0 / 3;
  h.search_value = -4.2;
  h.result.status = CandidateResult::Status::kInfeasible;
  h.result.objective = 2.5e-7;
  h.result.reason = "exceeds limits: \"torque_1\", by 3%";
  for (Vec* v : {&h.result.peak_torque, &h.result.torque_rate, &h.result.torque_rms}) *v = Vec::Constant(2, M_PI);
  h.result.wall_seconds = 0.125;
  h.result.per_draw = {1e-7, 0.1 + 0.7};
  TempDir d;
  fs::create_directories(d.path);
  const std::vector<std::string> names{"mu", "phi"};
  std::ofstream(d / "h.csv") << history_header(names, 2) << history_line(h) << "8,glo";  // cut short
  bool partial = false;
  const auto rows = read_history(d / "h.csv", names, 2, partial);
  BOOST_TEST(partial);
  BOOST_REQUIRE(rows.size() == 1u);
  BOOST_TEST(history_line(rows[0]) == history_line(h));
  BOOST_TEST(rows[0].x[0] == 0.1 + 0.2);  // bit for bit
  BOOST_TEST(rows[0].result.reason == h.result.reason);
  BOOST_TEST(rows[0].result.per_draw == h.result.per_draw);
  long complete = 0;
  read_history(d / "h.csv", names, 2, partial, &complete);
  BOOST_TEST(complete == static_cast<long>((history_header(names, 2) + history_line(h)).size()));
  std::ofstream(d / "short.csv") << history_header(names, 2) << "1,global,1e-7,x\n";
  BOOST_CHECK_THROW(read_history(d / "short.csv", names, 2, partial), InputError);
  std::string bad = history_line(h);
  bad.replace(bad.find("1e-07"), 5, "1e-0x");
  std::ofstream(d / "edited.csv") << history_header(names, 2) << bad;  // its checksum no longer matches
  BOOST_CHECK_EXCEPTION(read_history(d / "edited.csv", names, 2, partial), InputError, [](const InputError& e) {
    return std::string(e.what()).find("row 2: its checksum (column crc32) does not match") != std::string::npos;
  });
  bad = bad.substr(0, bad.rfind(','));  // the same row with its checksum made anew: a parse error
  bad += "," + hex32(crc32(bad)) + "\n";
  std::ofstream(d / "bad.csv") << history_header(names, 2) << bad;
  BOOST_CHECK_EXCEPTION(read_history(d / "bad.csv", names, 2, partial), InputError, [](const InputError& e) {
    return std::string(e.what()).find("row 2, column rtol: '1e-0x' is not a number") != std::string::npos;
  });
}

// An interrupted run, resumed, reaches the uninterrupted run's result: the same tuned.yaml and
// the same evaluations (history.csv equal but for wall times).
BOOST_AUTO_TEST_CASE(resume_reaches_the_same_result) {
  const ScenarioFile s = small();
  TempDir d;
  const TuneResult full = tune_in_folder(s, quiet(d / "full"));
  const std::string history = read(d / "full/history.csv");

  // The interruption: the first 11 rows and half of the 12th survive.
  fs::create_directories(d / "cut");
  fs::copy_file(d / "full/setup.yaml", d / "cut/setup.yaml");
  fs::copy_file(d / "full/ilc-manifest.json", d / "cut/ilc-manifest.json");
  size_t at = 0;
  for (int line = 0; line < 12; ++line) at = history.find('\n', at) + 1;
  const size_t half = at + (history.find('\n', at) - at) / 2;
  std::ofstream(d / "cut/history.csv") << history.substr(0, half);

  TuneRunOptions o = quiet(d / "cut");
  BOOST_CHECK_THROW(tune_in_folder(s, o), InputError);  // without --resume an earlier run is never overwritten
  o.resume = true;
  ScenarioFile other = s;
  other.tuning.max_evals = 25;
  BOOST_CHECK_EXCEPTION(tune_in_folder(other, o), InputError, [](const InputError& e) {
    return std::string(e.what()).find("differ") != std::string::npos;
  });
  const TuneResult resumed = tune_in_folder(s, o);
  BOOST_TEST(read(d / "cut/tuned.yaml") == read(d / "full/tuned.yaml"));
  BOOST_TEST(without_wall_times(read(d / "cut/history.csv")) == without_wall_times(history));
  BOOST_TEST((resumed.best_x.array() == full.best_x.array()).all());
  BOOST_TEST(resumed.best.objective == full.best.objective);
  BOOST_TEST(resumed.best.per_draw == full.best.per_draw);
  BOOST_TEST(resumed.start.per_draw == full.start.per_draw);
  BOOST_REQUIRE(resumed.holdout_best && full.holdout_best);
  BOOST_TEST(resumed.holdout_best->per_draw == full.holdout_best->per_draw);
  BOOST_TEST(resumed.evaluations == full.evaluations);
  BOOST_TEST(resumed.reused == full.reused);
}

// The same through the program, with a real SIGKILL in the middle of the search.
BOOST_AUTO_TEST_CASE(resume_after_a_kill) {
  TempDir d;
  fs::create_directories(d.path);
  ScenarioFile s = small();
  s.tuning.max_evals = 40;
  std::ofstream(d / "small.yaml") << scenario_to_yaml(s);
  const std::string base = std::string(ILC_BINARY) + " tune " + d / "small.yaml" + " --no-plots --threads 1 --out ";
  BOOST_REQUIRE(std::system((base + d / "full" + " >/dev/null 2>&1").c_str()) == 0);

  std::fflush(nullptr);  // nothing buffered to be written twice by the child
  const pid_t pid = fork();
  BOOST_REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string out = d / "killed";
    const std::string yaml = d / "small.yaml";
    freopen("/dev/null", "w", stderr);
    freopen("/dev/null", "w", stdout);
    execl(ILC_BINARY, ILC_BINARY, "tune", yaml.c_str(), "--no-plots", "--threads", "1", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once it has written at least 10 evaluations (header + 10 lines).
  for (int i = 0; i < 3000; ++i) {
    const std::string h = read(d / "killed/history.csv");
    if (std::count(h.begin(), h.end(), '\n') >= 11) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  BOOST_REQUIRE(WIFSIGNALED(status));  // it was really interrupted, not finished
  BOOST_TEST(!fs::exists(d / "killed/tuned.yaml"));
  BOOST_REQUIRE(std::system((base + d / "killed" + " --resume >/dev/null 2>&1").c_str()) == 0);
  BOOST_TEST(read(d / "killed/tuned.yaml") == read(d / "full/tuned.yaml"));
  BOOST_TEST(without_wall_times(read(d / "killed/history.csv")) == without_wall_times(read(d / "full/history.csv")));
  // summary.json too, but for what no two runs share (the command line names the folder).
  auto stable = [](const std::string& json) {
    std::istringstream in(json);
    std::string out;
    for (std::string line; std::getline(in, line);)
      if (line.find("\"wall_seconds\"") == std::string::npos && line.find("\"command_line\"") == std::string::npos)
        out += line + "\n";
    return out;
  };
  const std::string summary = stable(read(d / "full/summary.json"));
  BOOST_TEST(summary.find("\"per_draw\": [\n") != std::string::npos);
  BOOST_TEST(stable(read(d / "killed/summary.json")) == summary);
}
