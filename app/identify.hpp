// `ilc identify`: the arm's parameters by Ceres, compared with what the adaptive law learns.
#pragma once

#include <optional>
#include <string>

namespace ilc::app {

struct IdentifyCliOptions {
  std::string scenario;  // empty: the embedded paper scenario
  std::string data;      // a user's log; empty: synthetic
  std::optional<double> noise, torque_noise;  // unset: the scenario's identification section
  std::string method = "both";
  long long seed = 1;
  std::optional<double> cutoff;
  std::string loss = "none";
  double loss_scale = 1.0;
  bool compare = true;
  int ilc_draws = 8;
  bool plots = true;
  std::string out;       // empty: results/<scenario name>_identify
  std::string command_line;
};

// 0 done, 1 an estimate did not converge (outputs still written), 2 bad input or data, 3 could
// not complete (a simulation or Ceres failed).
int identify(const IdentifyCliOptions& o);

}  // namespace ilc::app
