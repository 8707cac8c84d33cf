// ilc: the toolkit's command-line program. `ilc --help` lists the subcommands.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "ilc/core/interrupt.hpp"
#include "ilc/core/text.hpp"
#include "ilc/io/csv.hpp"

#include "identify.hpp"
#include "init.hpp"
#include "model.hpp"
#include "simulate.hpp"
#include "tune.hpp"
#include "verify.hpp"

namespace {

using namespace ilc::app;

// Arguments (paths among them) go into the JSON outputs, which hold only UTF-8: one that is not
// is refused before anything runs, rather than failing after the work. True when all are UTF-8.
bool arguments_utf8(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::size_t at = ilc::invalid_utf8_offset(argv[i]);
    if (at != std::string::npos) {
      std::fprintf(stderr, "ilc: argument %d is not valid UTF-8 (byte 0x%02x at offset %zu): the outputs record "
                           "paths and options in JSON, which holds only UTF-8; rename the file or folder, or use a "
                           "symbolic link with a UTF-8 name\n", i, static_cast<unsigned char>(argv[i][at]), at);
      return false;
    }
  }
  return true;
}

// Numbers on the command line are read as strictly as in a scenario (CLI11 alone takes 0x10,
// 0b101, " 3" and hex floats): whole numbers in digits, the rest plain decimals.
const CLI::Validator& whole_number() {
  static const CLI::Validator v(
      [](std::string& x) {
        const bool ok = !x.empty() && x.size() <= 18 && x.find_first_not_of("0123456789") == std::string::npos;
        return ok ? std::string() : "'" + x + "': must be a whole number written in decimal digits";
      },
      "");
  return v;
}

const CLI::Validator& decimal() {
  static const CLI::Validator v(
      [](std::string& x) {
        double d = 0.0;
        const ilc::DecimalStatus st = ilc::parse_decimal(x, d);
        return st == ilc::DecimalStatus::kOk ? std::string() : "'" + x + "': " + ilc::decimal_problem(st);
      },
      "");
  return v;
}

// The options several subcommands share, each with its own help text.
template <class T>
CLI::Option* add_scenario(CLI::App* c, T& scenario, const std::string& help) {
  return c->add_option("scenario", scenario, help)->check(CLI::ExistingFile);
}

template <class T>
CLI::Option* add_seed(CLI::App* c, T& seed, const std::string& help) {
  return c->add_option("--seed", seed, help)->check(whole_number())->check(CLI::Range(0LL, 9007199254740992LL));
}

CLI::Option* add_threads(CLI::App* c, int& threads, const std::string& help) {
  return c->add_option("--threads", threads, help)->check(whole_number())->check(CLI::Range(0, 256));
}

CLI::App* add_simulate(CLI::App& app, SimulateOptions& o) {
  CLI::App* s = app.add_subcommand(
      "simulate",
      "Run the iterations k = 0..K-1 of a scenario (default: the paper's Section V, embedded) for\n"
      "one or both schemes, and write iterations.csv, signals_k<K>.csv, draws.csv, summary.json and\n"
      "PNG plots to the output folder.");
  add_scenario(s, o.scenario, "Scenario YAML file (default: the embedded paper scenario)");
  s->add_option("--scheme", o.scheme, "error-tracking | initial-rectifying | both")
      ->check(CLI::IsMember({"error-tracking", "initial-rectifying", "both"}))
      ->capture_default_str();
  s->add_option("--iterations", o.iterations,
                "Number of iterations K, run as k = 0..K-1 (default: the scenario's run.iterations; "
                "the paper's run is 21)")
      ->check(whole_number())
      ->check(CLI::Range(1, 100000));
  add_seed(s, o.seed, "Seed of the random draws (default: the scenario's run.seed)");
  s->add_option("--out", o.out, "Output folder (default: results/<scenario name>)");
  s->add_option("--store", o.store,
                "Iterations whose full signals are written as signals_k<K>.csv, e.g. --store 0,10,20 "
                "(default: the scenario's run.store, else the last two)")
      ->check(whole_number())
      ->delimiter(',');
  s->add_flag("!--no-plots", o.plots, "Do not make the PNG plots (gnuplot is then not needed)");
  add_threads(s, o.threads,
              "Threads for the schemes, which run side by side (default: all cores); results do not depend on it");
  s->add_option("--replay", o.replay,
                "Replay the random numbers of a draws.csv exactly instead of drawing from the seed")
      ->check(CLI::ExistingFile);
  return s;
}

