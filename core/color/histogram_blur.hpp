#pragma once
// Spreading a histogram model's counts over neighbouring bins by a Gaussian kernel whose covariance may depend
// on where the bin lies (a kernel density estimate on the bin grid). A histogram fitted on one view of a surface
// has empty bins a few levels away, where other views of it fall; the kernel puts density there.

#include <functional>

#include <Eigen/Core>

#include "core/color/histogram_model.hpp"

namespace autocolor::color {

// Covariance (in levels², YCbCr) of the kernel applied to the bin whose centre is at the given levels.
using BinKernelCovariance = std::function<Eigen::Matrix3d(const Eigen::Vector3d& bin_centre_levels)>;

// Each non-empty bin's count is shared among the bins within 3 sds of it (per channel) in proportion to the
// kernel's density at their centres, so every bin keeps its total: sample_count is unchanged. The kernel gets the
// bin's own quantisation variance (width²/12 per channel) added, so it is never singular. The result has the
// model's bins; it is valid (is_valid) whenever the model is.
HistogramModel blur_histogram(const HistogramModel& model, const BinKernelCovariance& covariance);

}  // namespace autocolor::color
