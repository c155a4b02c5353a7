#include "robot/sources/video_source.hpp"

#include <algorithm>
#include <cctype>

#include <opencv2/imgproc.hpp>

#include "robot/sources/frame_conversion.hpp"

namespace autocolor::sources {

VideoSource::VideoSource(const std::string& location, std::optional<world::Pose2D> known_pose,
                         const world::CameraIntrinsics& intrinsics)
    : known_pose_(known_pose), intrinsics_(intrinsics) {
  const bool device = !location.empty() && std::all_of(location.begin(), location.end(), [](unsigned char c) { return std::isdigit(c); });
  const bool opened = device ? capture_.open(std::stoi(location)) : capture_.open(location);
  if (!opened || !capture_.isOpened()) throw SourceError(location + ": cannot open the video source");
  const double fps = capture_.get(cv::CAP_PROP_FPS);
  if (fps > 0 && fps < 1000) fps_ = fps;
}

agent::RobotDescription VideoSource::describe() const { return {"camera", intrinsics_, false, known_pose_}; }

std::optional<agent::CameraFrame> VideoSource::next_frame() {
  if (!capture_.read(bgr_) || bgr_.empty()) return std::nullopt;
  const double position_ms = capture_.get(cv::CAP_PROP_POS_MSEC);
  // The robot's clock only moves forward, whatever the container reports.
  const double time = position_ms > 0 ? position_ms / 1000.0 : static_cast<double>(frames_) / fps_;
  time_s_ = frames_ == 0 ? std::max(0.0, time) : std::max(time_s_ + 1e-6, time);
  cv::Mat3b bgr;
  if (bgr_.channels() == 3) bgr = bgr_;
  else cv::cvtColor(bgr_, bgr, bgr_.channels() == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
  return agent::CameraFrame{bgr_to_camera_frame(bgr, intrinsics_), time_s_, {}, frames_++};
}

}  // namespace autocolor::sources
