#include "server/daemon/loop_support.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

namespace autocolor::daemon {

void Pacer::wait_for(double robot_time_s, const std::atomic<bool>& stop) {
  const auto now = Clock::now();
  if (!started_) {
    start_wall_ = now;
    start_robot_ = robot_time_s;
    started_ = true;
    return;
  }
  auto target = start_wall_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>((robot_time_s - start_robot_) / speed_));
  if (now > target + std::chrono::milliseconds(500)) {
    start_wall_ = now;
    start_robot_ = robot_time_s;
    return;
  }
  while (!stop.load() && Clock::now() < target) {
    std::this_thread::sleep_until(std::min(target, Clock::now() + std::chrono::milliseconds(50)));
  }
}

double RateMeter::tick(Clock::time_point now) {
  times_.push_back(now);
  while (!times_.empty() && seconds_between(times_.front(), now) > 1.0) times_.pop_front();
  if (times_.size() < 2) return 0;
  return static_cast<double>(times_.size() - 1) / seconds_between(times_.front(), now);
}

bool little_carpet_ahead(const color::LabelImage& labels, int rows, double share) {
  const auto green = color::label_of(color::FieldColor::Green);
  const int first_row = std::max(0, labels.rows - rows), first_col = labels.cols / 3, last_col = 2 * labels.cols / 3;
  int carpet = 0, pixels = 0;
  for (int row = first_row; row < labels.rows; ++row)
    for (int col = first_col; col < last_col; ++col) {
      carpet += labels(row, col) == green;
      ++pixels;
    }
  return pixels > 0 && carpet <= share * pixels;
}

void Wander::step(agent::Robot& robot, double robot_time_s, const color::LabelImage* labels) {
  const double pan = 0.7 * std::sin(2 * std::numbers::pi * robot_time_s / 8.0);
  robot.set_head({pan, -0.15});
  // The head sweeps: a view to the side at the edge turns the robot back too, which is only cautious.
  const bool leaving_the_carpet = forward_ && labels && little_carpet_ahead(*labels, 10, 0.2);
  if (leaving_the_carpet) {
    robot.stop_walking();
    robot.walk(agent::WalkCommand::relative({0, 0, std::numbers::pi}));
    forward_ = false;
    leg_ = 0;  // then forward again, away from the edge
    return;
  }
  if (robot.is_walking()) return;
  forward_ = leg_ % 2 == 0;
  robot.walk(agent::WalkCommand::relative(forward_ ? world::Pose2D{500, 0, 0} : world::Pose2D{0, 0, std::numbers::pi / 2}));
  ++leg_;
}

std::optional<agent::CameraFrame> CaptureTimedRobot::next_frame() {
  const auto start = Clock::now();
  auto frame = robot_.next_frame();
  last_capture_s_ = seconds_between(start, Clock::now());
  return frame;
}

void copy_detections(const vision::FrameObjects& objects, const world::FieldStructure& field,
                     std::vector<Detection>& out) {
  out.reserve(objects.detections.size());
  for (const auto& detection : objects.detections) {
    const auto& object = field.objects[static_cast<std::size_t>(detection.object_index)];
    const color::FieldColor color = detection.band_count > 0 ? detection.bands[0].color : object.bands.front().color;
    out.push_back({object.id, std::string(color::name_of(color)), detection.box});
  }
}

void copy_particles(const localization::ParticleFilter& filter, std::size_t limit, std::vector<Particle>& out) {
  const std::size_t stride = std::max<std::size_t>(1, (filter.size() + limit - 1) / std::max<std::size_t>(limit, 1));
  out.reserve(filter.size() / stride + 1);
  for (std::size_t i = 0; i < filter.size(); i += stride) out.push_back({filter.particle(i), filter.weight(i)});
}

}  // namespace autocolor::daemon
