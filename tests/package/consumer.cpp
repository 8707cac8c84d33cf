// Links the installed ilc package and runs one iteration of the embedded paper scenario.
#include <cstdio>

#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario_yaml.hpp"

int main() {
  ilc::Scenario s = ilc::paper_scenario();
  s.iterations = 1;
  const auto r = ilc::run_scheme(s, ilc::Scheme::kErrorTracking, ilc::draw_uniform(2, 1, s.seed));
  std::printf("J_0 = %g\n", r.records[0].J);
  return r.records[0].J > 0 ? 0 : 1;
}
