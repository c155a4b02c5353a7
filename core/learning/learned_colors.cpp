#include "core/learning/learned_colors.hpp"

#include <algorithm>
#include <cassert>
#include <string>
#include <variant>

#include "core/color/histogram_blur.hpp"

namespace autocolor::learning {

Eigen::Matrix3d view_prior_covariance(const Eigen::Vector3d& levels, const FitOptions& options) {
  const Eigen::Vector3d from_black = levels - Eigen::Vector3d(0, 128, 128);
  Eigen::Matrix3d prior = options.shading_sd_share * options.shading_sd_share * from_black * from_black.transpose();
  prior.diagonal().tail<2>().array() += options.view_chroma_sd * options.view_chroma_sd;
  return prior;
}

LearnedColors::LearnedColors(const FitOptions& options) : options_(options) {
  assert(options_.map.validation_error().empty() && options_.max_samples >= 2);
}

const color::ModelChoice& LearnedColors::learn(FieldColor color, std::span<const cv::Vec3b> samples,
                                               std::mt19937_64& rng) {
  assert(samples.size() >= 2);
  std::vector<cv::Vec3b> subsample;
  if (samples.size() > options_.max_samples) {
    subsample.reserve(options_.max_samples);
    std::sample(samples.begin(), samples.end(), std::back_inserter(subsample), options_.max_samples, rng);
    samples = subsample;
  }
  color::ModelChoice choice = color::choose_color_model(samples, options_.model_choice, rng);
  const auto view_prior = [this](const Eigen::Vector3d& levels) { return view_prior_covariance(levels, options_); };
  if (auto* gaussian = std::get_if<color::GaussianModel>(&choice.model)) {
    gaussian->covariance += view_prior(gaussian->mean);
  } else {
    auto& histogram = std::get<color::HistogramModel>(choice.model);
    histogram = color::blur_histogram(histogram, view_prior);
  }
  choices_[color::label_of(color)] = std::move(choice);
  fitted_[color::label_of(color)].assign(samples.begin(), samples.end());

  std::vector<color::LabelledModel> models;
  for (std::size_t label = 0; label < choices_.size(); ++label)
    if (choices_[label]) {
      color::LabelledModel& entry = models.emplace_back();
      entry.label = static_cast<color::Label>(label);
      entry.model = choices_[label]->model;
    }
  map_ = color::ColorMap::build({color::kFieldColorNames.begin(), color::kFieldColorNames.end()}, std::move(models),
                                options_.map);
  return *choices_[color::label_of(color)];
}

std::vector<FieldColor> LearnedColors::known() const {
  std::vector<FieldColor> colors;
  for (std::size_t label = 0; label < choices_.size(); ++label)
    if (choices_[label]) colors.push_back(static_cast<FieldColor>(label));
  return colors;
}

}  // namespace autocolor::learning
