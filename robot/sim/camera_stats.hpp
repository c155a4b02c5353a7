#pragma once
// Noise and vignetting figures of a camera, measured on its frames, so the simulated camera can be compared with
// a real one (docs/simulator.md).

#include <array>
#include <vector>

#include "core/color/ycbcr.hpp"

namespace autocolor::sim {

struct CameraStatsOptions {
  int noise_window = 5;        // side of the square windows whose local standard deviation is taken
  int corner_window = 24;      // side of the square at each corner
  int centre_window = 48;      // side of the square at the centre
};

// Figures over one or more frames (Y, Cb, Cr order in every array).
struct CameraStats {
  // Per channel: the 10th percentile and the median of the per-window standard deviations. The low percentile
  // is the noise in flat patches; the median also holds texture and edges.
  std::array<double, 3> noise_sd_p10{}, noise_sd_median{};
  double corner_to_centre_y = 0;   // mean Y of the four corner squares over that of the centre square
  double corner_cb_shift = 0;      // mean Cb of the corners minus that of the centre
  double corner_cr_shift = 0;
  int frames = 0;
};

// Throws std::invalid_argument when `frames` is empty or a frame is smaller than the windows need.
CameraStats measure_camera_stats(const std::vector<color::YccImage>& frames, const CameraStatsOptions& options = {});

}  // namespace autocolor::sim