CLI::App* add_verify(CLI::App& app, VerifyOptions& o) {
  CLI::App* v = app.add_subcommand(
      "verify",
      "Check Theorem 1 numerically on a scenario (default: the embedded paper scenario) for the\n"
      "error-tracking scheme: Properties 1-2, characteristics (a)-(c), the bounds (35)-(36) per\n"
      "iteration, the Lyapunov decrease (21)/(27)/(28), the bound on L_0, boundedness. Violations\n"
      "are rerun with rtol/10 and half the grid and classified as real or numerical artefacts.\n"
      "Writes report.json. Exit codes: 0 every claim holds, 1 a claim is violated, 2 bad input,\n"
      "3 the check could not be completed (a simulation failed).");
  add_scenario(v, o.scenario, "Scenario YAML file (default: the embedded paper scenario)");
  v->add_option("--iterations", o.iterations, "Iterations K, k = 0..K-1 (default: the scenario's)")
      ->check(whole_number())
      ->check(CLI::Range(1, 100000));
  add_seed(v, o.seed, "Seed of the random draws (default: the scenario's run.seed)");
  v->add_option("--property-points", o.property_points, "Random states at which Properties 1 and 2 are checked")
      ->check(whole_number())
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  v->add_option("--draws", o.draws, "Monte Carlo draws of initial errors and disturbances: seeds S, S+1, ..., S+N-1")
      ->check(whole_number())
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  add_threads(v, o.threads, "Threads for the draws (default: all cores); results do not depend on it");
  v->add_flag("--falsify", o.falsify,
              "Search (NLopt) every iteration's draws within their ranges for the case that minimises the\n"
              "margin of --claim; write it as worst_case.yaml, which `ilc verify worst_case.yaml` replays");
  v->add_option("--claim", o.claim, "Claim the falsifier targets")->capture_default_str();
  v->add_option("--budget", o.budget, "Simulations the falsifier may use")
      ->check(whole_number())
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  v->add_option("--shape-knots", o.shape_knots,
                "Knots per joint of the disturbance shape the falsifier searches (0: only the model's\n"
                "disturbance scales)")
      ->check(whole_number())
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  v->add_option("--algorithm", o.algorithm, "NLopt algorithm of the falsifier (e.g. LN_SBPLX, GN_ISRES, LN_COBYLA)")
      ->capture_default_str();
  v->add_option("--out", o.out, "Output folder (default: results/<scenario name>_verify)");
  return v;
}

