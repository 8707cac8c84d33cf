/// \file
/// \brief PNG plots made with gnuplot from the records of a run (the paper's figures 1-19, 30-46).
#pragma once

#include <string>
#include <vector>

#include "ilc/sim/runner.hpp"
#include "ilc/sim/scenario.hpp"

namespace ilc {

/// \brief Whether gnuplot can plot here.
/// \return true when a gnuplot with the pngcairo or png terminal can be run
bool gnuplot_available();

/// \brief One plot as SVG text, for self-contained HTML pages.
///
/// Throws std::runtime_error naming `title` when gnuplot fails.
/// \param title names the plot in messages
/// \param body the gnuplot commands after the terminal settings; in it, `@name@` stands for the
///        data file `name` of `data`
/// \param data (name, text) of each data file (whitespace separated columns), written to
///        scratch_dir and removed afterwards
/// \param width pixels
/// \param height pixels
/// \param scratch_dir where the data files go
/// \return the SVG text
std::string gnuplot_svg(const std::string& title, const std::string& body,
                        const std::vector<std::pair<std::string, std::string>>& data, int width,
                        int height, const std::string& scratch_dir);

/// \brief One plot as a PNG file written atomically.
/// \param png the file
/// \param body as for gnuplot_svg
/// \param data as for gnuplot_svg, the data files written next to `png` and removed afterwards
/// \param width pixels
/// \param height pixels
void gnuplot_png(const std::string& png, const std::string& body,
                 const std::vector<std::pair<std::string, std::string>>& data, int width, int height);

/// \brief Writes the plots into dir (existing), each PNG atomically.
///
/// Throws std::runtime_error naming the plot when gnuplot fails.
/// \param dir the folder
/// \param s the scenario
/// \param runs the schemes' runs
/// \return the paths written
std::vector<std::string> write_plots(const std::string& dir, const Scenario& s,
                                     const std::vector<RunResult>& runs);

}  // namespace ilc
