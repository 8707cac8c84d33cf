// The verifier's entry point: run the scenario's error-tracking scheme, check every claim, and
// rerun any violated claim with refined numerics to tell a real violation from an artefact.
#pragma once

#include <string>
#include <vector>

#include "ilc/sim/scenario.hpp"
#include "ilc/verify/claims.hpp"

namespace ilc::verify {

struct Options {
  int property_points = 2000;  // random states for Properties 1 and 2
};

struct Report {
  Scenario scenario;
  std::vector<Claim> claims;
  bool all_hold = true;
  double wall_seconds = 0.0;
};

Report run(const Scenario& s, const Options& o);

// report.json: every claim, status, margins, worst cases, seed, tolerances, versions.
std::string report_json(const Report& r, const std::string& command_line);

}  // namespace ilc::verify
