#pragma once
// The motion error model (MEM, paper eq. 7): a back-propagation network that predicts the pose error a move
// causes, from the move and the colors known while making it.
//
//   inputs (N + 3 = 8):  Δx / 3000 mm, Δy / 3000 mm, Δθ / π   (the move in the robot's frame at its start)
//                        one value per color of kLocalizationColors: +1 known, -1 not known  (N = 5)
//   hidden:              15 nodes, symmetric sigmoid (OpenCV's SIGMOID_SYM, α = 2/3, β = 1.7159)
//   outputs (3):         |error| along the robot's x, y and θ at the target, each mapped from [0, its largest
//                        training value] to [-0.8, 0.8]; predictions are mapped back and clamped at 0.
//
// Outputs are magnitudes, not signed errors: the planner needs how large the error is expected to be, and the
// mean signed error of a symmetric gait is near zero whatever the colors known. Trained with OpenCV's RPROP,
// whose weight initialisation is seeded by OpenCV itself, so training the same samples gives the same model.

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/ml.hpp>

#include "core/planning/color_set.hpp"
#include "core/world/pose.hpp"

namespace autocolor::planning {

// Expected pose error magnitudes in the robot's frame at the target.
struct PoseError {
  double x_mm = 0, y_mm = 0, theta_rad = 0;
};

// One training move: commanded `delta` (robot frame at the start), the colors the subset localizer knew, and
// the error of its pose estimate at the end against the all-colors localizer (magnitudes or signed: the
// trainer takes magnitudes).
struct MoveSample {
  world::Pose2D delta;
  ColorSet known;
  PoseError error;
};

struct MemTrainingOptions {
  int hidden_nodes = 15;
  int max_iterations = 400;   // RPROP epochs
  double min_improvement = 1e-7;  // stop when the epoch's summed squared error changes less than this

  std::string validation_error() const;  // empty when valid
};

// Bad model bytes or training input.
class MotionErrorModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MotionErrorModel {
 public:
  static constexpr int kFormatVersion = 1;
  static constexpr int kInputCount = 3 + static_cast<int>(kLocalizationColors.size());
  static constexpr double kPositionScaleMm = 3000;

  // Throws MotionErrorModelError for fewer than 10 samples or invalid options.
  static MotionErrorModel train(const std::vector<MoveSample>& samples, const MemTrainingOptions& options = {});

  PoseError predict(const world::Pose2D& delta, ColorSet known) const;
  // The same through OpenCV's own predict (slow; for checking the fast path).
  PoseError predict_with_opencv(const world::Pose2D& delta, ColorSet known) const;

  // cv::FileStorage YAML text holding the format version, the output scales and the network; read() restores it
  // bit for bit. Throws MotionErrorModelError naming what is wrong.
  std::string write() const;
  static MotionErrorModel read(const std::string& bytes);

 private:
  MotionErrorModel(cv::Ptr<cv::ml::ANN_MLP> network, Eigen::Vector3d output_max);
  static Eigen::Matrix<double, 1, kInputCount> inputs(const world::Pose2D& delta, ColorSet known);
  PoseError outputs_to_error(const double* normalised) const;

  cv::Ptr<cv::ml::ANN_MLP> network_;
  Eigen::Vector3d output_max_;  // largest training magnitude per output
  // The network's layers copied out for the fast forward pass: (inputs + 1 bias row) × outputs, row-major.
  struct Layer {
    int inputs = 0, outputs = 0;
    std::vector<double> weights;
  };
  std::vector<Layer> layers_;
  std::vector<double> input_scale_, input_shift_, output_scale_, output_shift_;
  double activation_alpha_ = 0, activation_beta_ = 0;
};

// How far a model's predictions are from the measured errors.
struct MemErrorSummary {
  std::size_t samples = 0;
  PoseError mean_absolute;  // mean |predicted - measured| per axis
  PoseError rms;            // root mean square of (predicted - measured) per axis
  PoseError mean_measured;  // mean measured magnitude per axis, for scale
};
MemErrorSummary evaluate(const MotionErrorModel& model, const std::vector<MoveSample>& samples);

}  // namespace autocolor::planning
