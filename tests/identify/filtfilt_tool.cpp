// filtfilt_tool IN OUT DT CUTOFF_HZ ORDER: reads IN (CSV without header, one sample per row, one
// signal per column), writes filtfilt_lowpass of it to OUT in shortest round-trip form.
// Used by filtfilt_reference.py to compare with scipy.signal.sosfiltfilt.
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "ilc/identify/measurement.hpp"
#include "ilc/io/atomic_file.hpp"
#include "ilc/io/csv.hpp"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: filtfilt_tool IN OUT DT CUTOFF_HZ ORDER\n";
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw ilc::InputError(std::string(argv[1]) + ": cannot open");
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      std::vector<double> r;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
      rows.push_back(r);
    }
    ilc::Mat x(static_cast<long>(rows.size()),
               rows.empty() ? 0 : static_cast<long>(rows[0].size()));
    for (long i = 0; i < x.rows(); ++i)
      for (long j = 0; j < x.cols(); ++j)
        x(i, j) = rows[static_cast<size_t>(i)].at(static_cast<size_t>(j));
    ilc::identify::FilterOptions o;
    o.cutoff_hz = std::stod(argv[4]);
    o.order = std::stoi(argv[5]);
    const ilc::Mat y = ilc::identify::filtfilt_lowpass(x, std::stod(argv[3]), o);
    std::string out;
    for (long i = 0; i < y.rows(); ++i) {
      for (long j = 0; j < y.cols(); ++j) {
        if (j > 0) out += ',';
        ilc::append_number(out, y(i, j));
      }
      out += '\n';
    }
    ilc::write_file_atomic(argv[2], out);
  } catch (const std::exception& e) {
    std::cerr << "filtfilt_tool: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
