#pragma once
// Cheap draws from a caller's std::mt19937_64 for the filter's inner loops: uniforms from the top 53 bits, normals
// by Box–Muller in pairs. Same generator state in, same numbers out.

#include <cmath>
#include <numbers>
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
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform01(rng)));  // 1 − u avoids log(0)
    const double angle = 2.0 * std::numbers::pi * uniform01(rng);
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace autocolor::localization::internal
