// `ilc tune`: search the gains of the scenario's tuning section and write tuned.yaml.
#pragma once

#include <optional>
#include <string>

namespace ilc::app {

struct TuneOptions {
  std::string scenario;  // empty: the embedded paper scenario
  std::optional<std::string> algorithm, objective;
  std::optional<int> max_evals, draws;
  std::optional<double> max_seconds;
  std::optional<long long> seed;
  int threads = 0;
  std::string out;       // empty: results/<scenario name>_tune_<objective>
  bool resume = false;
  bool plots = true;
  std::string command_line;
};

// 0 tuned gains that meet every limit, 1 the search ended without a point that meets them
// (outputs still written), 2 bad input, 3 could not complete.
int tune(const TuneOptions& o);

}  // namespace ilc::app
