#include "ilc/control/learned_signals.hpp"

#include <algorithm>
#include <cmath>

namespace ilc {

LearnedSignals::LearnedSignals(double T, int N, int m, int n)
    : T_(T), N_(N), m_(m), n_(n),
      theta_(static_cast<size_t>(N + 1) * m, 0.0),
      d_(static_cast<size_t>(N + 1) * n, 0.0) {}

void LearnedSignals::set(int i, const Vec& theta, const Vec& dhat) {
  std::copy(theta.data(), theta.data() + m_, &theta_[static_cast<size_t>(i) * m_]);
  std::copy(dhat.data(), dhat.data() + n_, &d_[static_cast<size_t>(i) * n_]);
}

void LearnedSignals::fill_theta(const Vec& theta0) {
  for (int i = 0; i <= N_; ++i)
    std::copy(theta0.data(), theta0.data() + m_, &theta_[static_cast<size_t>(i) * m_]);
}

// a + w (b - a), clamped to [min(a, b), max(a, b)]: rounding alone can otherwise step past a
// sample (e.g. 20.000000000000004 from samples -14.78 and 20), and so past the saturation bound
// that (24) and (26) rely on.
static inline double lerp_within(double a, double b, double w) {
  const double v = a + w * (b - a);
  return std::clamp(v, std::min(a, b), std::max(a, b));
}

void LearnedSignals::interpolate(double t, Vec& theta, Vec& dhat) const {
  const double x = std::clamp(t / T_, 0.0, 1.0) * N_;
  const int i = std::min(static_cast<int>(x), N_ - 1);
  const double w = x - i;
  const double* a = theta_sample(i);
  const double* b = a + m_;
  for (int r = 0; r < m_; ++r) theta[r] = lerp_within(a[r], b[r], w);
  const double* c = d_sample(i);
  const double* d = c + n_;
  for (int j = 0; j < n_; ++j) dhat[j] = lerp_within(c[j], d[j], w);
}

}  // namespace ilc
