// PNG plots made with gnuplot from the records of a run (the paper's figures 1-19, 30-46).
#pragma once

#include <string>
#include <vector>

#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc {

// True when a gnuplot with the pngcairo or png terminal can be run.
bool gnuplot_available();

// Writes the plots into dir (existing), each PNG atomically; returns the paths written.
// Throws std::runtime_error naming the plot when gnuplot fails.
std::vector<std::string> write_plots(const std::string& dir, const Scenario& s,
                                     const std::vector<RunResult>& runs);

}  // namespace ilc
