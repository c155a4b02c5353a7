#include "core/color/color_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/color/internal/log_density_evaluators.hpp"

namespace autocolor::color {

double log_density(const ColorModel& model, const Eigen::Vector3d& pixel) {
  return std::visit([&](const auto& m) { return log_density(m, pixel); }, model);
}

double chi_square_3_quantile(double probability) {
  assert(probability > 0.0 && probability < 1.0);
  // P(chi2_3 <= x) = erf(sqrt(x/2)) - sqrt(2x/pi) exp(-x/2), increasing in x: bisect.
  const auto cdf = [](double x) {
    return std::erf(std::sqrt(x / 2.0)) - std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-x / 2.0);
  };
  double low = 0.0, high = 1.0;
  while (cdf(high) < probability) high *= 2.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (low + high);
    (cdf(mid) < probability ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

namespace {

double histogram_threshold(const HistogramModel& model, double mass) {
  std::vector<double> counts;
  for (double c : model.counts)
    if (c > 0.0) counts.push_back(c);
  std::sort(counts.begin(), counts.end(), std::greater<>());
  const double target = mass * model.sample_count;
  double covered = 0;
  double level = counts.back();
  for (double c : counts) {
    covered += c;
    level = c;
    if (covered >= target) break;
  }
  return log_density_of_count(model, level);
}

}  // namespace

double likely_log_density_threshold(const ColorModel& model, double mass) {
  assert(mass > 0.0 && mass < 1.0);
  if (const auto* gaussian = std::get_if<GaussianModel>(&model))
    return log_peak_density(*gaussian) - 0.5 * chi_square_3_quantile(mass);
  return histogram_threshold(std::get<HistogramModel>(model), mass);
}

namespace {

// Mean of log((1 - eps) p + eps u) over the samples, u the uniform density over the 256^3 cube.
template <typename LogDensity>
double mean_robust_log_likelihood(const LogDensity& log_density, std::span<const cv::Vec3b> samples, double eps) {
  const double log_uniform = -3.0 * std::log(256.0);
  const double log_keep = std::log1p(-eps), log_eps = std::log(eps);
  double sum = 0;
  for (const cv::Vec3b& s : samples) {
    const double a = log_keep + log_density(Eigen::Vector3d(s[0], s[1], s[2]));
    const double b = log_eps + log_uniform;
    const double top = std::max(a, b);
    sum += top + std::log(std::exp(a - top) + std::exp(b - top));
  }
  return sum / static_cast<double>(samples.size());
}

}  // namespace

ModelChoice choose_color_model(std::span<const cv::Vec3b> samples, const ModelChoiceOptions& options,
                               std::mt19937_64& rng) {
  assert(samples.size() >= 2 && options.resamples >= 1);
  const std::size_t n = samples.size();
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::vector<cv::Vec3b> in_bag(n), out_of_bag;
  std::vector<char> drawn(n);
  ModelChoice choice;
  double gain_sum = 0;
  for (int b = 0; b < options.resamples; ++b) {
    std::fill(drawn.begin(), drawn.end(), 0);
    for (cv::Vec3b& s : in_bag) {
      const std::size_t i = pick(rng);
      s = samples[i];
      drawn[i] = 1;
    }
    out_of_bag.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (!drawn[i]) out_of_bag.push_back(samples[i]);
    if (out_of_bag.empty()) continue;  // only possible for tiny n; the resample carries no evidence
    const double gaussian_score =
        mean_robust_log_likelihood(internal::GaussianLogDensity(fit_gaussian(in_bag)), out_of_bag, options.outlier_share);
    const double histogram_score = mean_robust_log_likelihood(
        internal::HistogramLogDensity(fit_histogram(in_bag, options.histogram_bins)),
                                                              out_of_bag, options.outlier_share);
    ++choice.resamples;
    gain_sum += histogram_score - gaussian_score;
    if (histogram_score > gaussian_score) ++choice.histogram_wins;
  }
  if (choice.resamples > 0) choice.mean_log_likelihood_gain = gain_sum / choice.resamples;
  const bool histogram = choice.resamples > 0 &&
                         choice.histogram_wins >= options.histogram_win_share * choice.resamples;
  if (histogram)
    choice.model = fit_histogram(samples, options.histogram_bins);
  else
    choice.model = fit_gaussian(samples);
  return choice;
}

}  // namespace autocolor::color
