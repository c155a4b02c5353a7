#include "db/internal/codec.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace autocolor::db::internal {
namespace {

TEST(CodecTest, Base64MatchesRfc4648Vectors) {
  const std::vector<std::pair<std::string, std::string>> vectors = {
      {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    const Bytes bytes(plain.begin(), plain.end());
    EXPECT_EQ(base64_encode(bytes), encoded);
    EXPECT_EQ(base64_decode(encoded), bytes) << encoded;
  }
}

TEST(CodecTest, Base64RejectsEverythingButTheCanonicalText) {
  for (const char* bad : {"Zg=", "Zg", "Zh==", "Zm9=", "Z===", "Zm 9v", "Zm9v\n", "Zg==Zm9v", "Zm9*", "===="})
    EXPECT_THROW(base64_decode(bad), std::invalid_argument) << bad;
}

TEST(CodecTest, Base64RoundTripsRandomBytes) {
  std::mt19937_64 rng(5);
  for (std::size_t size = 0; size < 64; ++size) {
    Bytes bytes(size);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    EXPECT_EQ(base64_decode(base64_encode(bytes)), bytes);
  }
}

TEST(CodecTest, DoublesRoundTripBitExactlyAndCheckTheirCount) {
  std::vector<double> values = {0.0, -0.0, 1.0 / 3.0, std::numeric_limits<double>::denorm_min(), 1e308};
  const Bytes blob = encode_doubles(values);
  EXPECT_EQ(blob, encode_doubles(values)) << "the encoding must be deterministic";
  const auto back = decode_doubles(blob, values.size());
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(std::signbit(back[i]), std::signbit(values[i]));
  EXPECT_EQ(std::memcmp(back.data(), values.data(), values.size() * sizeof(double)), 0);
  EXPECT_THROW(decode_doubles(blob, values.size() + 1), std::invalid_argument);
  EXPECT_THROW(decode_doubles(Bytes(blob.begin(), blob.end() - 1), values.size()), std::invalid_argument);
  Bytes trailing = blob;
  trailing.push_back(0);
  EXPECT_THROW(decode_doubles(trailing, values.size()), std::invalid_argument);
  EXPECT_THROW(decode_doubles(Bytes{1, 2, 3}, 1), std::invalid_argument);
}

// The export document relies on nlohmann writing doubles that parse back to the same bits.
TEST(CodecTest, JsonDoublesRoundTripExactly) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 100000; ++i) {
    double x = std::bit_cast<double>(rng());
    if (!std::isfinite(x)) continue;
    if (i % 2) x = std::ldexp(static_cast<double>(rng() >> 11), -53) * 1000;  // ordinary magnitudes too
    const double back = nlohmann::json::parse(nlohmann::json(x).dump()).get<double>();
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(x)) << nlohmann::json(x).dump();
  }
}

}  // namespace
}  // namespace autocolor::db::internal
