#pragma once
// Where the daemon keeps its camera's lens calibration between starts (the store's lens_calibration table): the
// maps it stores were learned through that correction, so a restart corrects frames the same way.

#include <optional>
#include <string>

#include "core/color/lens_calibration.hpp"

namespace autocolor::daemon {

class LensCalibrationPersistence {
 public:
  virtual ~LensCalibrationPersistence() = default;
  // Per source kind ("simulated", "camera"); both throw std::runtime_error when the store fails.
  virtual std::optional<color::LensCalibration> load_lens(const std::string& source_kind) = 0;
  virtual void save_lens(const std::string& source_kind, const color::LensCalibration& calibration) = 0;
};

}  // namespace autocolor::daemon
