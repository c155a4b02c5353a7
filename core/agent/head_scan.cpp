#include "core/agent/head_scan.hpp"

#include <cassert>
#include <cmath>

namespace autocolor::agent {

world::HeadAngles HeadScan::at(double time_s) const {
  assert(period_s > 0);
  const double phase = time_s / period_s - std::floor(time_s / period_s);  // [0, 1)
  // 0 → centre, 0.25 → left end, 0.75 → right end, 1 → centre again.
  const double triangle = phase < 0.25 ? 4 * phase : phase < 0.75 ? 2 - 4 * phase : 4 * phase - 4;
  return {amplitude_rad * triangle, tilt_rad};
}

}  // namespace autocolor::agent
