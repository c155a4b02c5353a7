#include "core/planning/motion_error_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>

namespace autocolor::planning {

namespace {
constexpr double kOutputLow = -0.8, kOutputHigh = 0.8;
constexpr int kOutputCount = 3;

std::array<double, kOutputCount> magnitudes(const PoseError& error) {
  return {std::abs(error.x_mm), std::abs(error.y_mm), std::abs(error.theta_rad)};
}
}  // namespace

std::string MemTrainingOptions::validation_error() const {
  if (hidden_nodes < 2 || hidden_nodes > 64) return "hidden_nodes: need 2 to 64";
  if (max_iterations < 1) return "max_iterations: need at least 1";
  if (!(min_improvement >= 0)) return "min_improvement must not be negative";
  return {};
}

MotionErrorModel::MotionErrorModel(cv::Ptr<cv::ml::ANN_MLP> network, Eigen::Vector3d output_max)
    : network_(std::move(network)), output_max_(output_max) {
  const cv::Mat sizes = network_->getLayerSizes();
  const int layer_count = static_cast<int>(sizes.total());
  if (layer_count < 2 || sizes.at<int>(0) != kInputCount || sizes.at<int>(layer_count - 1) != kOutputCount)
    throw MotionErrorModelError("motion error model: the network must have " + std::to_string(kInputCount) +
                                " inputs and " + std::to_string(kOutputCount) + " outputs");
  const auto scale_pairs = [](const cv::Mat& pairs, std::vector<double>& scale, std::vector<double>& shift) {
    for (int i = 0; i + 1 < static_cast<int>(pairs.total()); i += 2) {
      scale.push_back(pairs.at<double>(i));
      shift.push_back(pairs.at<double>(i + 1));
    }
  };
  scale_pairs(network_->getWeights(0), input_scale_, input_shift_);
  scale_pairs(network_->getWeights(layer_count), output_scale_, output_shift_);
  for (int layer = 1; layer < layer_count; ++layer) {
    const cv::Mat weights = network_->getWeights(layer);
    Layer copy{weights.rows - 1, weights.cols, {}};
    for (int r = 0; r < weights.rows; ++r)
      for (int c = 0; c < weights.cols; ++c) copy.weights.push_back(weights.at<double>(r, c));
    layers_.push_back(std::move(copy));
  }
  // OpenCV exposes the activation only through its written parameters: SIGMOID_SYM with (α, β) = (f_param1,
  // f_param2), the defaults filled in.
  cv::FileStorage params(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  network_->write(params);
  const cv::FileStorage written(params.releaseAndGetString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  if (static_cast<std::string>(written["activation_function"]) != "SIGMOID_SYM")
    throw MotionErrorModelError("motion error model: the network must use the SIGMOID_SYM activation");
  activation_alpha_ = static_cast<double>(written["f_param1"]);
  activation_beta_ = static_cast<double>(written["f_param2"]);
}

Eigen::Matrix<double, 1, MotionErrorModel::kInputCount> MotionErrorModel::inputs(const world::Pose2D& delta,
                                                                                  ColorSet known) {
  Eigen::Matrix<double, 1, kInputCount> in;
  in[0] = delta.x / kPositionScaleMm;
  in[1] = delta.y / kPositionScaleMm;
  in[2] = world::normalize_angle(delta.theta) / std::numbers::pi;
  for (std::size_t i = 0; i < kLocalizationColors.size(); ++i)
    in[static_cast<int>(3 + i)] = known.contains(kLocalizationColors[i]) ? 1.0 : -1.0;
  return in;
}

PoseError MotionErrorModel::outputs_to_error(const double* normalised) const {
  double error[kOutputCount];
  for (int k = 0; k < kOutputCount; ++k)
    error[k] = std::max(0.0, (normalised[k] - kOutputLow) / (kOutputHigh - kOutputLow) * output_max_[k]);
  return {error[0], error[1], error[2]};
}

MotionErrorModel MotionErrorModel::train(const std::vector<MoveSample>& samples, const MemTrainingOptions& options) {
  if (const std::string problem = options.validation_error(); !problem.empty())
    throw MotionErrorModelError("motion error model training options: " + problem);
  if (samples.size() < 10)
    throw MotionErrorModelError("motion error model: need at least 10 training moves, got " +
                                std::to_string(samples.size()));
  Eigen::Vector3d output_max = Eigen::Vector3d::Zero();
  for (const MoveSample& sample : samples) {
    const auto m = magnitudes(sample.error);
    for (int k = 0; k < kOutputCount; ++k) {
      if (!std::isfinite(m[k])) throw MotionErrorModelError("motion error model: a training error is not finite");
      output_max[k] = std::max(output_max[k], m[k]);
    }
  }
  for (int k = 0; k < kOutputCount; ++k) output_max[k] = std::max(output_max[k], 1e-9);

  const int rows = static_cast<int>(samples.size());
  cv::Mat in(rows, kInputCount, CV_32F), out(rows, kOutputCount, CV_32F);
  for (int r = 0; r < rows; ++r) {
    const MoveSample& sample = samples[static_cast<std::size_t>(r)];
    const auto row = inputs(sample.delta, sample.known);
    for (int c = 0; c < kInputCount; ++c) in.at<float>(r, c) = static_cast<float>(row[c]);
    const auto m = magnitudes(sample.error);
    for (int k = 0; k < kOutputCount; ++k)
      out.at<float>(r, k) = static_cast<float>(kOutputLow + (kOutputHigh - kOutputLow) * m[k] / output_max[k]);
  }

  cv::Ptr<cv::ml::ANN_MLP> network = cv::ml::ANN_MLP::create();
  network->setLayerSizes(std::vector<int>{kInputCount, options.hidden_nodes, kOutputCount});
  network->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 0, 0);
  network->setTrainMethod(cv::ml::ANN_MLP::RPROP, 0.1, FLT_EPSILON);
  network->setTermCriteria(cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, options.max_iterations,
                                            options.min_improvement));
  if (!network->train(cv::ml::TrainData::create(in, cv::ml::ROW_SAMPLE, out),
                      cv::ml::ANN_MLP::NO_INPUT_SCALE | cv::ml::ANN_MLP::NO_OUTPUT_SCALE))
    throw MotionErrorModelError("motion error model: training did not run");
  return MotionErrorModel(std::move(network), output_max);
}

PoseError MotionErrorModel::predict(const world::Pose2D& delta, ColorSet known) const {
  const auto raw = inputs(delta, known);
  // Small fixed buffers: this runs for every step the search evaluates.
  constexpr int kMaxWidth = 64;
  double x[kMaxWidth], sums[kMaxWidth];
  for (int i = 0; i < kInputCount; ++i) x[i] = raw[i] * input_scale_[static_cast<std::size_t>(i)] + input_shift_[static_cast<std::size_t>(i)];
  for (const Layer& layer : layers_) {
    assert(layer.outputs <= kMaxWidth);
    const double* bias = layer.weights.data() + static_cast<std::size_t>(layer.inputs * layer.outputs);
    for (int j = 0; j < layer.outputs; ++j) sums[j] = bias[j];
    for (int i = 0; i < layer.inputs; ++i) {
      const double* row = layer.weights.data() + static_cast<std::size_t>(i * layer.outputs);
      for (int j = 0; j < layer.outputs; ++j) sums[j] += x[i] * row[j];
    }
    // OpenCV's SIGMOID_SYM: β (1 - e^(-αs)) / (1 + e^(-αs)).
    for (int j = 0; j < layer.outputs; ++j) {
      const double e = std::exp(-activation_alpha_ * sums[j]);
      x[j] = std::isinf(e) ? -activation_beta_ : activation_beta_ * (1.0 - e) / (1.0 + e);
    }
  }
  double normalised[kOutputCount];
  for (int k = 0; k < kOutputCount; ++k) normalised[k] = x[k] * output_scale_[k] + output_shift_[k];
  return outputs_to_error(normalised);
}

PoseError MotionErrorModel::predict_with_opencv(const world::Pose2D& delta, ColorSet known) const {
  const auto raw = inputs(delta, known);
  cv::Mat in(1, kInputCount, CV_64F), out;
  for (int i = 0; i < kInputCount; ++i) in.at<double>(0, i) = raw[i];
  network_->predict(in, out);
  double normalised[kOutputCount];
  for (int k = 0; k < kOutputCount; ++k) normalised[k] = out.at<double>(0, k);
  return outputs_to_error(normalised);
}

std::string MotionErrorModel::write() const {
  cv::FileStorage storage(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  storage << "format" << "autocolor-motion-error-model";
  storage << "format_version" << kFormatVersion;
  storage << "output_max" << std::vector<double>{output_max_[0], output_max_[1], output_max_[2]};
  storage << "network" << "{";
  network_->write(storage);
  storage << "}";
  return storage.releaseAndGetString();
}

MotionErrorModel MotionErrorModel::read(const std::string& bytes) {
  cv::FileStorage storage;
  try {
    storage.open(bytes, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& error) {
    throw MotionErrorModelError(std::string("motion error model: not a readable model: ") + error.what());
  }
  if (!storage.isOpened() || static_cast<std::string>(storage["format"]) != "autocolor-motion-error-model")
    throw MotionErrorModelError("motion error model: format: not an autocolor motion error model");
  if (static_cast<int>(storage["format_version"]) != kFormatVersion)
    throw MotionErrorModelError("motion error model: format_version: expected " + std::to_string(kFormatVersion));
  std::vector<double> output_max;
  storage["output_max"] >> output_max;
  if (output_max.size() != kOutputCount ||
      !std::all_of(output_max.begin(), output_max.end(), [](double v) { return std::isfinite(v) && v > 0; }))
    throw MotionErrorModelError("motion error model: output_max: expected 3 positive numbers");
  const cv::FileNode network_node = storage["network"];
  if (network_node.empty() || !network_node.isMap())
    throw MotionErrorModelError("motion error model: network: missing");
  cv::Ptr<cv::ml::ANN_MLP> network = cv::ml::ANN_MLP::create();
  try {
    network->read(network_node);
  } catch (const cv::Exception& error) {
    throw MotionErrorModelError(std::string("motion error model: network: ") + error.what());
  }
  if (!network->isTrained()) throw MotionErrorModelError("motion error model: network: no trained weights");
  return MotionErrorModel(std::move(network), {output_max[0], output_max[1], output_max[2]});
}

MemErrorSummary evaluate(const MotionErrorModel& model, const std::vector<MoveSample>& samples) {
  MemErrorSummary summary;
  summary.samples = samples.size();
  if (samples.empty()) return summary;
  std::array<double, 3> absolute{}, squared{}, measured{};
  for (const MoveSample& sample : samples) {
    const auto predicted = magnitudes(model.predict(sample.delta, sample.known));
    const auto actual = magnitudes(sample.error);
    for (int k = 0; k < kOutputCount; ++k) {
      absolute[k] += std::abs(predicted[k] - actual[k]);
      squared[k] += (predicted[k] - actual[k]) * (predicted[k] - actual[k]);
      measured[k] += actual[k];
    }
  }
  const double n = static_cast<double>(samples.size());
  summary.mean_absolute = {absolute[0] / n, absolute[1] / n, absolute[2] / n};
  summary.rms = {std::sqrt(squared[0] / n), std::sqrt(squared[1] / n), std::sqrt(squared[2] / n)};
  summary.mean_measured = {measured[0] / n, measured[1] / n, measured[2] / n};
  return summary;
}

}  // namespace autocolor::planning
