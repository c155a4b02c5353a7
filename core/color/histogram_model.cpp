#include "core/color/histogram_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace autocolor::color {
namespace {

// One expression for every bin's log-density, so pointwise, whole-table and threshold evaluation agree bit for bit.
double bin_log_density(double count, double log_normaliser) {
  return count > 0.0 ? std::log(count) - log_normaliser : -std::numeric_limits<double>::infinity();
}

double log_normaliser(const HistogramModel& model) { return std::log(model.sample_count * bin_volume(model)); }

}  // namespace

int channel_bin(double level, int bins_per_channel) {
  const int bin = static_cast<int>(std::floor(level * bins_per_channel / 256.0));
  return std::clamp(bin, 0, bins_per_channel - 1);
}

std::size_t HistogramModel::bin_index(const cv::Vec3b& pixel) const {
  const auto bins = static_cast<std::size_t>(bins_per_channel);
  const auto bin = [&](int c) { return static_cast<std::size_t>(pixel[c]) * bins / 256; };
  return (bin(0) * bins + bin(1)) * bins + bin(2);
}

HistogramModel fit_histogram(std::span<const cv::Vec3b> samples, int bins_per_channel) {
  assert(!samples.empty() && bins_per_channel >= 1 && bins_per_channel <= 256);
  HistogramModel model;
  model.bins_per_channel = bins_per_channel;
  model.counts.assign(static_cast<std::size_t>(bins_per_channel) * bins_per_channel * bins_per_channel, 0.0);
  for (const cv::Vec3b& s : samples) model.counts[model.bin_index(s)] += 1.0;
  model.sample_count = static_cast<double>(samples.size());
  return model;
}

double bin_volume(const HistogramModel& model) {
  const double width = 256.0 / model.bins_per_channel;
  return width * width * width;
}

double log_density(const HistogramModel& model, const Eigen::Vector3d& pixel) {
  const int bins = model.bins_per_channel;
  const std::size_t index =
      (static_cast<std::size_t>(channel_bin(pixel[0], bins)) * bins + channel_bin(pixel[1], bins)) * bins +
      channel_bin(pixel[2], bins);
  return bin_log_density(model.counts[index], log_normaliser(model));
}

double log_density_of_count(const HistogramModel& model, double count) {
  return bin_log_density(count, log_normaliser(model));
}

std::vector<double> bin_log_densities(const HistogramModel& model) {
  const double norm = log_normaliser(model);
  std::vector<double> result(model.counts.size());
  std::transform(model.counts.begin(), model.counts.end(), result.begin(),
                 [&](double count) { return bin_log_density(count, norm); });
  return result;
}

bool is_valid(const HistogramModel& model) {
  if (model.bins_per_channel < 1 || model.bins_per_channel > 256) return false;
  const auto bins = static_cast<std::size_t>(model.bins_per_channel);
  if (model.counts.size() != bins * bins * bins) return false;
  double sum = 0;
  for (double c : model.counts) {
    if (!std::isfinite(c) || c < 0) return false;
    sum += c;
  }
  return model.sample_count > 0 && std::abs(sum - model.sample_count) <= 1e-6 * model.sample_count;
}

}  // namespace autocolor::color
