#include "core/color/evaluation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace autocolor::color {
namespace {

double ratio(std::size_t numerator, std::size_t denominator) {
  return denominator == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

double LabelScore::recall() const { return ratio(correct, support); }
double LabelScore::precision() const { return ratio(correct, predicted); }
double SegmentationScore::accuracy() const { return ratio(correct, pixels); }

SegmentationScore evaluate_segmentation(const ColorMap& map, std::span<const LabelledFrame> frames,
                                        std::span<const std::string> truth_label_names) {
  // Map label -> truth label, kUnknownLabel where the truth has no label of that name.
  std::vector<Label> to_truth(256, kUnknownLabel);
  for (std::size_t m = 0; m < map.label_names().size(); ++m) {
    const auto it = std::find(truth_label_names.begin(), truth_label_names.end(), map.label_names()[m]);
    if (it != truth_label_names.end()) to_truth[m] = static_cast<Label>(it - truth_label_names.begin());
  }
  SegmentationScore score;
  for (const std::string& name : truth_label_names) score.per_label.push_back({name});
  LabelImage predicted;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const LabelledFrame& frame = frames[f];
    if (frame.image.size() != frame.labels.size())
      throw std::invalid_argument("evaluation: frame " + std::to_string(f) + " and its labels differ in size");
    predicted.create(frame.image.size());
    map.apply(frame.image, predicted);
    for (int row = 0; row < frame.labels.rows; ++row) {
      const Label* truth = frame.labels.ptr<Label>(row);
      const Label* guess = predicted.ptr<Label>(row);
      for (int col = 0; col < frame.labels.cols; ++col) {
        if (truth[col] == kUnknownLabel) continue;
        if (truth[col] >= truth_label_names.size())
          throw std::invalid_argument("evaluation: frame " + std::to_string(f) + " has label " +
                                      std::to_string(truth[col]) + " beyond the " +
                                      std::to_string(truth_label_names.size()) + " label names");
        const Label as_truth = to_truth[guess[col]];
        ++score.pixels;
        ++score.per_label[truth[col]].support;
        if (as_truth != kUnknownLabel) ++score.per_label[as_truth].predicted;
        if (as_truth == truth[col]) {
          ++score.correct;
          ++score.per_label[truth[col]].correct;
        }
      }
    }
  }
  return score;
}

}  // namespace autocolor::color
