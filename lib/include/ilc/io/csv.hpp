/// \file
/// \brief Numbers in text files, both ways, and the size bounds that input readers share.
///
/// Writing: the shortest text that reads back to the same double (std::to_chars), so replayed
/// draws and re-read signals are bit-identical. Reading: one strict decimal syntax for every input
/// file (scenario YAML, draws.csv, measurement logs), so a number means the same everywhere and
/// nothing a C library happens to accept (hex floats, "inf", leading spaces, "1_000") slips
/// through.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>

namespace ilc {

/// \brief Appends the shortest text that reads back to the same double (std::to_chars).
/// \param out the text to append to
/// \param v the number
void append_number(std::string& out, double v);
/// \brief Appends an integer in decimal.
/// \param out the text to append to
/// \param v the number
void append_number(std::string& out, long v);

/// \brief What parse_decimal() made of a text.
enum class DecimalStatus {
  kOk,          ///< a decimal number in the range of normal doubles (or zero)
  kNotDecimal,  ///< not `[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?`, all of the text
  kOverflow,    ///< beyond the largest finite double (about 1.8e308)
  kUnderflow,   ///< nonzero digits that round to 0 (e.g. 1e-400)
  kSubnormal,   ///< nonzero, below the smallest normal double (about 2.2e-308): reduced precision
};

/// \brief Reads all of `text` as a plain decimal number.
///
/// An optional sign, digits with an optional '.', an optional exponent; the YAML 1.2 core schema's
/// int and float without .inf/.nan, and everything append_number writes. Nothing else: no spaces,
/// no hex or octal, no '_', no inf/nan. Rounds to nearest (std::from_chars).
/// \param text the whole text of the number
/// \param[out] value set for kOk and kSubnormal (a reader that must read back what append_number
///                   wrote, e.g. 5e-324, accepts kSubnormal)
/// \return what the text is
DecimalStatus parse_decimal(std::string_view text, double& value);

/// \brief Why a status is not kOk, for messages ("must be a decimal number ...").
/// \param status a status of parse_decimal()
/// \return the reason; "" for kOk
std::string decimal_problem(DecimalStatus status);

/// \brief Text input bounds: the longest line a CSV reader accepts, in bytes.
///
/// A row of any CSV file the toolkit reads has at most 1 + 3 kMaxDof = 49 cells (draws.csv: k,
/// r1..r48; a measurement log: t, q, tau, dq of 16 joints), each a double's text of at most 24
/// bytes as append_number writes it (-2.2250738585072014e-308): under 1.3 KB. 64 KiB leaves room
/// for wider formatting and long comment lines, and bounds what one line costs.
constexpr std::size_t kMaxCsvLineBytes = 64 * 1024;

/// \brief std::getline that stops at max_bytes.
///
/// Throws InputError("<what>: row <row>, column -: the line is longer than <max_bytes> bytes ...")
/// as soon as a line is longer, before reading the rest.
/// \param in the input
/// \param[out] line the next line, without its `'\n'`
/// \param max_bytes the longest line accepted
/// \param what names the input in the message
/// \param row the line's number, for the message
/// \return true when a line was read; false at the end of input
bool read_line_bounded(std::istream& in, std::string& line, std::size_t max_bytes, const std::string& what,
                       long row);

/// \brief Refuses a file that is too large before anything is read.
///
/// Throws InputError("<path>: <size> bytes: larger than the limit of <limit> bytes for <what>")
/// when the regular file `path` is larger than `limit`. Nothing for a path that is not a regular
/// file or cannot be sized (the caller's open reports a missing file; a reader of pipes must bound
/// what it reads itself).
/// \param path the file
/// \param limit the largest size accepted, bytes
/// \param what names the kind of file in the message
void check_file_size(const std::string& path, std::uintmax_t limit, const std::string& what);

}  // namespace ilc
