/// \file
/// \brief Base (identifiable) parameters of a model that is linear in a parameter vector theta_s.
///
/// The numerical reduction of Gautier ("Numerical calculation of the base inertial parameters of
/// robots", 1991). On a stack Y of regressor rows at random states, column c of Y is kept when it
/// is not a linear combination of the columns kept before it (tried in a preference order);
/// every other column d is then a combination Y_d = Y_kept K_d, so
///
///     Y theta_s = Y_kept theta_b  with  theta_b = theta_s[kept] + K theta_s[dependent]
///
/// for every state, and W_b = W_s[:, kept] is the base regressor. A base parameter keeps the name
/// of its kept standard parameter; `K` says which dependent parameters are regrouped into it.
#pragma once

#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc {

/// \brief Which standard parameters are base ones, and how the others regroup into them.
struct BaseParameters {
  std::vector<int> kept;       ///< standard indices of the base parameters, in base order
  std::vector<int> dependent;  ///< the others, ascending
  Mat K;                       ///< kept.size() x dependent.size()
  /// Of the greedy test (a column's residual after projection on the kept ones, over the largest
  /// column norm of Y): the smallest among kept columns. A wide gap to largest_dropped_residual
  /// (e.g. 1e-3 against 1e-15) says the rank decision was clear.
  double smallest_kept_residual = 0.0;
  /// Of the same test: the largest among dropped columns.
  double largest_dropped_residual = 0.0;

  /// \brief The number of base parameters. \return kept.size()
  int size() const { return static_cast<int>(kept.size()); }
  /// \brief theta_b = theta_s[kept] + K theta_s[dependent].
  /// \param theta_s a standard parameter vector
  /// \return the base vector with the same Y theta
  Vec to_base(const Vec& theta_s) const;
  /// \brief One standard vector with the same Y theta (theta_b on the kept entries, zero elsewhere).
  /// \param theta_b a base parameter vector
  /// \return the standard vector
  Vec to_standard(const Vec& theta_b) const;
};

/// \brief The reduction of the stack Y.
///
/// A column is dependent when its residual, over the largest column norm of Y, is at most `tol`.
/// Throws InputError when Y has a non-finite entry, `preference` is not a permutation of the
/// columns, or tol is not in (0, 1).
/// \param Y rows: stacked regressor rows, columns: standard parameters
/// \param preference every column once, most preferred first
/// \param tol the relative residual below which a column is dependent
/// \return the kept and dependent columns and K
BaseParameters base_parameters(const Mat& Y, const std::vector<int>& preference,
                               double tol = 1e-8);

}  // namespace ilc