CLI::App* add_tune(CLI::App& app, TuneOptions& o) {
  CLI::App* t = app.add_subcommand(
      "tune",
      "Search the gains named in the scenario's tuning section (default: the embedded paper\n"
      "scenario) with NLopt, minimising the final-iteration error of the error-tracking scheme over\n"
      "common random draws under the scenario's limits; re-check the best point at a tolerance ten\n"
      "times tighter; compare it with the scenario's gains on held-out draws. Writes history.csv (as\n"
      "it goes), tuned.yaml, summary.json, convergence.png, compare.png and tuned_simulation/. Exit codes: 0 tuned\n"
      "gains within every limit, 1 no evaluated point meets the limits or the tuned gains fail or break\n"
      "a limit on a held-out draw (the reason is printed), 2 bad input, 3 could not complete.");
  add_scenario(t, o.scenario, "Scenario YAML file with a tuning section (default: the embedded paper scenario)");
  t->add_option("--algorithm", o.algorithm,
                "NLopt algorithm, or GLOBAL+LOCAL for a global search then a local polish (default: the\n"
                "scenario's tuning.algorithm, GN_DIRECT_L+LN_SBPLX); e.g. GN_CRS2_LM, GN_ISRES, LN_BOBYQA, LN_COBYLA");
  t->add_option("--objective", o.objective,
                "tracking: the final-iteration error (tuning.error); bound-ratio: the worst ratio of max|q~| to\n"
                "phi/alpha and max|dq~| to 2 phi over draws and joints (below 1: Theorem 1's bounds hold)")
      ->check(CLI::IsMember({"tracking", "bound-ratio"}));
  t->add_option("--max-evals", o.max_evals, "Evaluations of the search (default: tuning.max_evals)")
      ->check(whole_number())
      ->check(CLI::Range(1, 100000000));
  t->add_option("--max-seconds", o.max_seconds,
                "Wall time of this invocation, s; 0: none (default: tuning.max_seconds). Past it the run stops\n"
                "before its next evaluation with exit code 3; --resume continues it to the same result")
      ->check(decimal())
      ->check(CLI::Range(0.0, 1e9));
  t->add_option("--draws", o.draws, "Training draws, the same for every candidate: seeds S..S+N-1 (default: tuning.draws)")
      ->check(whole_number())
      ->check(CLI::Range(1, 100000));
  add_seed(t, o.seed,
           "First seed S (default: the scenario's run.seed); held-out draws use the seeds after the training ones");
  add_threads(t, o.threads, "Threads for a candidate's draws (default: all cores); results do not depend on it");
  t->add_option("--out", o.out, "Output folder (default: results/<scenario name>_tune_<objective>)");
  t->add_flag("--resume", o.resume,
              "Continue an interrupted run in --out: its history.csv evaluations are reused, and the result is\n"
              "the one the uninterrupted run would have reached (not with a wall-time limit, tuning.max_seconds)");
  t->add_flag("!--no-plots", o.plots, "Do not make convergence.png, compare.png and tuned_simulation/ (gnuplot is then not needed)");
  return t;
}

CLI::App* add_identify(CLI::App& app, IdentifyCliOptions& o) {
  CLI::App* d = app.add_subcommand(
      "identify",
      "Identify the arm's parameters theta (Property 2) with Ceres: inverse-dynamics least squares\n"
      "and output error (Jacobian from CVODES sensitivities), from synthetic data of the scenario's\n"
      "arm (default: the embedded paper scenario) on an excitation designed with NLopt, or from a\n"
      "user's log. Validates on a record not used for fitting, and runs the error-tracking ILC from\n"
      "thetahat_{-1} = 0 and warm-started from the estimate. Writes report.json, CSVs and plots.\n"
      "Exit codes: 0 done, 1 an estimate did not converge, 2 bad input or data, 3 could not complete.");
  add_scenario(d, o.scenario, "Scenario YAML file (default: the embedded paper scenario)");
  d->add_option("--data", o.data,
                "A log to identify from instead of synthetic data: CSV with header t,q1..qn,tau1..taun[,dq1..dqn],\n"
                "uniform time steps; the last quarter is kept for validation. Output error then drives the arm\n"
                "open loop with the measured torque, by multiple shooting (identification.segment_seconds)")
      ->check(CLI::ExistingFile);
  d->add_option("--noise", o.noise,
                "Synthetic data: standard deviation of the position noise, rad (default: identification.q_noise, 1e-4)")
      ->check(decimal())
      ->check(CLI::Range(0.0, 1.0));
  d->add_option("--torque-noise", o.torque_noise,
                "Synthetic data: standard deviation of the torque noise, N m (default: identification.tau_noise, 1e-2)")
      ->check(decimal())
      ->check(CLI::Range(0.0, 1e3));
  d->add_option("--method", o.method, "least-squares | output-error | both (output error starts from least squares)")
      ->check(CLI::IsMember({"least-squares", "output-error", "both"}))
      ->capture_default_str();
  add_seed(d, o.seed, "Seed S of the excitation design and the noise (validation: a seed hashed from S, in report.json)")
      ->capture_default_str();
  d->add_option("--cutoff", o.cutoff,
                "Zero-phase Butterworth cutoff, Hz (default: identification.cutoff_hz; its 0 means 10 x the\n"
                "excitation's top harmonic for synthetic data, 20 Hz for a log)")
      ->check(decimal());
  d->add_option("--loss", o.loss, "Robust loss of least squares: none | huber | cauchy")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))
      ->capture_default_str();
  d->add_option("--loss-scale", o.loss_scale, "Where the robust loss starts to down-weight a residual, N m")
      ->check(decimal())
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  d->add_flag("!--no-compare", o.compare, "Skip the ILC runs from 0 and warm-started");
  d->add_option("--ilc-draws", o.ilc_draws,
                "Sequences of draws for the ILC comparison: the scenario's run.seed, run.seed + 1, ...")
      ->check(whole_number())
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  d->add_flag("!--no-plots", o.plots, "Do not make the PNG plots (gnuplot is then not needed)");
  d->add_option("--out", o.out, "Output folder (default: results/<scenario name>_identify)");
  return d;
}

