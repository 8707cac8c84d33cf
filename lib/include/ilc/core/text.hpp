/// \file
/// \brief Checks on text that comes from users (scenario files, command-line arguments) before it
/// goes into outputs that hold only UTF-8 (JSON, CSV headers, plot titles).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ilc {

/// \brief Where `text` stops being well-formed UTF-8.
///
/// Well-formed as RFC 3629 / Unicode Table 3-7 say: no overlong forms, no surrogates
/// U+D800..U+DFFF, nothing above U+10FFFF, no truncated sequence. A NUL byte is valid UTF-8
/// (U+0000).
/// \param text the text to check
/// \return the byte offset (from 0) of the first byte of `text` that does not start or continue a
///         well-formed UTF-8 sequence, or std::string::npos when all of `text` is UTF-8
std::size_t invalid_utf8_offset(std::string_view text);

/// \brief Whether all of `text` is well-formed UTF-8 (invalid_utf8_offset()).
/// \param text the text to check
/// \return true when it is
inline bool is_valid_utf8(std::string_view text) { return invalid_utf8_offset(text) == std::string::npos; }

}  // namespace ilc
