#pragma once
// The lens's falloff a robot keeps from one start to the next (in its store). Maps are learned and used on
// corrected frames, so a restart must not move a channel a surface once measured: its gain stays. A channel that
// took green's gain (no surface measured it: the carpet clips red, and not every start pose sees a line) takes a
// measurement when a later start gives one.

#include <array>
#include <optional>
#include <string>

#include "core/color/vignetting.hpp"

namespace autocolor::color {

struct LensCalibration {
  Vignetting vignetting;
  std::array<bool, 3> measured{};  // per red, green, blue: a surface measured it (else it is green's gain)

  bool complete() const { return measured[0] && measured[1] && measured[2]; }
  bool operator==(const LensCalibration& other) const {
    return (vignetting.corner_gain == other.vignetting.corner_gain).all() && measured == other.measured;
  }
};

// The calibration a successful estimate gives (estimate.ok required).
LensCalibration lens_calibration_of(const VignettingEstimate& estimate);

// `stored` updated by `measured` (either may be missing; nothing when both are): each channel `stored` measured
// keeps its gain; any other channel takes `measured`'s gain when it measured it, else stays as stored (or takes
// `measured`'s green-derived gain when nothing was stored).
std::optional<LensCalibration> update_lens_calibration(const std::optional<LensCalibration>& stored,
                                                       const std::optional<LensCalibration>& measured);

// "corner gain r 0.302 (measured), g 0.426 (measured), b 0.430 (green's)".
std::string describe(const LensCalibration& calibration);

}  // namespace autocolor::color
