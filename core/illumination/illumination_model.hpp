#pragma once
// One illumination's image statistics (paper §V-A.1, Algorithm 1 line 3): a set of (r, g) pdfs of frames
// taken at random while learning, and the distribution of JS distances among them.

#include <cstddef>
#include <span>
#include <vector>

#include "core/illumination/rg_histogram.hpp"

namespace autocolor::illumination {

// withinRange() accepts 95% of the frames of the same illumination (one-sided: only a large distance
// signals a change).
inline constexpr double kWithinRangeCoverage = 0.95;

struct DistanceGaussian {
  double mean = 0;
  double sd = 0;  // sample standard deviation (n − 1)
};

// The outcome of comparing one test histogram with one illumination (streamed by the daemon).
struct RangeTest {
  double average_distance = 0;  // dAvg of Algorithm 1 line 14
  double upper_bound = 0;       // the 95% bound it was compared with
  bool within_range = false;    // average_distance <= upper_bound
};

// Copyable value. withinRange() compares dAvg with the set's leave-one-out averages (each member's mean
// distance to the others), which are what dAvg itself is for a frame of the same illumination: the bound
// is their k-th smallest, k = ceil(0.95 (n + 1)), a distribution-free one-sided 95% prediction bound
// (conformal). The paper's pairwise Gaussian D_E is kept alongside. See docs/illumination.md.
class IlluminationModel {
 public:
  static constexpr std::size_t kMinHistograms = 3;
  static constexpr std::size_t kDefaultCapacity = 50;

  // Throws std::invalid_argument for fewer than kMinHistograms histograms, an empty one, or more than capacity.
  explicit IlluminationModel(std::vector<RgPdf> histograms, std::size_t capacity = kDefaultCapacity);

  // Algorithm 1 line 9: revises the set with a recent frame; when full, the oldest histogram leaves.
  // Computes only the new histogram's distances to the others. Throws std::invalid_argument if empty.
  void add(RgPdf histogram);

  // The members, in storage order (a ring once full, not chronological).
  std::span<const RgPdf> histograms() const { return histograms_; }
  std::size_t capacity() const { return capacity_; }
  // The paper's D_E: Gaussian of the distances between every pair of members.
  const DistanceGaussian& pairwise_distances() const { return pairwise_; }
  // Gaussian of each member's mean distance to the other members.
  const DistanceGaussian& average_distances() const { return averages_; }
  // The k-th smallest leave-one-out average, k = min(n, ceil(0.95 (n + 1))): a frame of the same
  // illumination has dAvg at most this with probability k / (n + 1) (0.95 for n = 39, 0.961 for n = 50;
  // n / (n + 1) below n = 19).
  double upper_bound() const { return upper_bound_; }

  double average_distance(const RgPdf& test) const;
  bool within_range(double average_distance) const { return average_distance <= upper_bound_; }
  RangeTest test(const RgPdf& test) const;

 private:
  double& distance(std::size_t i, std::size_t j) { return distances_[i * capacity_ + j]; }
  double distance(std::size_t i, std::size_t j) const { return distances_[i * capacity_ + j]; }
  void set_distance(std::size_t i, std::size_t j);
  void set_distances_of(std::size_t slot);
  void update_statistics();

  std::vector<RgPdf> histograms_;
  std::size_t capacity_;
  std::size_t oldest_ = 0;          // the slot add() replaces once the set is full
  std::vector<double> distances_;   // capacity × capacity, symmetric, the rows of the members
  DistanceGaussian pairwise_;
  DistanceGaussian averages_;
  double upper_bound_ = 0;
};

}  // namespace autocolor::illumination
