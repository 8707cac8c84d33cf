/// \file
/// \brief `ilc tune` in an output folder: the tuner's run with its history.csv kept as it goes.
///
/// So that --resume continues an interrupted run; then tuned.yaml, summary.json, convergence.png
/// and tuned_simulation/ (docs/guide/tune.md).
#pragma once

#include <string>

#include "ilc/front/scenario_file.hpp"
#include "ilc/tuner/tune.hpp"

namespace ilc {

/// \brief `ilc tune`'s options.
struct TuneRunOptions {
  std::string out;          ///< output folder
  bool resume = false;      ///< continue the interrupted run in out (same setup)
  int threads = 0;          ///< per candidate's draws; 0: all cores. Results do not depend on it.
  bool plots = true;        ///< convergence.png and tuned_simulation/ (with gnuplot)
  bool progress = true;     ///< a progress line on stderr
  std::string command_line;  ///< recorded in the outputs
};

/// \brief Tunes f.scenario as f.tuning says; setup.yaml and tuned.yaml keep f's other sections as
/// read.
///
/// InputError for a bad setup (tuner::check_setup), an --out that holds something else, or a
/// --resume whose setup or history differs; tuner::TimeLimitReached and ilc::Interrupted leave a
/// resumable folder.
/// \param f the scenario file
/// \param o the folder and options
/// \return what the tuner found
tuner::TuneResult tune_in_folder(const ScenarioFile& f, const TuneRunOptions& o);

}  // namespace ilc
