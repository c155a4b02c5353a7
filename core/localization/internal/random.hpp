#pragma once
// Cheap draws from a caller's std::mt19937_64 for the filter's inner loops: uniforms from the top 53 bits,
// normals by Marsaglia's polar method in pairs (one generator call per attempt). Same state in, same numbers out.

#include <cmath>
#include <cstdint>
#include <random>

namespace autocolor::localization::internal {

inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

class NormalSampler {
 public:
  double operator()(std::mt19937_64& rng) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      const std::uint64_t bits = rng();  // two 32-bit uniforms in (-1, 1)
      u = static_cast<double>(static_cast<std::uint32_t>(bits)) * 0x1.0p-31 - 1.0;
      v = static_cast<double>(static_cast<std::uint32_t>(bits >> 32)) * 0x1.0p-31 - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * scale;
    has_spare_ = true;
    return u * scale;
  }

 private:
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace autocolor::localization::internal
