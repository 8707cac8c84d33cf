/// \file
/// \brief The files `ilc verify` writes from a verify::Report.
#pragma once

#include <string>

#include "ilc/front/scenario_file.hpp"
#include "ilc/verify/verify.hpp"

namespace ilc::verify {

/// \brief report.json: every claim, status, margins, worst cases, seed, tolerances, versions.
/// \param r the report
/// \param command_line the command that ran
/// \return the file's text
std::string report_json(const Report& r, const std::string& command_line);

/// \brief report.html: one self-contained page (inline SVG plots made with gnuplot in scratch_dir).
///
/// The claims table, the Monte Carlo table, margins against iteration, L_k(t) for several k, the
/// worst case's signals and the commands that replay it.
/// \param r the report
/// \param command_line the command that ran
/// \param scenario_arg the scenario as the command named it, for the replay commands
/// \param scratch_dir where gnuplot's data files go
/// \return the page's text
std::string report_html(const Report& r, const std::string& command_line,
                        const std::string& scenario_arg, const std::string& scratch_dir);

/// \brief Everything `ilc verify` writes into dir.
///
/// report.json, report.html (with gnuplot; without it a note on stderr) and, after --falsify,
/// worst_case.yaml, the scenario that replays the worst case (with `file`'s other sections, the
/// tuning and identification sections as read).
/// \param dir the folder
/// \param r the report
/// \param command_line the command that ran
/// \param scenario_arg the scenario as the command named it
/// \param file the scenario file as read
void write_verify_outputs(const std::string& dir, const Report& r, const std::string& command_line,
                          const std::string& scenario_arg, const ScenarioFile& file);

}  // namespace ilc::verify
