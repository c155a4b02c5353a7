#pragma once
// minorUpdate() of Algorithm 1 line 8: merging a model of a color's new pixels into its current model.

#include "core/color/gaussian_model.hpp"
#include "core/color/histogram_model.hpp"

namespace autocolor::illumination {

// Paper eq. 5, the Kalman measurement update: K = Σold (Σold + Σnew)^-1, μ = μold + K (μnew − μold),
// Σ = (I − K) Σold: the normalised product of the two Gaussians, so the covariance shrinks below both.
// sample_count becomes the sum of both (the pixels the model has seen). Throws std::invalid_argument
// when Σold + Σnew is not positive definite.
color::GaussianModel merge_gaussian(const color::GaussianModel& old_model, const color::GaussianModel& new_model);

// Paper eq. 6: the pdfs p = counts / Σcounts are averaged with weights n_old/(n_old + n_new) and
// n_new/(n_old + n_new) (n = sample_count), and the result rescaled to Σcounts_old + Σcounts_new.
// For raw counts (Σcounts = sample_count) this is the bin-wise sum. A side with no samples adds nothing.
// Throws std::invalid_argument for different binnings, a counts size that is not bins^3, or no samples at all.
color::HistogramModel merge_histogram(const color::HistogramModel& old_model, const color::HistogramModel& new_model);

}  // namespace autocolor::illumination
