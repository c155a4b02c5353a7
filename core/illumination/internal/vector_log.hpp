#pragma once
// A natural logarithm that compilers vectorise (glibc's log() stays a scalar call without -ffast-math).

#include <bit>
#include <cstdint>
#include <numbers>

namespace autocolor::illumination::internal {

// ln x for a positive normal double (no zero, subnormal, infinity or NaN), within ~2 ulp of std::log.
inline double vector_log(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  // x = m · 2^e with m in [√½, √2), so that s below stays small.
  auto exponent = static_cast<std::int64_t>(bits >> 52) - 1023;
  double m = std::bit_cast<double>((bits & 0x000F'FFFF'FFFF'FFFFull) | 0x3FF0'0000'0000'0000ull);
  const bool above = m > std::numbers::sqrt2;
  m = above ? 0.5 * m : m;
  exponent += above;
  // ln m = 2 atanh(s) = 2 (s + s³/3 + s⁵/5 + …), s = (m − 1)/(m + 1), |s| ≤ 0.1716: terms up to s^23
  // leave a relative error below 1e-17.
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double series = 1.0 / 23;
  for (int k = 21; k >= 1; k -= 2) series = series * s2 + 1.0 / k;
  return 2.0 * s * series + static_cast<double>(exponent) * std::numbers::ln2;
}

}  // namespace autocolor::illumination::internal
