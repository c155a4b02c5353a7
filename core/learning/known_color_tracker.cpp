#include "core/learning/known_color_tracker.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/localization/observations.hpp"

namespace autocolor::learning {

KnownColorTracker::KnownColorTracker(agent::Robot& robot, const world::FieldStructure& field, std::mt19937_64& rng,
                                     const KnownColorTrackerOptions& options)
    : robot_(robot),
      rng_(rng),
      options_(options),
      vision_(field, robot.describe().intrinsics, options.recognition, options.head_geometry),
      filter_(options.filter),
      lines_(field) {}

void KnownColorTracker::start_at(const world::Pose2D& start) {
  robot_.take_odometry();
  filter_.reset(start, options_.start_sd, rng_);
  estimate_ = filter_.estimate();
}

std::optional<agent::CameraFrame> KnownColorTracker::next_frame(const color::ColorMap* known) {
  std::optional<agent::CameraFrame> frame = robot_.next_frame();
  if (!frame) return frame;
  filter_.predict(robot_.take_odometry(), rng_);
  if (known) {
    const vision::FrameObjects& objects = vision_.process(frame->image, *known, frame->head);
    localization::landmark_observations(objects, vision_.recognizer().structure(), landmarks_,
                                        options_.min_landmark_confidence);
    filter_.update(landmarks_, rng_);
    if (options_.use_lines) {
      line_points_.clear();
      for (const vision::LinePoint& point : objects.line_points) line_points_.push_back(point.ground_mm);
      filter_.update_lines(line_points_, lines_, rng_);
    }
  }
  estimate_ = filter_.estimate();
  return frame;
}

PoseUncertainty KnownColorTracker::uncertainty() const {
  const Eigen::Matrix3d& covariance = estimate_.covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  return {std::max(options_.min_uncertainty.position_mm, std::sqrt(std::max(0.0, position.eigenvalues().maxCoeff()))),
          std::max(options_.min_uncertainty.heading_rad, std::sqrt(std::max(0.0, covariance(2, 2))))};
}

}  // namespace autocolor::learning
