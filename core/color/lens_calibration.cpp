#include "core/color/lens_calibration.hpp"

#include <cassert>
#include <cstdio>

namespace autocolor::color {

LensCalibration lens_calibration_of(const VignettingEstimate& estimate) {
  assert(estimate.ok);
  LensCalibration calibration{estimate.vignetting, {}};
  for (int c = 0; c < 3; ++c) calibration.measured[static_cast<std::size_t>(c)] = estimate.measured(c);
  return calibration;
}

std::optional<LensCalibration> update_lens_calibration(const std::optional<LensCalibration>& stored,
                                                       const std::optional<LensCalibration>& measured) {
  if (!stored) return measured;
  if (!measured) return stored;
  LensCalibration updated = *stored;
  for (std::size_t c = 0; c < 3; ++c) {
    if (stored->measured[c] || !measured->measured[c]) continue;
    updated.vignetting.corner_gain[static_cast<Eigen::Index>(c)] = measured->vignetting.corner_gain[static_cast<Eigen::Index>(c)];
    updated.measured[c] = true;
  }
  return updated;
}

std::string describe(const LensCalibration& calibration) {
  std::string text = "corner gain";
  const char* names[] = {"r", "g", "b"};
  for (std::size_t c = 0; c < 3; ++c) {
    char part[64];
    std::snprintf(part, sizeof part, "%s %s %.3f (%s)", c ? "," : "", names[c],
                  calibration.vignetting.corner_gain[static_cast<Eigen::Index>(c)],
                  calibration.measured[c] ? "measured" : "green's");
    text += part;
  }
  return text;
}

}  // namespace autocolor::color
