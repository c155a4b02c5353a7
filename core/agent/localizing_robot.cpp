#include "core/agent/localizing_robot.hpp"

#include <stdexcept>
#include <string>

#include "core/localization/observations.hpp"

namespace autocolor::agent {

namespace {
constexpr std::size_t kObservationCapacity = 32;  // more than any field has landmarks
}  // namespace

LocalizingRobot::LocalizingRobot(Robot& robot, world::FieldStructure structure, const LocalizingRobotOptions& options)
    : robot_(robot),
      options_(options),
      vision_(std::move(structure), robot.describe().intrinsics, options.recognition, options.head_geometry),
      filter_(options.filter),
      checkpoint_(options.filter) {
  observations_.reserve(kObservationCapacity);
  if (!(options.walking_shake_sd_per_mm2 >= 0))
    throw std::invalid_argument("walking_shake_sd_per_mm2 must be at least 0, got " +
                                std::to_string(options.walking_shake_sd_per_mm2));
  if (options.use_lines) lines_.emplace(vision_.recognizer().structure());
}

void LocalizingRobot::start_at(const world::Pose2D& pose, std::mt19937_64& rng) {
  robot_.take_odometry();
  filter_.reset(pose, options_.start_sd, rng);
  last_.estimate = filter_.estimate();
  set_checkpoint();
}

void LocalizingRobot::start_lost(std::mt19937_64& rng) {
  robot_.take_odometry();
  filter_.reset_uniform(rng);
  last_.estimate = filter_.estimate();
  set_checkpoint();
}

void LocalizingRobot::set_checkpoint() {
  checkpoint_ = filter_;
  odometry_since_checkpoint_ = {};
}

void LocalizingRobot::return_to_checkpoint(std::mt19937_64& rng) {
  filter_ = checkpoint_;
  filter_.predict(odometry_since_checkpoint_, rng);
  set_checkpoint();
  last_.estimate = filter_.estimate();
}

const LocalizedFrame* LocalizingRobot::step(const color::ColorMap* map, std::mt19937_64& rng) {
  if (map && !vision::labels_follow_field_colors(*map))
    throw std::invalid_argument("the color map's labels are not the field colors in their order");
  std::optional<CameraFrame> frame = robot_.next_frame();
  if (!frame) return nullptr;
  last_.frame = std::move(*frame);
  last_.odometry = robot_.take_odometry();
  filter_.predict(last_.odometry, rng);
  odometry_since_checkpoint_ = world::compose(odometry_since_checkpoint_, last_.odometry);
  observations_.clear();
  last_.objects = nullptr;
  if (map) {
    last_.objects = &vision_.process(last_.frame.image, *map, last_.frame.head);
    localization::landmark_observations(*last_.objects, structure(), observations_, options_.min_landmark_confidence);
    if (observations_trusted_) {
      filter_.update(observations_, rng);
      if (lines_) {
        line_points_.clear();
        for (const vision::LinePoint& point : last_.objects->line_points) line_points_.push_back(point.ground_mm);
        filter_.update_lines(line_points_, *lines_, rng, robot_.is_walking() ? options_.walking_shake_sd_per_mm2 : 0);
      }
    }
  }
  last_.observations = observations_;
  last_.estimate = filter_.estimate();
  return &last_;
}

}  // namespace autocolor::agent
