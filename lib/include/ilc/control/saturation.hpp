/// \file
/// \brief Saturation (9)-(10) and the boundary-layer dead zone (8).
#pragma once

#include <cmath>

namespace ilc {

/// \brief (9): sat_abar(a) = sgn(a) min(|a|, abar). A NaN passes through as NaN.
/// \param a the value
/// \param abar the bound, >= 0
/// \return sat_abar(a)
inline double sat(double a, double abar) { return a > abar ? abar : (a < -abar ? -abar : a); }

/// \brief (10): componentwise on vectors.
/// \tparam In a vector type with size() and operator[]
/// \tparam Out a vector type with operator[], of the same size
/// \param a the values
/// \param abar the bound, >= 0
/// \param[out] out sat_abar(a_i) for every i
template <class In, class Out>
void sat(const In& a, double abar, Out&& out) {
  for (Eigen::Index i = 0; i < a.size(); ++i) out[i] = sat(a[i], abar);
}

/// \brief (8): s_phi = s - phi sat_1(s / phi), exactly zero inside the layer |s| <= phi.
///
/// Exactly: the formula alone leaves rounding of order eps phi there.
/// \param s the sliding variable
/// \param phi the layer's width, > 0
/// \return s_phi
inline double dead_zone(double s, double phi) {
  return std::abs(s) <= phi ? 0.0 : s - phi * sat(s / phi, 1.0);
}

}  // namespace ilc
