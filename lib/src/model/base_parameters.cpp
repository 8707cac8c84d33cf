#include "ilc/model/base_parameters.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace ilc {

Vec BaseParameters::to_base(const Vec& theta_s) const {
  check_size("standard parameters", theta_s.size(),
             static_cast<Eigen::Index>(kept.size() + dependent.size()));
  // A sum that cancels to rounding (e.g. the products of inertia of a link rotated by pi/2) is
  // 0, so that a zero base parameter reads as 0, not 1e-18.
  Vec b(size());
  for (int i = 0; i < size(); ++i) {
    double v = theta_s[kept[i]], size_of_terms = std::abs(v);
    for (std::size_t d = 0; d < dependent.size(); ++d) {
      const double t = K(i, static_cast<Eigen::Index>(d)) * theta_s[dependent[d]];
      v += t;
      size_of_terms += std::abs(t);
    }
    b[i] = std::abs(v) <= 1e-12 * size_of_terms ? 0.0 : v;
  }
  return b;
}

Vec BaseParameters::to_standard(const Vec& theta_b) const {
  check_size("base parameters", theta_b.size(), size());
  Vec s = Vec::Zero(static_cast<Eigen::Index>(kept.size() + dependent.size()));
  for (int i = 0; i < size(); ++i) s[kept[i]] = theta_b[i];
  return s;
}

BaseParameters base_parameters(const Mat& Y, const std::vector<int>& preference, double tol) {
  const int cols = static_cast<int>(Y.cols());
  if (!(tol > 0.0 && tol < 1.0)) throw InputError("base parameters: tol must be in (0, 1)");
  if (!Y.allFinite()) throw InputError("base parameters: the stacked regressor is not finite");
  std::vector<int> sorted = preference;
  std::sort(sorted.begin(), sorted.end());
  bool perm = static_cast<int>(sorted.size()) == cols;
  for (int i = 0; perm && i < cols; ++i) perm = sorted[i] == i;
  if (!perm) throw InputError("base parameters: the preference order is not a permutation");

  // Greedy modified Gram-Schmidt with one re-orthogonalisation (the basis stays orthonormal to
  // rounding, so a residual of 1e-14 really means dependent).
  // Residuals are measured against the largest column: a column that is zero but for rounding
  // (a parameter that never acts, e.g. a product of inertia of a link that only spins) is
  // dependent, though its own noise is independent of everything.
  BaseParameters b;
  Mat Q(Y.rows(), 0);
  b.smallest_kept_residual = INFINITY;
  double scale = 0.0;
  for (int c = 0; c < cols; ++c) scale = std::max(scale, Y.col(c).norm());
  for (int c : preference) {
    if (scale == 0.0) break;
    Vec r = Y.col(c);
    for (int pass = 0; pass < 2; ++pass)
      for (int k = 0; k < Q.cols(); ++k) r -= Q.col(k).dot(r) * Q.col(k);
    const double rel = r.norm() / scale;
    if (rel > tol) {
      b.kept.push_back(c);
      Q.conservativeResize(Eigen::NoChange, Q.cols() + 1);
      Q.col(Q.cols() - 1) = r / r.norm();
      b.smallest_kept_residual = std::min(b.smallest_kept_residual, rel);
    } else {
      b.largest_dropped_residual = std::max(b.largest_dropped_residual, rel);
    }
  }
  std::vector<bool> is_kept(cols, false);
  for (int c : b.kept) is_kept[c] = true;
  for (int c = 0; c < cols; ++c)
    if (!is_kept[c]) b.dependent.push_back(c);

  // K from least squares Y_kept K = Y_dep; entries below 1e-10 of the largest are rounding.
  Mat Yk(Y.rows(), b.size()), Yd(Y.rows(), static_cast<Eigen::Index>(b.dependent.size()));
  for (int i = 0; i < b.size(); ++i) Yk.col(i) = Y.col(b.kept[i]);
  for (std::size_t d = 0; d < b.dependent.size(); ++d) Yd.col(d) = Y.col(b.dependent[d]);
  b.K = b.size() > 0 ? Mat(Yk.colPivHouseholderQr().solve(Yd))
                     : Mat::Zero(0, static_cast<Eigen::Index>(b.dependent.size()));
  const double big = b.K.size() > 0 ? b.K.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < b.K.size(); ++i)
    if (std::abs(b.K.data()[i]) <= 1e-10 * std::max(big, 1.0)) b.K.data()[i] = 0.0;
  if (b.kept.empty()) b.smallest_kept_residual = 0.0;
  return b;
}

}  // namespace ilc
