// `ilc model`: the arm as the toolkit reads it, at one state, as JSON (a user's first check).
#pragma once

#include <string>
#include <vector>

namespace ilc::app {

struct ModelOptions {
  std::string scenario;                 // empty: the embedded paper scenario
  std::vector<double> q, dq, v, dv;     // dq, v, dv empty: zero
};

// Prints {arm, joints, M, C, G, W, theta, ...} to stdout. 0 done, 2 bad input.
int model(const ModelOptions& o);

}  // namespace ilc::app
