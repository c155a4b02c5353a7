#pragma once
// A color's pixels modelled as a normalised 3D histogram in YCbCr (paper eq. 2, second form).

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/color/ycbcr.hpp"

namespace autocolor::color {

struct HistogramModel {
  int bins_per_channel = 32;     // each channel's 256 levels fall into this many equal bins
  std::vector<double> counts;    // bins_per_channel^3, index (y_bin * bins + cb_bin) * bins + cr_bin
  double sample_count = 0;       // sum of counts

  std::size_t bin_index(const cv::Vec3b& pixel) const;
};

// Bins along one channel: level v (0..255, or a continuous value in [0, 256)) falls into bin floor(v * bins / 256).
int channel_bin(double level, int bins_per_channel);

// Needs >= 1 sample and 1 <= bins_per_channel <= 256.
HistogramModel fit_histogram(std::span<const cv::Vec3b> samples, int bins_per_channel);

// Each bin's volume in level units: (256 / bins)^3.
double bin_volume(const HistogramModel& model);

// log p(pixel | color): the bin's share of the samples divided by the bin's volume (-inf in an empty bin).
double log_density(const HistogramModel& model, const Eigen::Vector3d& pixel);

// The log-density of a bin holding `count` samples (-inf for 0).
double log_density_of_count(const HistogramModel& model, double count);

// The log-density of every bin, in the counts' order (-inf for empty bins).
std::vector<double> bin_log_densities(const HistogramModel& model);

// Whether bins, counts and sample_count agree and are finite and non-negative (checked on external input).
bool is_valid(const HistogramModel& model);

}  // namespace autocolor::color
