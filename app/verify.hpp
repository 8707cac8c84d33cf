// `ilc verify`: check Theorem 1's claims on a scenario and write report.json.
#pragma once

#include <optional>
#include <string>

namespace ilc::app {

struct VerifyOptions {
  std::string scenario;  // empty: the embedded paper scenario
  std::optional<int> iterations;
  std::optional<long long> seed;
  std::string out;       // empty: results/<scenario name>_verify
  int property_points = 2000;
  int draws = 1;
  int threads = 0;
  bool falsify = false;
  std::string claim = "lyapunov_decrease";
  int budget = 200;
  std::string algorithm = "LN_SBPLX";
  int shape_knots = 9;
  std::string command_line;
};

// 0 every claim holds, 1 a claim is violated, 2 bad input, 3 the check could not be completed
// (a simulation failed).
int verify(const VerifyOptions& o);

}  // namespace ilc::app
