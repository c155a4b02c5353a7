#pragma once
// A camera through OpenCV's VideoCapture (a device index, a video file, an image-sequence pattern or a stream
// URL) as a robot that cannot move. Frames are converted BGR → YCbCr and resized to the camera's size.

#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "robot/sources/folder_source.hpp"
#include "robot/sources/immobile_robot.hpp"

namespace autocolor::sources {

class VideoSource final : public ImmobileRobot {
 public:
  // `location`: all digits → a device index; anything else → a file, pattern or URL.
  // Throws SourceError when it cannot be opened.
  explicit VideoSource(const std::string& location, std::optional<world::Pose2D> known_pose = std::nullopt,
                       const world::CameraIntrinsics& intrinsics = {});

  agent::RobotDescription describe() const override;
  double now() const override { return time_s_; }
  // Time: the capture's position in ms when it reports one, else frame count / fps (30 when unknown). Nothing
  // once the file or stream ends.
  std::optional<agent::CameraFrame> next_frame() override;

 private:
  cv::VideoCapture capture_;
  std::optional<world::Pose2D> known_pose_;
  world::CameraIntrinsics intrinsics_;
  double fps_ = 30;
  double time_s_ = 0;
  std::uint64_t frames_ = 0;
  cv::Mat bgr_;
};

}  // namespace autocolor::sources
