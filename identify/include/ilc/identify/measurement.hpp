/// \file
/// \brief A measured record of the arm (time, joint angles, torques, optionally velocities), its
/// CSV format, and the documented preprocessing for inverse-dynamics least squares.
///
/// The preprocessing: a zero-phase Butterworth low-pass and second-order differentiation on the
/// uniform sample grid.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ilc/core/types.hpp"

namespace ilc::identify {

/// \brief A measured record of the arm, one row per sample.
struct Measurement {
  std::vector<double> t;  ///< s, strictly increasing, uniform spacing
  Mat q;                  ///< samples x n, rad
  Mat tau;                ///< samples x n, N m
  Mat dq;                 ///< samples x n, rad/s; empty (0 x 0) when the log has no velocities
  /// \brief The number of joints. \return n
  int dof() const { return static_cast<int>(q.cols()); }
  /// \brief The number of samples. \return t.size()
  int samples() const { return static_cast<int>(t.size()); }
};

/// \brief The record's mean step (its grid is uniform).
/// \param m the record
/// \return the step, s
inline double sample_step(const Measurement& m) { return (m.t.back() - m.t.front()) / (m.samples() - 1); }

/// Fewer samples cannot support the filter padding and a meaningful fit.
constexpr int kMinSamples = 50;
/// More samples than ilc identify ever simulates (identification.sample_step is refused when it
/// gives more than 1e7 samples over the record); bounds what reading a log costs: at most
/// kMaxSamples x (1 + 3 n) doubles, 1.7 GB for a 6-joint log with velocities.
constexpr long kMaxSamples = 10000000;
/// \brief The largest measurement file read for an n-joint arm. Larger files are refused before
/// reading.
///
/// kMaxSamples rows of all 1 + 3 n columns at 32 bytes a number (write_measurement_csv writes at
/// most 25 with the comma), plus 1 MiB of comments.
/// \param n joints
/// \return the size, bytes
std::uintmax_t max_measurement_bytes(int n);

/// \brief Reads a log with a header row naming the columns t, q1..qn, tau1..taun and optionally
/// dq1..dqn (all or none), in any order.
///
/// Case-sensitive (spaces around names and numbers are ignored). Lines starting with '#' are
/// comments; blank lines may only end the file.
/// Throws InputError naming the file, the row (1-based line number) and the column for: a
/// missing, unknown or duplicate column, a row with the wrong number of fields, an empty,
/// non-numeric or non-finite field, a time that does not increase, a step that deviates from the
/// median step by more than 1e-6 relative (the filter needs a uniform grid), fewer than
/// kMinSamples or more than kMaxSamples samples; a line longer than ilc::kMaxCsvLineBytes; a file
/// larger than max_measurement_bytes(n); and for a file that cannot be opened. Numbers are
/// ilc::parse_decimal's plain decimals (no hex, inf, nan), subnormals included.
/// \param path the file
/// \param n the arm's joints
/// \return the record
Measurement read_measurement_csv(const std::string& path, int n);

/// \brief Writes the same format (t, q1..qn, tau1..taun[, dq1..dqn]) in shortest round-trip form.
///
/// So read_measurement_csv gives back the same bits; atomically (ilc::write_file_atomic).
/// \param path the file
/// \param m the record
void write_measurement_csv(const std::string& path, const Measurement& m);

/// \brief The zero-phase Butterworth low-pass.
struct FilterOptions {
  double cutoff_hz = 20.0;  ///< Butterworth cutoff of one pass
  int order = 4;            ///< even, 2..8: order/2 second-order sections
};

/// \brief Padding (samples) at each end used by filtfilt_lowpass: 3 * (order + 1), SciPy's
/// default padlen for sosfiltfilt of an even-order Butterworth.
///
/// A signal needs more samples than this.
/// \param o the filter
/// \return the padding, samples
int filter_padlen(const FilterOptions& o);

/// \brief Zero-phase low-pass of each column of x sampled every dt.
///
/// As `scipy.signal.sosfiltfilt(butter(order, cutoff_hz, fs=1/dt, output='sos'), x,
/// padtype='odd', padlen=filter_padlen(o))`:
/// - sections designed by the bilinear transform with prewarping (the analog cutoff is
///   2/dt tan(pi cutoff_hz dt)), each with unit gain at DC;
/// - odd reflection about the end samples (2 x[0] - x[k], k = 1..padlen), which keeps the value
///   and slope continuous at the ends;
/// - each pass starts from the sections' steady state for its first sample (lfilter_zi), so a
///   constant passes unchanged.
///
/// The two passes square the magnitude, |H|^2 = 1 / (1 + (tan(pi f dt) / tan(pi fc dt))^(2 order)):
/// the pair is at -6 dB at cutoff_hz and its -3 dB point is lower (about 0.9 cutoff_hz for order
/// 4). That is the documented behaviour, not corrected here.
/// Throws InputError naming filter.cutoff_hz (not in (0, 1 / (2 dt))), filter.order (odd or not
/// in 2..8, or x has no more rows than the padding) or dt (not positive and finite).
/// \param x samples x columns
/// \param dt the sample step, s
/// \param o the filter
/// \return the filtered columns
Mat filtfilt_lowpass(const Mat& x, double dt, const FilterOptions& o);

/// \brief Derivative of each column of x sampled every dt.
///
/// Central differences inside, one-sided second-order differences (-3 x0 + 4 x1 - x2) / (2 dt)
/// at the ends; error O(dt^2). Needs at least 3 rows (InputError otherwise).
/// \param x samples x columns
/// \param dt the sample step, s
/// \return the derivatives
Mat differentiate(const Mat& x, double dt);

/// \brief Filtered joint kinematics of a record.
struct Kinematics {
  ///@{
  Mat q, dq, ddq;  ///< filtered q and its first two derivatives, samples x n
  ///@}
};

/// \brief q, q' and q'' from a record, filtered.
///
/// q is filtered; dq is the filtered derivative of the filtered q, or the filtered measured dq
/// when the log has it; ddq is the filtered derivative of that dq. Filtering after each
/// differentiation removes the noise the difference amplifies, at the same zero phase for all.
/// The step is the mean step of m.t. Throws InputError for inconsistent sizes, a non-uniform
/// grid or bad options (see filtfilt_lowpass).
/// \param m the record
/// \param o the filter
/// \return the kinematics
Kinematics estimate_kinematics(const Measurement& m, const FilterOptions& o);

}  // namespace ilc::identify
