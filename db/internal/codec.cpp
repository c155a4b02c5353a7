#include "db/internal/codec.hpp"

#include <array>
#include <bit>
#include <cstring>
#include <stdexcept>

#include <zstd.h>

namespace autocolor::db::internal {
namespace {

static_assert(std::endian::native == std::endian::little, "the encodings are little-endian; add byte swaps here");

constexpr int kCompressionLevel = 3;
constexpr std::string_view kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<int, 256> decoding_table() {
  std::array<int, 256> table{};
  table.fill(-1);
  for (std::size_t i = 0; i < kAlphabet.size(); ++i) table[static_cast<unsigned char>(kAlphabet[i])] = static_cast<int>(i);
  return table;
}
constexpr std::array<int, 256> kDecoding = decoding_table();

}  // namespace

Bytes encode_doubles(std::span<const double> values) {
  const std::size_t raw_size = values.size_bytes();
  Bytes out(ZSTD_compressBound(raw_size));
  const std::size_t size = ZSTD_compress(out.data(), out.size(), values.data(), raw_size, kCompressionLevel);
  if (ZSTD_isError(size)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(size));
  out.resize(size);
  return out;
}

std::vector<double> decode_doubles(std::span<const std::uint8_t> bytes, std::size_t count) {
  const std::size_t expected = count * sizeof(double);
  const unsigned long long declared = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) throw std::invalid_argument("not zstd-compressed data");
  if (declared == ZSTD_CONTENTSIZE_UNKNOWN) throw std::invalid_argument("zstd frame without a declared size");
  if (declared != expected)
    throw std::invalid_argument("holds " + std::to_string(declared / sizeof(double)) + " values (" +
                                std::to_string(declared) + " bytes), expected " + std::to_string(count));
  const std::size_t frame_size = ZSTD_findFrameCompressedSize(bytes.data(), bytes.size());
  if (ZSTD_isError(frame_size)) throw std::invalid_argument(std::string("corrupt zstd frame: ") + ZSTD_getErrorName(frame_size));
  if (frame_size != bytes.size())
    throw std::invalid_argument(std::to_string(bytes.size() - frame_size) + " bytes after the zstd frame");
  std::vector<double> values(count);
  const std::size_t got = ZSTD_decompress(values.data(), expected, bytes.data(), bytes.size());
  if (ZSTD_isError(got)) throw std::invalid_argument(std::string("corrupt zstd frame: ") + ZSTD_getErrorName(got));
  if (got != expected) throw std::invalid_argument("zstd frame holds fewer bytes than it declares");
  return values;
}

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = std::uint32_t{bytes[i]} << 16 | std::uint32_t{bytes[i + 1]} << 8 | bytes[i + 2];
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[(v >> shift) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    const std::uint32_t v = std::uint32_t{bytes[i]} << 16 | (rest == 2 ? std::uint32_t{bytes[i + 1]} << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

Bytes base64_decode(std::string_view text) {
  if (text.size() % 4 != 0)
    throw std::invalid_argument("base64 length " + std::to_string(text.size()) + " is not a multiple of 4 (truncated?)");
  std::size_t padding = 0;
  if (!text.empty() && text.back() == '=') padding = text[text.size() - 2] == '=' ? 2 : 1;
  Bytes out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t at = i + k;
      const bool pad_here = last && k >= 4 - padding;
      const int digit = pad_here ? (text[at] == '=' ? 0 : -1) : kDecoding[static_cast<unsigned char>(text[at])];
      if (digit < 0) throw std::invalid_argument("invalid base64 character at offset " + std::to_string(at));
      v = v << 6 | static_cast<std::uint32_t>(digit);
    }
    const std::size_t produced = last ? 3 - padding : 3;
    if (last && padding > 0 && (v & ((1u << (8 * padding)) - 1)) != 0)
      throw std::invalid_argument("base64 padding bits are not zero at offset " + std::to_string(i));
    for (std::size_t k = 0; k < produced; ++k) out.push_back(static_cast<std::uint8_t>(v >> (16 - 8 * k)));
  }
  return out;
}

}  // namespace autocolor::db::internal
