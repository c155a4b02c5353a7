#pragma once
// A color map from hand-labelled frames (the paper's baseline): each label's pixels, subsampled, get the
// model the bootstrap test picks.

#include <cstddef>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "core/color/color_map.hpp"

namespace autocolor::color {

// A frame and its ground truth: per pixel a label index, or kUnknownLabel where unlabelled.
struct LabelledFrame {
  YccImage image;
  LabelImage labels;  // same size as image
};

struct TrainingOptions {
  std::size_t samples_per_label = 5000;  // uniform subsample (without replacement) of each label's pixels
  ModelChoiceOptions model_choice;
  ColorMapOptions map;
};

struct LabelTrainingReport {
  std::size_t labelled_pixels = 0;  // all of the label's pixels in the frames
  std::size_t samples = 0;          // how many of them the model was fitted on
  std::optional<ModelChoice> choice;  // empty when fewer than 2 pixels: the label gets no model
};

struct TrainingResult {
  ColorMap map;
  std::vector<LabelTrainingReport> labels;  // one per label name
};

// Every pixel label must be < label_names.size() or kUnknownLabel (throws std::invalid_argument otherwise,
// or when an image and its labels differ in size). Randomness (subsampling, bootstrap) only from `rng`.
TrainingResult train_color_map(std::span<const LabelledFrame> frames, std::vector<std::string> label_names,
                               const TrainingOptions& options, std::mt19937_64& rng);

}  // namespace autocolor::color
