// Saturation (9)-(10) and the boundary-layer dead zone (8).
#pragma once

#include <cmath>

namespace ilc {

// (9): sat_abar(a) = sgn(a) min(|a|, abar). A NaN passes through as NaN.
inline double sat(double a, double abar) { return a > abar ? abar : (a < -abar ? -abar : a); }

// (10): componentwise on vectors.
template <class In, class Out>
void sat(const In& a, double abar, Out&& out) {
  for (Eigen::Index i = 0; i < a.size(); ++i) out[i] = sat(a[i], abar);
}

// (8): s_phi = s - phi sat_1(s / phi), exactly zero inside the layer |s| <= phi (the formula
// alone leaves rounding of order eps phi there).
inline double dead_zone(double s, double phi) {
  return std::abs(s) <= phi ? 0.0 : s - phi * sat(s / phi, 1.0);
}

}  // namespace ilc
