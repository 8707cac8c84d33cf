#include "ilc/control/learned_signals.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ilc {

LearnedSignals::LearnedSignals(double T, int N, int m, int n, int layer_levels)
    : h_(T / N), N_(N), L_(layer_levels), m_(m), n_(n) {
  if (N < 1 || layer_levels < 0 || layer_levels > 60 || !(T > 0))
    throw std::invalid_argument("LearnedSignals: needs T > 0, N >= 1, layer_levels in 0..60");
  t_.reserve(static_cast<size_t>(N + 1 + L_));
  t_.push_back(0.0);
  for (int l = L_; l >= 1; --l) t_.push_back(std::ldexp(h_, -l));
  for (int i = 1; i <= N; ++i) t_.push_back(T * i / N);
  const size_t rows = t_.size();
  theta_.assign(rows * m_, 0.0);
  d_.assign(rows * n_, 0.0);
  dtheta_.assign(rows * m_, 0.0);
  dd_.assign(rows * n_, 0.0);
}

void LearnedSignals::set(int i, const Vec& theta, const Vec& dhat) {
  std::copy(theta.data(), theta.data() + m_, &theta_[static_cast<size_t>(i) * m_]);
  std::copy(dhat.data(), dhat.data() + n_, &d_[static_cast<size_t>(i) * n_]);
  finished_ = false;
}

void LearnedSignals::fill_theta(const Vec& theta0) {
  for (int i = 0; i < num_samples(); ++i)
    std::copy(theta0.data(), theta0.data() + m_, &theta_[static_cast<size_t>(i) * m_]);
  finished_ = false;
}

namespace {

inline int sign(double v) { return (v > 0) - (v < 0); }

// Fritsch-Carlson slopes of the PCHIP interpolant (Fritsch & Butland's weighted harmonic mean
// inside, SciPy's PchipInterpolator's one-sided three-point rule at the ends), for the w columns
// of the row-major y on the nodes t.
void pchip_slopes(const std::vector<double>& t, const std::vector<double>& y, int w,
                  std::vector<double>& d) {
  const int K = static_cast<int>(t.size());
  auto Y = [&](int i, int c) { return y[static_cast<size_t>(i) * w + c]; };
  auto D = [&](int i, int c) -> double& { return d[static_cast<size_t>(i) * w + c]; };
  auto H = [&](int i) { return t[static_cast<size_t>(i + 1)] - t[static_cast<size_t>(i)]; };
  for (int c = 0; c < w; ++c) {
    auto delta = [&](int i) { return (Y(i + 1, c) - Y(i, c)) / H(i); };
    if (K == 2) {
      D(0, c) = D(1, c) = delta(0);
      continue;
    }
    for (int i = 1; i + 1 < K; ++i) {
      const double a = delta(i - 1), b = delta(i);
      if (sign(a) != sign(b) || a == 0 || b == 0) {  // signs, not a * b: that underflows
        D(i, c) = 0.0;
      } else {
        const double w1 = 2 * H(i) + H(i - 1), w2 = H(i) + 2 * H(i - 1);
        D(i, c) = (w1 + w2) / (w1 / a + w2 / b);
      }
    }
    auto edge = [](double h0, double h1, double d0, double d1) {
      const double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
      if (sign(s) != sign(d0)) return 0.0;
      if (sign(d0) != sign(d1) && std::abs(s) > 3 * std::abs(d0)) return 3 * d0;
      return s;
    };
    D(0, c) = edge(H(0), H(1), delta(0), delta(1));
    D(K - 1, c) = edge(H(K - 2), H(K - 3), delta(K - 2), delta(K - 3));
  }
}

// The cubic Hermite value at u in [0, 1] of an interval of length H, clamped to [min(a, b),
// max(a, b)]: the interpolant is monotone there, and rounding alone must not step past a sample
// (e.g. 20.000000000000004 from samples -14.78 and 20), and so past the saturation bound that
// (24) and (26) rely on.
inline double hermite(double a, double b, double da, double db, double H, double u) {
  const double u2 = u * u, u3 = u2 * u;
  const double v = (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * H * da + (3 * u2 - 2 * u3) * b +
                   (u3 - u2) * H * db;
  return std::clamp(v, std::min(a, b), std::max(a, b));
}

}  // namespace

void LearnedSignals::finish() {
  pchip_slopes(t_, theta_, m_, dtheta_);
  pchip_slopes(t_, d_, n_, dd_);
  finished_ = true;
}

int LearnedSignals::interval(double t) const {
  if (t >= h_) return L_ + std::min(static_cast<int>(t / h_), N_ - 1);
  int i = L_;  // [h/2, h), then down the layer
  while (i > 0 && t < t_[static_cast<size_t>(i)]) --i;
  return i;
}

void LearnedSignals::interpolate(double t, Vec& theta, Vec& dhat) const {
  if (!finished_ || t_.empty())
    throw std::logic_error("LearnedSignals: interpolate() needs nodes, and finish() after the last set()");
  t = std::clamp(t, 0.0, t_.back());
  const int i = interval(t);
  const double t0 = t_[static_cast<size_t>(i)], H = t_[static_cast<size_t>(i + 1)] - t0;
  const double u = std::clamp((t - t0) / H, 0.0, 1.0);
  const size_t a = static_cast<size_t>(i) * m_, b = a + m_;
  for (int r = 0; r < m_; ++r)
    theta[r] = hermite(theta_[a + r], theta_[b + r], dtheta_[a + r], dtheta_[b + r], H, u);
  const size_t c = static_cast<size_t>(i) * n_, e = c + n_;
  for (int j = 0; j < n_; ++j) dhat[j] = hermite(d_[c + j], d_[e + j], dd_[c + j], dd_[e + j], H, u);
}

}  // namespace ilc
