#pragma once
// The stand-in for autonomous learning until Algorithm 2 lands: an illumination learned from frames whose
// labels the simulator knows (the paper's hand-labelled baseline, done in-process like
// `autocolor sim dataset` followed by `autocolor colormap train`).

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "core/color/color_map.hpp"
#include "core/color/training.hpp"
#include "core/illumination/illumination_model.hpp"

namespace autocolor::daemon {

inline constexpr int kBaselineFrameCount = 30;
inline constexpr const char* kBaselineOrigin = "baseline map from simulator labels";

struct LearnedIllumination {
  std::shared_ptr<const color::ColorMap> color_map;
  std::shared_ptr<const illumination::IlluminationModel> statistics;  // (r, g) pdfs of the frames
};

// Trains the map on the frames' labels (color::FieldColor values) and keeps their (r, g) pdfs;
// `progress` (may be empty) hears fractions in [0, 1]. Randomness only from `seed`.
LearnedIllumination learn_from_labelled_frames(std::span<const color::LabelledFrame> frames, std::uint64_t seed,
                                               const std::function<void(double)>& progress = {});

}  // namespace autocolor::daemon