CLI::App* add_model(CLI::App& app, ModelOptions& o) {
  CLI::App* md = app.add_subcommand(
      "model",
      "Print, as JSON, the arm of a scenario (default: the embedded paper scenario) as the toolkit\n"
      "reads it, at one state: joint names, M(q), C(q, q'), G(q), W(q, q', v, v'), theta, and the\n"
      "residual of Property 2 there. Exit codes: 0 done, 2 bad input.");
  add_scenario(md, o.scenario, "Scenario YAML file (default: the embedded paper scenario)");
  md->add_option("--q", o.q, "Joint positions, comma-separated (rad or m)")
      ->check(decimal())
      ->delimiter(',')->required();
  md->add_option("--dq", o.dq, "Joint velocities (default: zero)")->check(decimal())->delimiter(',');
  md->add_option("--v", o.v, "The regressor's v (default: zero)")->check(decimal())->delimiter(',');
  md->add_option("--dv", o.dv, "The regressor's v' (default: zero)")->check(decimal())->delimiter(',');
  return md;
}

CLI::App* add_init(CLI::App& app, InitOptions& o) {
  CLI::App* in = app.add_subcommand(
      "init",
      "Write a commented starting scenario for a URDF arm (the chain --base -> --tip), every value\n"
      "chosen from the arm: references inside its joint limits, a disturbance scaled to its gravity\n"
      "loads, the paper's gains, a tuning section whose budget fits the five gains. The scenario goes\n"
      "to stdout (or --out, never over an existing file); the error-tracking scheme then runs it at the\n"
      "paper's gains as a check, with its cost, peak torques and torque rates against the limits on\n"
      "stderr. Exit codes: 0 done, 1 the check run failed (the scenario is still written), 2 bad input\n"
      "(an --out that cannot be written among them), 3 could not complete.");
  in->add_option("urdf", o.urdf, "The arm's URDF file")->required()->check(CLI::ExistingFile);
  in->add_option("--base", o.base, "The link the chain starts from (fixed to the world)")->required();
  in->add_option("--tip", o.tip, "The link the chain ends at")->required();
  in->add_option("--name", o.name, "The scenario's name, which names its output folders (default: the URDF file's name)");
  in->add_option("--out", o.out, "Write the scenario to this file (default: stdout); refused when it exists");
  return in;
}

// The parsed subcommands and their options.
struct Commands {
  SimulateOptions sim;
  VerifyOptions ver;
  TuneOptions tun;
  IdentifyCliOptions idf;
  ModelOptions mdl;
  InitOptions ini;
  CLI::App *s = nullptr, *v = nullptr, *t = nullptr, *d = nullptr, *md = nullptr, *in = nullptr;
};

