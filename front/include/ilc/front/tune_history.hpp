/// \file
/// \brief history.csv: one row per evaluation of the tuner, appended and flushed as the run goes.
///
/// In shortest round-trip decimals, so that --resume replays the interrupted run bit for bit. Each
/// row ends with the CRC-32 of the rest of it: --resume refuses a row that was edited.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "ilc/tuner/tune.hpp"

namespace ilc::tuner {


/// \brief The header for n joints and these parameter names.
/// \param parameters the searched gains' names
/// \param n joints
/// \return the header line
std::string history_header(const std::vector<std::string>& parameters, int n);
/// \brief One row, with its CRC-32.
/// \param r the evaluation
/// \return the line
std::string history_line(const HistoryRow& r);

/// \brief Reads the complete rows of a history file written with this header.
///
/// A row that does not parse, or whose checksum does not match, is an InputError naming the row
/// (and the column).
/// \param path the file
/// \param parameters the searched gains' names
/// \param n joints
/// \param[out] dropped_partial whether a last line cut short by an interruption was dropped
/// \param[out] complete_bytes when not null: where that line starts, the length to truncate the
///        file to
/// \return the rows
std::vector<HistoryRow> read_history(const std::string& path, const std::vector<std::string>& parameters,
                                     int n, bool& dropped_partial, long* complete_bytes = nullptr);

/// \brief Appends rows, flushing each, so an interrupted run loses at most the row being written.
class HistoryWriter {
 public:
  /// \brief Opens path for appending.
  /// \param path the file
  /// \param header its header line
  /// \param fresh create it with the header (truncating)
  /// \param keep_bytes >= 0 without `fresh`: first truncate the file to this length
  ///        (read_history's complete_bytes); -1: keep it whole
  HistoryWriter(const std::string& path, const std::string& header, bool fresh, long keep_bytes = -1);
  /// \brief Closes the file.
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  /// \brief Appends one row and flushes it. \param r the evaluation
  void append(const HistoryRow& r);

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

}  // namespace ilc::tuner
