#include "core/color/histogram_blur.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

namespace autocolor::color {

namespace {
double bin_centre_level(int bin, int bins_per_channel) { return (bin + 0.5) * 256.0 / bins_per_channel; }
}  // namespace

HistogramModel blur_histogram(const HistogramModel& model, const BinKernelCovariance& covariance) {
  assert(is_valid(model));
  const int bins = model.bins_per_channel;
  const double width = 256.0 / bins;
  HistogramModel blurred = model;
  std::fill(blurred.counts.begin(), blurred.counts.end(), 0.0);
  std::vector<std::pair<std::size_t, double>> weights;
  for (int y = 0; y < bins; ++y)
    for (int cb = 0; cb < bins; ++cb)
      for (int cr = 0; cr < bins; ++cr) {
        const std::size_t source = (static_cast<std::size_t>(y) * bins + cb) * bins + cr;
        const double count = model.counts[source];
        if (count == 0) continue;
        const std::array<int, 3> at{y, cb, cr};
        // In bin units, with the bin's own quantisation spread.
        const Eigen::Matrix3d kernel =
            covariance({bin_centre_level(y, bins), bin_centre_level(cb, bins), bin_centre_level(cr, bins)}) /
                (width * width) +
            Eigen::Matrix3d::Identity() / 12.0;
        const Eigen::LLT<Eigen::Matrix3d> factor(kernel);
        assert(factor.info() == Eigen::Success && "the kernel covariance must be positive semi-definite");
        std::array<int, 3> low{}, high{};
        for (int c = 0; c < 3; ++c) {
          const int reach = static_cast<int>(std::ceil(3 * std::sqrt(kernel(c, c))));
          low[static_cast<std::size_t>(c)] = std::max(0, at[static_cast<std::size_t>(c)] - reach);
          high[static_cast<std::size_t>(c)] = std::min(bins - 1, at[static_cast<std::size_t>(c)] + reach);
        }
        weights.clear();
        double total = 0;
        for (int ty = low[0]; ty <= high[0]; ++ty)
          for (int tcb = low[1]; tcb <= high[1]; ++tcb)
            for (int tcr = low[2]; tcr <= high[2]; ++tcr) {
              const Eigen::Vector3d offset(ty - y, tcb - cb, tcr - cr);
              const double weight = std::exp(-0.5 * factor.matrixL().solve(offset).squaredNorm());
              if (weight < 1e-12) continue;
              weights.emplace_back((static_cast<std::size_t>(ty) * bins + tcb) * bins + tcr, weight);
              total += weight;
            }
        for (const auto& [target, weight] : weights) blurred.counts[target] += count * weight / total;
      }
  return blurred;
}

}  // namespace autocolor::color
