// The files of an identification folder, written from what identify() computed (never from
// inside a solver): data.csv, validation_data.csv, residuals.csv, estimates.csv,
// validation_torque.csv, the comparison's CSVs, report.json and the plots. Internal to identify/.
#pragma once

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ilc/identify/identify.hpp"
#include "ilc/identify/synthetic.hpp"
#include "ilc/io/csv.hpp"

namespace ilc::identify {

struct OutputInputs {
  const Scenario& s;
  const IdentifyOptions& o;
  const Manipulator& arm;
  const Measurement& fit;
  const Measurement& val;
  const FilterOptions& filter;
  const OutputErrorOptions& oe;
  const SyntheticData* syn;        // synthetic data: the fitted record's truth; null for a log
  const ExcitationSpec* excitation;  // synthetic data: the design's limits; null for a log
  double q_noise, tau_noise;       // synthetic noise levels used (NaN for a log)
  const Comparison* comparison;    // null without the comparison
};

// Writes every output into dir (an existing, staged folder).
void write_outputs(const std::string& dir, const OutputInputs& in, const IdentifyResult& res);

inline double sample_step(const Measurement& m) { return (m.t.back() - m.t.front()) / (m.samples() - 1); }

inline nlohmann::json vec_json(const Vec& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// The median (an even count averages the middle two).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

inline std::string num(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace ilc::identify
