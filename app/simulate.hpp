// `ilc simulate`: run the scenario's iterations for one or both schemes and write the outputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ilc::app {

struct SimulateOptions {
  std::string scenario;          // empty: the embedded paper scenario
  std::string scheme = "both";   // error-tracking | initial-rectifying | both
  std::optional<int> iterations;
  std::optional<long long> seed;
  std::string out;               // empty: results/<scenario name>
  bool plots = true;
  std::string replay;            // draws.csv to replay instead of drawing from the seed
  std::vector<int> store;        // iterations whose signals are written (default: the scenario's)
  int threads = 0;               // schemes run side by side on this many threads; 0: one per core
  std::string command_line;
};

// Returns the exit code: 0 success, 1 simulation failure, 2 bad input.
int simulate(const SimulateOptions& o);

}  // namespace ilc::app
