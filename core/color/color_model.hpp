#pragma once
// One color's pdf: a Gaussian or a histogram (the paper's disjunctive model, eq. 2), chosen per color by a
// bootstrap test, and the density level below which a pixel is "not this color".

#include <random>
#include <span>
#include <variant>

#include "core/color/gaussian_model.hpp"
#include "core/color/histogram_model.hpp"

namespace autocolor::color {

using ColorModel = std::variant<GaussianModel, HistogramModel>;

double log_density(const ColorModel& model, const Eigen::Vector3d& pixel);

// The "likely enough" level of a model: the log-density on the boundary of its highest-density region that
// holds `mass` of the model's own probability. For a Gaussian that region is the Mahalanobis ball
// d^2 <= chi2_3(mass); for a histogram, the densest bins whose shares first reach `mass`.
double likely_log_density_threshold(const ColorModel& model, double mass);

// The chi-square quantile with 3 degrees of freedom: x with P(chi2_3 <= x) = probability, 0 < probability < 1.
double chi_square_3_quantile(double probability);

struct ModelChoiceOptions {
  int histogram_bins = 32;          // bins per channel of the candidate histogram
  int resamples = 40;               // bootstrap resamples B
  double histogram_win_share = 0.95;  // the histogram wins only if it scores better in this share of resamples
  // Held-out scores use (1 - eps) p + eps / 256^3, so one out-of-bag pixel in an empty histogram bin costs a
  // bounded penalty instead of -inf; applied to both models alike.
  double outlier_share = 1e-3;
};

// What the bootstrap test saw; `model` is fitted on all samples.
struct ModelChoice {
  ColorModel model;
  int histogram_wins = 0;  // resamples where the histogram's mean out-of-bag log-likelihood beat the Gaussian's
  int resamples = 0;
  double mean_log_likelihood_gain = 0;  // histogram minus Gaussian, mean over resamples (nats per pixel)
};

// The bootstrap test (Efron & Tibshirani): on each resample (drawn with replacement) both models are fitted and
// scored by the mean log-likelihood of the out-of-bag samples; the histogram is chosen only if it wins in at least
// `histogram_win_share` of the resamples, otherwise the Gaussian (the simpler model) is kept.
// Needs >= 2 samples; randomness only from `rng`.
ModelChoice choose_color_model(std::span<const cv::Vec3b> samples, const ModelChoiceOptions& options,
                               std::mt19937_64& rng);

}  // namespace autocolor::color