// An option that would do nothing is refused with the reason, not silently ignored: the message,
// or empty.
std::string useless_option(const Commands& c) {
  const auto given = [](CLI::App* a, const char* name) { return a->count(name) > 0; };
  std::string useless;
  if (c.v->parsed() && !c.ver.falsify)
    for (const char* x : {"--claim", "--budget", "--shape-knots", "--algorithm"})
      if (useless.empty() && given(c.v, x)) useless = "ilc verify: " + std::string(x) + ": is an option of --falsify, which is not given";
  if (c.d->parsed()) {
    const IdentifyCliOptions& idf = c.idf;
    if (!idf.data.empty())
      for (const char* x : {"--noise", "--torque-noise"})
        if (useless.empty() && given(c.d, x))
          useless = "ilc identify: " + std::string(x) + ": sets the noise of synthetic data; it does nothing with --data";
    if (useless.empty() && idf.loss == "none" && given(c.d, "--loss-scale"))
      useless = "ilc identify: --loss-scale: does nothing with --loss none (give --loss huber or cauchy)";
    if (useless.empty() && !idf.compare && given(c.d, "--ilc-draws"))
      useless = "ilc identify: --ilc-draws: does nothing with --no-compare";
  }
  return useless;
}

// Runs the long command that was parsed; SIGINT/SIGTERM stop it at its next poll, unwinding
// (docs/guide/output-folders.md).
int run_long_command(const Commands& c) {
  ilc::install_interrupt_handlers();
  // A closed pipe on stdout or stderr (`ilc tune ... | head`) must not kill a run mid-way: the
  // progress lines are then lost, the outputs are still written.
  std::signal(SIGPIPE, SIG_IGN);
  const char* command = c.s->parsed() ? "simulate" : c.v->parsed() ? "verify" : c.t->parsed() ? "tune" : "identify";
  try {
    if (c.s->parsed()) return ilc::app::simulate(c.sim);
    if (c.v->parsed()) return ilc::app::verify(c.ver);
    if (c.t->parsed()) return ilc::app::tune(c.tun);
    if (c.d->parsed()) return ilc::app::identify(c.idf);
  } catch (const ilc::Interrupted& e) {
    std::fprintf(stderr, "\nilc %s: stopped by %s; %s\n", command, e.signal == SIGINT ? "SIGINT" : "SIGTERM",
                 c.t->parsed() ? "history.csv keeps every finished evaluation: the same command with --resume continues"
                               : "nothing was written");
    return 128 + e.signal;
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (!arguments_utf8(argc, argv)) return 2;
  CLI::App app{"ilc-toolkit: error-tracking adaptive iterative learning control for robot arms.\n"
               "Exit codes: 0 success, 1 simulation failure, 2 bad input (usage, scenario, data, --out),\n"
               "130 stopped by SIGINT (Ctrl-C), 143 by SIGTERM (each command's help says more)."};
  app.require_subcommand(1);
  Commands c;
  for (int i = 0; i < argc; ++i) c.sim.command_line += (i ? " " : "") + std::string(argv[i]);
  c.ver.command_line = c.tun.command_line = c.idf.command_line = c.sim.command_line;
  c.s = add_simulate(app, c.sim);
  c.v = add_verify(app, c.ver);
  c.t = add_tune(app, c.tun);
  c.d = add_identify(app, c.idf);
  c.md = add_model(app, c.mdl);
  c.in = add_init(app, c.ini);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  const std::string useless = useless_option(c);
  if (!useless.empty()) {
    std::cerr << useless << "\n";
    return 2;
  }
  if (c.md->parsed()) return ilc::app::model(c.mdl);  // instant: SIGINT keeps its default
  if (c.in->parsed()) return ilc::app::init(c.ini);    // seconds: SIGINT keeps its default
  return run_long_command(c);
}
