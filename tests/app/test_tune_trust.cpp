// ilc tune's results rest only on what it can re-derive and on criteria that are the same on every
// machine: an edited history.csv is refused on --resume (row checksums, and the best evaluation
// simulated again), a candidate fails only by solver.max_steps / min_step or a solver error (the
// wall-clock cap tuning.run_seconds is gone), tuning.max_seconds stops a run resumably (exit 3)
// instead of deciding its result, and a failing baseline is reported as failed, never as inf.
// Through the program: ILC_TEST_BINARY=<older ilc> runs these against another build.
#define BOOST_TEST_MODULE tune_trust
#include <cmath>

#include "cli_harness.hpp"

#include <set>

#include <nlohmann/json.hpp>
#include "ilc/io/checksum.hpp"
#include "ilc/io/csv.hpp"

using namespace cli;

namespace {

// history.csv split into its header's column names and its rows' fields (the reason, quoted,
// holds no comma in these runs).
struct History {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  size_t col(const std::string& name) const {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  for (std::string x; std::getline(in, x, ',');) f.push_back(x);
  return f;
}

History read_history_csv(const std::string& path) {
  History h;
  std::istringstream in(read(path));
  std::string line;
  std::getline(in, line);
  h.columns = split(line);
  while (std::getline(in, line)) h.rows.push_back(split(line));
  return h;
}

// Writes h back; with `checksums`, each row's crc32 made anew for its edited content.
void write_history_csv(const std::string& path, const History& h, bool checksums) {
  std::string text;
  for (size_t i = 0; i < h.columns.size(); ++i) text += (i ? "," : "") + h.columns[i];
  text += "\n";
  for (std::vector<std::string> r : h.rows) {
    std::string body;
    for (size_t i = 0; i + 1 < r.size(); ++i) body += (i ? "," : "") + r[i];
    if (checksums) r.back() = ilc::hex32(ilc::crc32(body));
    text += body + "," + r.back() + "\n";
  }
  std::ofstream(path, std::ios::binary) << text;
}

const std::string kOptions = " --no-plots --threads 1 --out ";

bool is_repeat_row(const History& h, size_t row) { return contains(h.rows[row][h.col("reason")], "repeat of"); }

// A double as history.csv writes it (shortest round trip).
std::string ilc_num(double v) {
  std::string s;
  ilc::append_number(s, v);
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(p13_history)

// Issue 15, 13: an edited objective or status flowed into tuned.yaml and summary.json on resume.
BOOST_AUTO_TEST_CASE(an_edited_history_is_refused_on_resume) {
  TempDir d;
  const std::string small = d.file("small.yaml", small_tune_yaml(6));
  Result r = run("tune " + small + kOptions + (d / "T"));
  BOOST_REQUIRE_MESSAGE(r.code <= 1, r.output);
  const History h = read_history_csv(d / "T/history.csv");
  BOOST_REQUIRE(h.rows.size() >= 6);
  const std::string tuned = read(d / "T/tuned.yaml");
  r = run("tune " + small + kOptions + (d / "T") + " --resume");  // unedited: it resumes
  BOOST_TEST(r.code <= 1, r.output);
  BOOST_TEST(read(d / "T/tuned.yaml") == tuned);

  // A global-stage row made the best point, as a hand edit would: objective and search value.
  size_t row = 0;
  while (h.rows[row][h.col("stage")] != "global" || h.rows[row][h.col("status")] != "ok") ++row;
  History edited = h;
  edited.rows[row][h.col("objective")] = "1e-09";
  edited.rows[row][h.col("search_value")] = "-9";
  write_history_csv(d / "T/history.csv", edited, false);
  r = run("tune " + small + kOptions + (d / "T") + " --resume");
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "row " + std::to_string(row + 2) + ": its checksum (column crc32) does not match"),
             r.output);
  // The same edit with checksums made anew: the best evaluation, simulated again, disagrees.
  write_history_csv(d / "T/history.csv", edited, true);
  r = run("tune " + small + kOptions + (d / "T") + " --resume");
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "simulated again, gives objective"), r.output);
  BOOST_TEST(contains(r.output, "where the row says 1e-09"), r.output);
  // A status edited (ok made infeasible): the checksum shows it.
  edited = h;
  for (auto& x : edited.rows)
    if (x[h.col("status")] == "ok") {
      x[h.col("status")] = "infeasible";
      break;
    }
  write_history_csv(d / "T/history.csv", edited, false);
  r = run("tune " + small + kOptions + (d / "T") + " --resume");
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "does not match"), r.output);
  BOOST_TEST(read(d / "T/tuned.yaml") == tuned);  // nothing was rewritten from an edited history

  // Edits that keep every checksum and dodge the re-check of the best row: a search value that
  // no longer follows from its row's figures (it would steer the search) ...
  edited = h;
  edited.rows[0][h.col("search_value")] = "-100";
  write_history_csv(d / "T/history.csv", edited, true);
  r = run("tune " + small + kOptions + (d / "T") + " --resume");
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "evaluation 1: its search_value does not follow from its objective"), r.output);
  // ... and a faked objective on a row that claims to repeat an earlier one.
  edited = h;
  edited.rows[row][h.col("objective")] = "1e-09";
  edited.rows[row][h.col("search_value")] = "-9";
  edited.rows[row][h.col("reason")] = "\"repeat of evaluation 1\"";
  write_history_csv(d / "T/history.csv", edited, true);
  r = run("tune " + small + kOptions + (d / "T") + " --resume");
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "does not follow from the evaluations before it"), r.output);
  // ... and a row the summary reports as it is (the start gains' final figures), made better with
  // its search value and checksum made anew: simulated again on resume.
  edited = h;
  size_t fin = h.rows.size() - 1;
  while (h.rows[fin][h.col("stage")] != "final" || is_repeat_row(h, fin)) --fin;
  edited.rows[fin][h.col("objective")] = "0.002";
  edited.rows[fin][h.col("search_value")] = ilc_num(std::log10(0.002));
  write_history_csv(d / "T/history.csv", edited, true);
  r = run("tune " + small + kOptions + (d / "T") + " --resume");
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "evaluation " + h.rows[fin][h.col("eval")] + " (final), simulated again"), r.output);
  BOOST_TEST(read(d / "T/tuned.yaml") == tuned);
}

