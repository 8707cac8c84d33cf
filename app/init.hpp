// `ilc init`: a commented starting scenario for a URDF arm, checked by running it.
#pragma once

#include <string>

namespace ilc::app {

struct InitOptions {
  std::string urdf, base, tip;
  std::string name;  // empty: from the URDF file's name
  std::string out;   // empty: stdout
};

// Writes the scenario (stdout or `out`, never over an existing file) and runs the error-tracking
// scheme on it as a check, reporting the cost and the peaks against the limits on stderr. Returns 0 done, 1 the
// check run failed (the scenario is still written, to be edited), 2 bad input, 3 could not complete.
int init(const InitOptions& o);

}  // namespace ilc::app
