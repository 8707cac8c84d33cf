// Small helpers shared by the unit tests: seeded portable uniforms and tolerance checks that
// print the label (index), value, expected value and tolerance on failure.
#pragma once

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <random>

namespace ilc_test {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Uniform on [lo, hi) from a seeded std::mt19937_64, mapped by hand (53 bits) so that the
// numbers are the same with every standard library (std::uniform_real_distribution is not).
inline double uniform(std::mt19937_64& gen, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(gen() >> 11) * 0x1.0p-53);
}

// |value - expected| / (1 + |expected|): relative for large values, absolute for small ones.
inline double mixed_error(double value, double expected) {
  return std::abs(value - expected) / (1.0 + std::abs(expected));
}

}  // namespace ilc_test

// |value - expected| <= tol * (1 + |expected|). `label` is a stream expression naming the case
// and index, e.g. "point " << i << " M(0,1)". NaN never passes.
#define ILC_CHECK_MIXED(label, value, expected, tol)                                        \
  do {                                                                                      \
    const double ilc_v_ = (value), ilc_e_ = (expected), ilc_t_ = (tol);                     \
    const double ilc_d_ = std::abs(ilc_v_ - ilc_e_);                                        \
    BOOST_CHECK_MESSAGE(ilc_d_ <= ilc_t_ * (1.0 + std::abs(ilc_e_)),                        \
                        label << ": value " << std::setprecision(17) << ilc_v_              \
                              << ", expected " << ilc_e_ << ", |diff| " << ilc_d_           \
                              << ", tolerance " << ilc_t_ << " * (1 + |expected|)");        \
  } while (0)

// |value - expected| <= tol. NaN never passes.
#define ILC_CHECK_ABS(label, value, expected, tol)                                          \
  do {                                                                                      \
    const double ilc_v_ = (value), ilc_e_ = (expected), ilc_t_ = (tol);                     \
    const double ilc_d_ = std::abs(ilc_v_ - ilc_e_);                                        \
    BOOST_CHECK_MESSAGE(ilc_d_ <= ilc_t_,                                                   \
                        label << ": value " << std::setprecision(17) << ilc_v_              \
                              << ", expected " << ilc_e_ << ", |diff| " << ilc_d_           \
                              << ", tolerance " << ilc_t_);                                 \
  } while (0)
