#include "core/illumination/illumination_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/illumination/js_distance.hpp"

namespace autocolor::illumination {
namespace {

void require_non_empty(const RgPdf& pdf, const char* what) {
  if (pdf.empty()) throw std::invalid_argument(std::string(what) + ": an empty (all-dark) histogram describes no illumination");
}

// Running sums of a sample, read back as a Gaussian.
struct Moments {
  double n = 0, sum = 0, sum_sq = 0;
  void add(double x) {
    n += 1;
    sum += x;
    sum_sq += x * x;
  }
  DistanceGaussian gaussian() const {
    const double mean = sum / n;
    const double variance = n > 1 ? std::max(0.0, (sum_sq - n * mean * mean) / (n - 1)) : 0.0;
    return {mean, std::sqrt(variance)};
  }
};

}  // namespace

IlluminationModel::IlluminationModel(std::vector<RgPdf> histograms, std::size_t capacity)
    : histograms_(std::move(histograms)), capacity_(capacity) {
  if (histograms_.size() < kMinHistograms)
    throw std::invalid_argument("IlluminationModel: needs at least " + std::to_string(kMinHistograms) +
                                " histograms, got " + std::to_string(histograms_.size()));
  if (histograms_.size() > capacity_)
    throw std::invalid_argument("IlluminationModel: " + std::to_string(histograms_.size()) +
                                " histograms exceed the capacity " + std::to_string(capacity_));
  for (const RgPdf& pdf : histograms_) require_non_empty(pdf, "IlluminationModel");
  distances_.assign(capacity_ * capacity_, 0.0);
  for (std::size_t i = 0; i < histograms_.size(); ++i)
    for (std::size_t j = i + 1; j < histograms_.size(); ++j) set_distance(i, j);
  update_statistics();
}

void IlluminationModel::add(RgPdf histogram) {
  require_non_empty(histogram, "IlluminationModel::add");
  std::size_t slot = histograms_.size();
  if (slot < capacity_) {
    histograms_.push_back(std::move(histogram));
  } else {
    slot = oldest_;
    histograms_[slot] = std::move(histogram);
    oldest_ = (oldest_ + 1) % capacity_;
  }
  set_distances_of(slot);
  update_statistics();
}

void IlluminationModel::set_distance(std::size_t i, std::size_t j) {
  const double d = js_distance(histograms_[i], histograms_[j]);
  distance(i, j) = d;
  distance(j, i) = d;
}

void IlluminationModel::set_distances_of(std::size_t slot) {
  for (std::size_t other = 0; other < histograms_.size(); ++other)
    if (other != slot) set_distance(slot, other);
}

void IlluminationModel::update_statistics() {
  const std::size_t n = histograms_.size();
  Moments pairs, averages;
  std::vector<double> leave_one_out(n);
  for (std::size_t i = 0; i < n; ++i) {
    double row = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      row += distance(i, j);
      if (j > i) pairs.add(distance(i, j));
    }
    leave_one_out[i] = row / static_cast<double>(n - 1);
    averages.add(leave_one_out[i]);
  }
  pairwise_ = pairs.gaussian();
  averages_ = averages.gaussian();
  // A new frame's dAvg and the n leave-one-out averages are (nearly) exchangeable, so the new one is at
  // most the k-th smallest of them with probability k / (n + 1), whatever their distribution.
  const auto k = std::min(n, static_cast<std::size_t>(std::ceil(kWithinRangeCoverage * static_cast<double>(n + 1) - 1e-9)));
  std::nth_element(leave_one_out.begin(), leave_one_out.begin() + static_cast<std::ptrdiff_t>(k - 1), leave_one_out.end());
  upper_bound_ = leave_one_out[k - 1];
}

double IlluminationModel::average_distance(const RgPdf& test) const { return average_js_distance(test, histograms_); }

RangeTest IlluminationModel::test(const RgPdf& test_histogram) const {
  const double d_avg = average_distance(test_histogram);
  return {d_avg, upper_bound_, within_range(d_avg)};
}

}  // namespace autocolor::illumination
