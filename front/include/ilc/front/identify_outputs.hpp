/// \file
/// \brief The files of `ilc identify` (docs/guide/identify.md, "Outputs"), written from what
/// identify::identify computed.
///
/// data.csv, validation_data.csv, residuals.csv, estimates.csv, validation_torque.csv, the
/// comparison's learned_theta.csv and j_history.csv, report.json, and the plots.
#pragma once

#include <string>

#include "ilc/identify/identify.hpp"

namespace ilc {

/// \brief What only the files need: identify computes the same without them.
struct IdentifyWriteOptions {
  bool plots = true;         ///< the PNGs (gnuplot)
  std::string command_line;  ///< recorded in report.json
};

/// \brief Writes every output into dir, each file atomically.
///
/// Throws std::runtime_error naming the plot when gnuplot fails.
/// \param dir an existing folder (the program's staged output, ilc/front/output_folder.hpp)
/// \param s the scenario
/// \param o the options identify ran with
/// \param r its result
/// \param w plots and the command line
void write_identify_outputs(const std::string& dir, const Scenario& s, const identify::IdentifyOptions& o,
                            const identify::IdentifyResult& r, const IdentifyWriteOptions& w);

}  // namespace ilc
