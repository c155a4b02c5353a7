#include "core/illumination/js_distance.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <numbers>

#include "core/illumination/internal/vector_log.hpp"

namespace autocolor::illumination {
namespace {

// Since both pdfs sum to 1, a bin held by only one of them adds p·ln 2 / 2, and
//   JS = ln 2 + ½ Σ_{bins in both} (a ln a + b ln b − s ln s),  s = a + b,
// so only the common bins are visited and each costs one logarithm (a ln a, b ln b are precomputed).
class CommonBinSum {
 public:
  // Where each bin of `pdf` sits in its sparse arrays, kAbsent when the bin is empty.
  explicit CommonBinSum(const RgPdf& pdf) : pdf_(pdf) {
    position_.fill(kAbsent);
    const auto bins = pdf.bins();
    for (std::size_t i = 0; i < bins.size(); ++i) position_[bins[i]] = static_cast<std::uint16_t>(i);
  }

  double js_distance_to(const RgPdf& other) const {
    if (pdf_.empty() || other.empty()) return pdf_.empty() && other.empty() ? 0.0 : std::numbers::ln2;
    const auto bins = other.bins();
    const auto mass = other.mass();
    const auto mass_log_mass = other.mass_log_mass();
    const auto own_mass = pdf_.mass();
    const auto own_mass_log_mass = pdf_.mass_log_mass();
    // Common bins' sums s are gathered (branch-free compaction), then their s ln s summed in one loop.
    std::array<double, kChunk> sums;
    double entropy_terms = 0;  // Σ a ln a + b ln b − s ln s over the common bins
    std::size_t held = 0;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      const std::uint16_t at = position_[bins[i]];
      const bool common = at != kAbsent;
      const std::size_t index = common ? at : 0;
      const double own = common ? own_mass[index] : 0.0;
      entropy_terms += common ? own_mass_log_mass[index] + mass_log_mass[i] : 0.0;
      sums[held] = own + mass[i];
      held += common;
      if (held == kChunk) {
        entropy_terms -= sum_s_log_s(sums.data(), held);
        held = 0;
      }
    }
    entropy_terms -= sum_s_log_s(sums.data(), held);
    const double js = std::numbers::ln2 + 0.5 * entropy_terms;
    // Rounding can push equal inputs a hair below 0 or disjoint ones above ln 2.
    return std::clamp(js, 0.0, std::numbers::ln2);
  }

 private:
  static constexpr std::uint16_t kAbsent = 0xFFFF;
  static constexpr std::size_t kChunk = 256;

  static double sum_s_log_s(const double* s, std::size_t n) {
    double total = 0;
#pragma omp simd reduction(+ : total)
    for (std::size_t k = 0; k < n; ++k) total += s[k] * internal::vector_log(s[k]);
    return total;
  }

  const RgPdf& pdf_;
  std::array<std::uint16_t, kRgBinCount> position_;
};

}  // namespace

double js_distance(const RgPdf& a, const RgPdf& b) {
  // Index the denser pdf and walk the sparser one.
  const bool a_denser = a.bins().size() >= b.bins().size();
  return CommonBinSum(a_denser ? a : b).js_distance_to(a_denser ? b : a);
}

double average_js_distance(const RgPdf& test, std::span<const RgPdf> set) {
  assert(!set.empty() && "dAvg over an empty set of histograms");
  const CommonBinSum indexed_test(test);
  double total = 0;
  for (const RgPdf& member : set) total += indexed_test.js_distance_to(member);
  return total / static_cast<double>(set.size());
}

}  // namespace autocolor::illumination
