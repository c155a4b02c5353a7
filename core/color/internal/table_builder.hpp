#pragma once
// Fills a color map's table from its models, row by row along Cr, split over threads.

#include <span>
#include <vector>

#include "core/color/color_map.hpp"

namespace autocolor::color::internal {

// Models already validated (labels < kUnknownLabel, valid parameters); threads >= 1.
std::vector<Label> build_table(std::span<const LabelledModel> models, int bits_per_channel, double likely_mass,
                               int threads);

}  // namespace autocolor::color::internal
