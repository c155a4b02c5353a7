#pragma once
// Byte encodings the store shares between its tables and its export document: arrays of doubles as
// zstd-compressed little-endian float64, and base64 (RFC 4648, padded) for binary parts of JSON.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace autocolor::db::internal {

using Bytes = std::vector<std::uint8_t>;

// zstd at a fixed level, so the same doubles always give the same bytes (the export round trip relies on it).
Bytes encode_doubles(std::span<const double> values);

// Throws std::invalid_argument saying what is wrong unless `bytes` is one zstd frame that declares and holds
// exactly `count` float64 values. Nothing is allocated before the declared size is checked.
std::vector<double> decode_doubles(std::span<const std::uint8_t> bytes, std::size_t count);

std::string base64_encode(std::span<const std::uint8_t> bytes);

// Strict: padded, no whitespace, no characters outside the alphabet, unused bits zero (so each byte string
// has exactly one text). Throws std::invalid_argument naming the offending position.
Bytes base64_decode(std::string_view text);

}  // namespace autocolor::db::internal
