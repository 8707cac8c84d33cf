/// \file
/// \brief The median of a sample, shared by identify's timings, draws and time steps.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ilc {

/// \brief The median of a non-empty sample without NaN (an even count averages the middle two).
/// \param v the sample (taken by value: it is sorted)
/// \return its median
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace ilc
