#include "core/color/training.hpp"

#include <stdexcept>

namespace autocolor::color {
namespace {

// Uniform sample without replacement of a stream of unknown length (reservoir sampling, Algorithm R).
class Reservoir {
 public:
  explicit Reservoir(std::size_t capacity) : capacity_(capacity) {}
  void offer(const cv::Vec3b& pixel, std::mt19937_64& rng) {
    ++seen_;
    if (kept_.size() < capacity_) {
      kept_.push_back(pixel);
      return;
    }
    const std::size_t slot = std::uniform_int_distribution<std::size_t>(0, seen_ - 1)(rng);
    if (slot < capacity_) kept_[slot] = pixel;
  }
  std::size_t seen() const { return seen_; }
  const std::vector<cv::Vec3b>& kept() const { return kept_; }

 private:
  std::size_t capacity_;
  std::size_t seen_ = 0;
  std::vector<cv::Vec3b> kept_;
};

}  // namespace

TrainingResult train_color_map(std::span<const LabelledFrame> frames, std::vector<std::string> label_names,
                               const TrainingOptions& options, std::mt19937_64& rng) {
  if (label_names.size() > kMaxLabelCount) throw std::invalid_argument("training: more than 255 labels");
  std::vector<Reservoir> reservoirs(label_names.size(), Reservoir(options.samples_per_label));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const LabelledFrame& frame = frames[f];
    if (frame.image.size() != frame.labels.size())
      throw std::invalid_argument("training: frame " + std::to_string(f) + " and its labels differ in size");
    for (int row = 0; row < frame.image.rows; ++row) {
      const cv::Vec3b* pixels = frame.image.ptr<cv::Vec3b>(row);
      const Label* labels = frame.labels.ptr<Label>(row);
      for (int col = 0; col < frame.image.cols; ++col) {
        if (labels[col] == kUnknownLabel) continue;
        if (labels[col] >= label_names.size())
          throw std::invalid_argument("training: frame " + std::to_string(f) + " has label " +
                                      std::to_string(labels[col]) + " beyond the " +
                                      std::to_string(label_names.size()) + " label names");
        reservoirs[labels[col]].offer(pixels[col], rng);
      }
    }
  }

  std::vector<LabelTrainingReport> reports(label_names.size());
  std::vector<LabelledModel> models;
  for (std::size_t l = 0; l < label_names.size(); ++l) {
    const std::vector<cv::Vec3b>& samples = reservoirs[l].kept();
    reports[l].labelled_pixels = reservoirs[l].seen();
    reports[l].samples = samples.size();
    if (samples.size() < 2) continue;
    reports[l].choice = choose_color_model(samples, options.model_choice, rng);
    models.emplace_back().label = static_cast<Label>(l);
    models.back().model = reports[l].choice->model;
  }
  return {ColorMap::build(std::move(label_names), std::move(models), options.map), std::move(reports)};
}

}  // namespace autocolor::color
