#include "core/illumination/model_merge.hpp"

#include <Eigen/Cholesky>
#include <numeric>
#include <stdexcept>
#include <string>

namespace autocolor::illumination {

color::GaussianModel merge_gaussian(const color::GaussianModel& old_model, const color::GaussianModel& new_model) {
  const Eigen::LLT<Eigen::Matrix3d> innovation(old_model.covariance + new_model.covariance);
  if (innovation.info() != Eigen::Success)
    throw std::invalid_argument("merge_gaussian: the sum of the two covariances is not positive definite");
  // Σold and Σold + Σnew are symmetric, so K = Σold (Σold + Σnew)^-1 = ((Σold + Σnew)^-1 Σold)^T.
  const Eigen::Matrix3d gain = innovation.solve(old_model.covariance).transpose();
  color::GaussianModel merged;
  merged.mean = old_model.mean + gain * (new_model.mean - old_model.mean);
  const Eigen::Matrix3d covariance = (Eigen::Matrix3d::Identity() - gain) * old_model.covariance;
  merged.covariance = 0.5 * (covariance + covariance.transpose());  // symmetric up to rounding; make it exact
  merged.sample_count = old_model.sample_count + new_model.sample_count;
  return merged;
}

namespace {

void require_shape(const color::HistogramModel& model, const char* which) {
  const auto bins = static_cast<std::size_t>(model.bins_per_channel);
  if (model.bins_per_channel <= 0 || model.counts.size() != bins * bins * bins)
    throw std::invalid_argument(std::string("merge_histogram: the ") + which + " model has " +
                                std::to_string(model.counts.size()) + " counts for " +
                                std::to_string(model.bins_per_channel) + " bins per channel");
}

double total(const color::HistogramModel& model) {
  return std::accumulate(model.counts.begin(), model.counts.end(), 0.0);
}

}  // namespace

color::HistogramModel merge_histogram(const color::HistogramModel& old_model, const color::HistogramModel& new_model) {
  require_shape(old_model, "old");
  require_shape(new_model, "new");
  if (old_model.bins_per_channel != new_model.bins_per_channel)
    throw std::invalid_argument("merge_histogram: bins per channel differ (" +
                                std::to_string(old_model.bins_per_channel) + " vs " +
                                std::to_string(new_model.bins_per_channel) + ")");
  const double old_total = total(old_model), new_total = total(new_model);
  const bool old_has = old_model.sample_count > 0 && old_total > 0;
  const bool new_has = new_model.sample_count > 0 && new_total > 0;
  if (!old_has && !new_has) throw std::invalid_argument("merge_histogram: neither model has samples");
  const double old_samples = old_has ? old_model.sample_count : 0.0;
  const double new_samples = new_has ? new_model.sample_count : 0.0;
  const double old_weight = old_samples / (old_samples + new_samples);
  const double new_weight = 1.0 - old_weight;

  // p_avg already sums to 1 (weights sum to 1, each pdf sums to 1), so p_up = p_avg.
  const double scale = (old_has ? old_total : 0.0) + (new_has ? new_total : 0.0);
  color::HistogramModel merged;
  merged.bins_per_channel = old_model.bins_per_channel;
  merged.counts.resize(old_model.counts.size());
  for (std::size_t i = 0; i < merged.counts.size(); ++i) {
    const double p_old = old_has ? old_model.counts[i] / old_total : 0.0;
    const double p_new = new_has ? new_model.counts[i] / new_total : 0.0;
    merged.counts[i] = scale * (old_weight * p_old + new_weight * p_new);
  }
  merged.sample_count = old_samples + new_samples;
  return merged;
}

}  // namespace autocolor::illumination
