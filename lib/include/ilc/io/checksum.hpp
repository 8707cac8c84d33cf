/// \file
/// \brief CRC-32: what the output manifests and the tuner's history rows carry, to tell an edited
/// or damaged file from what ilc wrote.
///
/// zlib's: about ten times faster than a byte-wise table, which mattered for the manifests'
/// megabytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ilc {

/// \brief The CRC-32 of `bytes` bytes at `data`.
/// \param data the first byte
/// \param bytes how many
/// \return their CRC-32
std::uint32_t crc32(const void* data, std::size_t bytes);
/// \brief The CRC-32 of the bytes of `s`.
/// \param s the bytes
/// \return their CRC-32
inline std::uint32_t crc32(const std::string& s) { return crc32(s.data(), s.size()); }
/// \brief The CRC-32 of what came before (crc) followed by these bytes; crc32_update(0, ...) =
/// crc32(...).
/// \param crc the CRC-32 of what came before
/// \param data the first byte that follows
/// \param bytes how many follow
/// \return the CRC-32 of the whole
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t bytes);
/// \brief A CRC-32 as text.
/// \param v the value
/// \return eight lower-case hex digits
std::string hex32(std::uint32_t v);

}  // namespace ilc
