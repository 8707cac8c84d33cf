#include "ilc/front/tune_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ilc/front/output_folder.hpp"
#include "ilc/front/plots.hpp"
#include "ilc/front/results.hpp"
#include "ilc/front/scenario_file.hpp"
#include "ilc/front/tune_history.hpp"
#include "ilc/io/atomic_file.hpp"
#include "tune_summary.hpp"

namespace ilc {
namespace {

namespace fs = std::filesystem;
using namespace tuner;
using Clock = std::chrono::steady_clock;

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// The complete rows of a history (0 when it is missing or holds no more than a header).
long complete_rows(const fs::path& history) {
  std::ifstream in(history, std::ios::binary);
  long lines = 0;
  for (std::string line; std::getline(in, line);)
    if (!in.eof()) ++lines;  // a last line without its newline is cut short
  return std::max(0L, lines - 1);
}

// The run's folder, under its lock: absent or empty for a fresh run; with --resume an earlier
// ilc tune run by its manifest (nothing else in it, nothing changed) with this exact setup. A
// folder holding only the start of a run that finished no evaluation is started afresh.
bool prepare_folder(const std::string& out, const std::string& setup, bool resume) {
  const fs::path dir(out);
  recover_interrupted(out);
  const std::vector<std::string> leftovers = check_replaceable(out, "tune");
  std::error_code ec;
  bool earlier = fs::exists(dir / kManifestName, ec);
  // Only the start of a run: its manifest, setup and history (what a finished run adds is kept).
  const auto only_the_start = [&] {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string f = e.path().filename().string();
      if (f != kManifestName && f != "setup.yaml" && f != "history.csv" &&
          std::find(leftovers.begin(), leftovers.end(), f) == leftovers.end() &&
          std::find(leftovers.begin(), leftovers.end(), f + "/") == leftovers.end())
        return false;
    }
    return true;
  };
  if (earlier && complete_rows(dir / "history.csv") == 0 && only_the_start()) {
    // A run killed before its first evaluation: nothing to continue or to lose; start afresh.
    std::fprintf(stderr, "ilc tune: %s holds a run that finished no evaluation: starting afresh\n", out.c_str());
    remove_leftovers(out, leftovers);
    for (const char* f : {"history.csv", "setup.yaml", kManifestName}) fs::remove(dir / f, ec);
    earlier = false;
    resume = false;
  }
  if (earlier) {
    if (!resume)
      throw InputError("--out " + out + ": holds an earlier tuning run: pass --resume to continue it, or choose "
                       "another folder");
    if (!fs::exists(dir / "history.csv", ec))
      throw InputError("--resume: " + out + " holds no history.csv: there is no evaluation to continue from");
    std::ifstream in(dir / "setup.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() != setup)
      throw InputError("--resume: the scenario or options differ from those of the run in " + out +
                       " (its setup.yaml): resume with the same ones, or choose another folder");
    remove_leftovers(out, leftovers);
    return false;
  }
  if (resume)
    throw InputError("--resume: --out " + out + " holds no earlier ilc tune run to continue (" +
                     (fs::exists(dir, ec) ? "it is empty" : "it does not exist") + ")");
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out " + out + ": cannot create: " + ec.message());
  write_manifest(out, "tune", {"setup.yaml", "history.csv"});  // first: a kill leaves a resumable folder
  write_file_atomic((dir / "setup.yaml").string(), setup);
  return true;
}

// Keeps history.csv (the evaluations simulated now; replayed ones are already in it) and prints
// the progress line: on a terminal in place, else at most one line per 5 s and stage.
class FolderObserver : public TuneObserver {
 public:
  FolderObserver(HistoryWriter& writer, bool progress) : writer_(writer), progress_(progress) {}

  void evaluated(const HistoryRow& row, const TuneProgress& p) override {
    if (!p.replayed) writer_.append(row);
    if (!progress_) return;
    const double el = p.elapsed_seconds;
    const bool tty = isatty(fileno(stderr));
    if (!tty && el - last_line_ < 5.0 && row.stage == last_stage_) return;
    last_line_ = el;
    last_stage_ = row.stage;
    const double per = p.simulated > 0 ? p.simulated_seconds / p.simulated : 0.0;
    const std::string best =
        p.best_search_value < kInfeasibleSearchBase ? short_num(std::pow(10.0, p.best_search_value)) : "none feasible yet";
    std::fprintf(stderr, "%silc tune: evaluation %d (%s, search %d of %d), best %s, elapsed %.0f s, remaining ~%.0f s%s",
                 tty ? "\r" : "", row.eval, row.stage.c_str(), p.search_evaluations, p.search_budget, best.c_str(), el,
                 p.remaining_evaluations * per, tty ? "   " : "\n");
    std::fflush(stderr);
  }

  void rechecking(const HistoryRow& row, const std::string& which) override {
    if (progress_)
      std::fprintf(stderr, "ilc tune: re-checking evaluation %d of history.csv (%s)...\n", row.eval, which.c_str());
  }

  void polishing(const ToleranceCheck& c, CandidateResult::Status status) override {
    if (progress_)
      std::fprintf(stderr, "\nilc tune: at rtol %g the objective moves by %.1f%%%s: polishing again at rtol %g\n",
                   c.rtol_check, 100 * c.change,
                   c.status_changed ? (" and the point becomes " + to_string(status)).c_str() : "", c.rtol_check);
  }