// A run killed before its first evaluation leaves a folder with no evaluation in it (a header
// only, or not even that): the next run, with or without --resume, starts afresh instead of
// refusing it either way, and reaches the uninterrupted run's result.
BOOST_AUTO_TEST_CASE(a_run_killed_before_its_first_evaluation_starts_afresh) {
  {  // a finished run whose history is gone is not that: its results are kept, and refused as before
    TempDir f;
    const std::string small = f.file("small.yaml", small_tune_yaml(2));
    BOOST_REQUIRE(run("tune " + small + kOptions + (f / "T")).code <= 1);
    const std::string tuned = read(f / "T/tuned.yaml");
    fs::remove(f / "T/history.csv");
    const Result r = run("tune " + small + kOptions + (f / "T"));
    BOOST_TEST(r.code == 2, r.output);
    BOOST_TEST(read(f / "T/tuned.yaml") == tuned);
  }
  TempDir d;
  const std::string small = d.file("small.yaml", small_tune_yaml(4));
  Result r = run("tune " + small + kOptions + (d / "full"));
  BOOST_REQUIRE_MESSAGE(r.code <= 1, r.output);
  for (const std::string how : {"header only", "manifest only"})
    for (const std::string resume : {"", " --resume"}) {
      fs::remove_all(d / "T");
      r = run("tune " + small + kOptions + (d / "T") + " --max-seconds 1e-6");
      BOOST_REQUIRE_MESSAGE(r.code == 3, r.output);
      const std::string header = read(d / "T/history.csv").substr(0, read(d / "T/history.csv").find('\n') + 1);
      if (how == "header only") std::ofstream(d / "T/history.csv", std::ios::binary) << header;
      if (how == "manifest only") fs::remove(d / "T/history.csv"), fs::remove(d / "T/setup.yaml");
      r = run("tune " + small + kOptions + (d / "T") + resume);
      BOOST_TEST(r.code <= 1, how << resume << ": " << r.output);
      BOOST_TEST(contains(r.output, "finished no evaluation: starting afresh"), how << resume << ": " << r.output);
      BOOST_TEST(read(d / "T/tuned.yaml") == read(d / "full/tuned.yaml"), how << resume);
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(p14_deterministic_verdicts)

// Issue 15, 14: tuning.run_seconds made a candidate fail by wall-clock time.
BOOST_AUTO_TEST_CASE(a_wall_clock_cap_per_draw_is_refused) {
  TempDir d;
  const std::string s = d.file("s.yaml", small_tune_yaml(4, {{"  max_seconds: 0", "  run_seconds: 0.001"}}));
  const Result r = run("tune " + s + kOptions + (d / "T"));
  BOOST_TEST(r.code == 2, r.output);
  BOOST_TEST(contains(r.output, "tuning.run_seconds: removed: a candidate now fails only by solver.max_steps"),
             r.output);
  BOOST_TEST(!fs::exists(d / "T"));
}

// A baseline that fails (here by solver.max_steps: alpha = 1e4 needs about 28,000 steps in its
// second iteration, the box's centre alpha = 70.7 about 2,300) is reported as failed with its
// reason, never as a factor of inf, and makes the exit code 1.
BOOST_AUTO_TEST_CASE(a_failing_baseline_is_reported_as_failed_and_exits_1) {
  TempDir d;
  const std::string s = d.file("s.yaml", small_tune_yaml(4, {{"  alpha: 5", "  alpha: 1.0e4"},
                                                            {"  max_steps: 200000", "  max_steps: 20000"},
                                                            {"    mu:     {lower", "    alpha:  {lower: 0.5, upper: 1.0e4}"},
                                                            {"    gamma1: {lower", ""},
                                                            {"    gamma2: {lower", ""},
                                                            {"    alpha:  {lower: 0.5, upper: 50}", ""},
                                                            {"    phi:    {lower", ""}}));
  const Result r = run("tune " + s + kOptions + (d / "T"));
  BOOST_TEST(r.code == 1, r.output);
  BOOST_TEST(contains(r.output, "on 2 training draws: start failed, tuned "), r.output);
  BOOST_TEST(contains(r.output, "the scenario's own gains fail on the training draws: draw 0 (seed 20190312): "
                                "CVODES took more than solver.max_steps = 20000"),
             r.output);
  BOOST_TEST(!contains(r.output, "inf"), r.output);
  BOOST_TEST(contains(read(d / "T/summary.json"), "\"status\": \"failed\""));
}

// tuning.max_seconds (--max-seconds) stops the run with exit 3 before its next evaluation, not
// the search alone with a result that depends on the machine's speed; --resume then reaches the
// result of an uninterrupted run exactly.
BOOST_AUTO_TEST_CASE(a_wall_time_limit_stops_the_run_and_resume_reaches_the_same_result) {
  TempDir d;
  const std::string s = d.file("s.yaml", small_tune_yaml(8));
  Result r = run("tune " + s + kOptions + (d / "full"));
  BOOST_REQUIRE_MESSAGE(r.code <= 1, r.output);
  r = run("tune " + s + kOptions + (d / "cut") + " --max-seconds 1e-6");
  BOOST_TEST(r.code == 3, r.output);
  BOOST_TEST(contains(r.output, "tuning.max_seconds = 1e-06 s passed"), r.output);
  BOOST_TEST(contains(r.output, "--resume continues it"), r.output);
  BOOST_TEST(!fs::exists(d / "cut/tuned.yaml"));
  r = run("tune " + s + kOptions + (d / "cut") + " --resume");
  BOOST_TEST(r.code <= 1, r.output);
  BOOST_TEST(read(d / "cut/tuned.yaml") == read(d / "full/tuned.yaml"));
}

// Budget honesty: a budget under 20 evaluations a gain is warned about before the search; the
// console and summary.json say how many values of each gain the search tried, counted here
// independently from history.csv; the progress counts the search's evaluations against
// --max-evals (the start point apart); a gain left at its box's centre is named.
BOOST_AUTO_TEST_CASE(the_console_says_how_far_the_budget_resolved_the_gains) {
  TempDir d;
  const std::string s = d.file("s.yaml", small_tune_yaml(8));
  const Result r = run("tune " + s + kOptions + (d / "T"));
  BOOST_REQUIRE_MESSAGE(r.code <= 1, r.output);
  BOOST_TEST(contains(r.output, "warning: 8 evaluations for 5 gains"), r.output);
  BOOST_TEST(contains(r.output, "give --max-evals 100 or more"), r.output);
  BOOST_TEST(contains(r.output, "(start, search 0 of 8)"), r.output);
  BOOST_TEST(!contains(r.output, " of 9)"), r.output);
  const History h = read_history_csv(d / "T/history.csv");
  const std::string summary = read(d / "T/summary.json");
  std::string line = "distinct values tried (the start's among them): ";
  for (const char* gain : {"mu", "gamma1", "gamma2", "alpha", "phi"}) {
    std::set<std::string> values;
    for (const auto& row : h.rows) {
      const std::string& stage = row[h.col("stage")];
      if (stage == "start" || stage == "global" || stage == "local") values.insert(row[h.col(gain)]);
    }
    line += std::string(gain == std::string("mu") ? "" : ", ") + gain + " " + std::to_string(values.size());
    BOOST_TEST(contains(summary, "\"" + std::string(gain) + "\": " + std::to_string(values.size())), gain);
  }
  BOOST_TEST(contains(r.output, line), r.output);
  // With 8 evaluations over 5 gains DIRECT-L never leaves some gains' centre (alpha's is 5).
  BOOST_TEST(contains(r.output, "alpha ends exactly at its box's centre"), r.output);
}

// With plots, tune writes compare.png (start against tuned on the first held-out draw) for any
// arm, and lists it in the folder's manifest.
BOOST_AUTO_TEST_CASE(tune_writes_its_comparison_figure) {
  TempDir d;
  const std::string s = d.file("s.yaml", small_tune_yaml(4));
  const Result r = run("tune " + s + " --threads 1 --out " + (d / "T"));
  BOOST_REQUIRE_MESSAGE(r.code <= 1, r.output);
  BOOST_TEST(read(d / "T/compare.png").substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  BOOST_TEST(contains(read(d / "T/ilc-manifest.json"), "\"compare.png\""));
}

// The held-out figures of summary.json are what `ilc simulate tuned.yaml` gives on those seeds,
// bit for bit: the tracking objective (worst joint's max|q~| on [t_h, T] at the last iteration),
// draw by draw, from iterations.csv's shortest exact text.
BOOST_AUTO_TEST_CASE(simulate_reproduces_the_held_out_figures_exactly) {
  TempDir d;
  const std::string s = d.file("s.yaml", small_tune_yaml(4));
  const Result r = run("tune " + s + kOptions + (d / "T"));
  BOOST_REQUIRE_MESSAGE(r.code <= 1, r.output);
  const auto summary = nlohmann::json::parse(read(d / "T/summary.json"));
  const auto per_draw = summary["holdout"]["tuned"]["per_draw"];
  const std::uint64_t first = summary["holdout_draws"]["first_seed"];
  BOOST_REQUIRE_EQUAL(per_draw.size(), 2u);
  for (size_t i = 0; i < per_draw.size(); ++i) {
    const std::string out = d / ("sim" + std::to_string(i));
    const Result sim = run("simulate " + (d / "T/tuned.yaml") + " --scheme error-tracking --no-plots --seed " +
                           std::to_string(first + i) + " --out " + out);
    BOOST_REQUIRE_MESSAGE(sim.code == 0, sim.output);
    std::istringstream rows(read(out + "/iterations.csv"));
    std::string header, line, last;
    std::getline(rows, header);
    while (std::getline(rows, line)) last = line;
    const std::vector<std::string> h = split(header), v = split(last);
    double worst = 0;
    for (size_t c = 0; c < h.size(); ++c)
      if (h[c].rfind("max_abs_q_err_", 0) == 0) worst = std::max(worst, std::stod(v[c]));
    BOOST_TEST(worst == per_draw[i].get<double>(), "held-out draw " << i);
  }
}

BOOST_AUTO_TEST_SUITE_END()