 private:
  HistoryWriter& writer_;
  bool progress_;
  double last_line_ = -1e9;
  std::string last_stage_;
};

std::vector<std::string> parameter_names(const TuningSpec& spec) {
  std::vector<std::string> p;
  for (const auto& t : spec.parameters) p.push_back(t.name);
  return p;
}

// The tuned gains' own run (first held-out draw), as `ilc simulate tuned.yaml` writes it.
// compare.png: J_k and the worst joint's max|q~| on [t_h, T] per iteration, the start's gains
// against the tuned ones on the same draw (any number of joints). `start` may be empty (failed).
void compare_plot(const fs::path& png, const std::vector<IterationRecord>& start, const std::vector<IterationRecord>& tuned) {
  const auto table = [](const std::vector<IterationRecord>& records) {
    std::string t;
    for (const IterationRecord& r : records)
      t += std::to_string(r.k) + " " + short_num(r.J) + " " + short_num(r.max_abs_q_err.maxCoeff()) + "\n";
    return t.empty() ? std::string("0 NaN NaN\n") : t;  // a failed start: an empty line
  };
  gnuplot_png(png.string(),
              "set multiplot layout 1,2\nset logscale y\nset format y '10^{%L}'\nset grid\nset xlabel 'iteration k'\n"
              "set key top right\nset title 'J_k = max_t |s_{phi,k}(t)|'\nset ylabel 'J_k'\n"
              "plot @start@ u 1:2 w lp pt 7 t 'start gains', @tuned@ u 1:2 w lp pt 5 t 'tuned'\n"
              "set title 'worst joint: max_j max_{[t_h, T]} |q_j - q_{d,j}|'\nset ylabel 'rad'\n"
              "plot @start@ u 1:3 w lp pt 7 t 'start gains', @tuned@ u 1:3 w lp pt 5 t 'tuned'\nunset multiplot\n",
              {{"start", table(start)}, {"tuned", table(tuned)}}, 1100, 420);
}

void tuned_simulation(const fs::path& dir, const Scenario& input, const TuneResult& res,
                      const std::string& command_line) {
  Scenario sim = res.tuned;
  sim.store = {sim.iterations - 1};
  StagedOutput staged((dir / "tuned_simulation").string(), "simulate", command_line);
  try {
    const RunResult run = run_scheme(sim, Scheme::kErrorTracking, scenario_draws(sim));
    Scenario start = sim;  // the same draw and tolerance, the scenario's own gains
    start.controller = input.controller;
    std::vector<IterationRecord> start_records;
    try {
      start_records = run_scheme(start, Scheme::kErrorTracking, scenario_draws(start)).records;
    } catch (const SolverError& e) {
      std::fprintf(stderr, "ilc tune: compare.png shows the tuned gains alone: the start's run failed: %s\n", e.what());
    }
    compare_plot(dir / "compare.png", start_records, run.records);
    RunInfo info;
    info.scenario_source = (dir / "tuned.yaml").string();
    info.draws_source = "seed";
    info.command_line = command_line;
    info.wall_seconds = run.wall_seconds;
    write_results(staged.path(), sim, scenario_draws(sim), {run}, info);
    write_plots(staged.path(), sim, {run});
    staged.commit();
  } catch (const SolverError& e) {  // the held-out result says so too (exit 1)
    std::fprintf(stderr, "ilc tune: tuned_simulation/ not written: the tuned gains' run on the first held-out "
                         "draw failed: %s\n", e.what());
  }
}

}  // namespace

TuneResult tune_in_folder(const ScenarioFile& f, const TuneRunOptions& o) {
  const auto t0 = Clock::now();
  const Scenario& s = f.scenario;
  check_setup(s, f.tuning);  // before the folder is touched
  const TuneSetup su = setup_of(s, f.tuning);
  const std::string setup = "# ilc tune setup: --resume continues only a run with this exact setup\n" +
                            scenario_to_yaml({su.scenario, su.tuning, f.identification});
  const std::string out = output_path(o.out);
  const OutputLock lock(out, o.command_line);  // held for the whole run
  bool fresh = false;
  try {
    fresh = prepare_folder(out, setup, o.resume);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // an unreadable file, a folder that cannot be listed
    throw InputError("--out " + out + ": " + e.what());
  }
  const fs::path dir(out);
  const int n = s.dof();
  const auto names = parameter_names(f.tuning);
  std::vector<HistoryRow> replay;
  long keep = -1;
  if (!fresh) {
    bool partial = false;
    replay = read_history((dir / "history.csv").string(), names, n, partial, &keep);
    if (o.progress)
      std::fprintf(stderr, "ilc tune: resuming from %zu evaluations in history.csv%s\n", replay.size(),
                   partial ? " (a last row cut short by the interruption is dropped)" : "");
  }
  HistoryWriter writer((dir / "history.csv").string(), history_header(names, n), fresh, keep);
  if (fresh) write_manifest(out, "tune", {"history.csv"});

  FolderObserver observer(writer, o.progress);
  TuneOptions to;
  to.threads = o.threads;
  TuneResult res = tune(s, f.tuning, to, replay, &observer);
  res.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();  // the folder's work included
  if (o.progress) std::fprintf(stderr, "\n");

  const std::vector<std::string> outputs{"history.csv", "tuned.yaml", "summary.json", "convergence.png",
                                         "compare.png", "tuned_simulation/"};
  write_manifest(out, "tune", outputs);  // being rewritten: a kill now leaves the folder resumable
  write_file_atomic((dir / "tuned.yaml").string(),
                    scenario_to_yaml({res.tuned, f.tuning, f.identification}, tuned_yaml_comment(s, f.tuning, res)));
  write_file_atomic((dir / "summary.json").string(), tune_summary_json(s, f.tuning, res, o.command_line));
  if (o.plots && gnuplot_available()) {
    tune_convergence_plot((dir / "convergence.png").string(), res, to_string(f.tuning.objective));
    tuned_simulation(dir, s, res, o.command_line);
  }
  write_manifest(out, "tune", {"history.csv"});
  return res;
}

}  // namespace ilc
