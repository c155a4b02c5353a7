#pragma once
// A folder of recorded frames replayed as a robot that cannot move: PNG files in name order, either directly in
// the folder or in its images/ subfolder (the labelled-folder format). A meta.json beside them may say
// {"colorspace": "YCbCr" | "RGB", "fps": 30}; without it the frames are YCbCr (PNG channels Y, Cb, Cr) at 30 fps,
// or whatever a labelled folder's labels.json says the colorspace is.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "robot/sources/immobile_robot.hpp"

namespace autocolor::sources {

// Bad recorded input (missing folder, unreadable frame, malformed meta.json), naming the file.
class SourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderSource final : public ImmobileRobot {
 public:
  // Throws SourceError when the folder holds no PNG frames or its meta.json is malformed.
  explicit FolderSource(const std::filesystem::path& folder, std::optional<world::Pose2D> known_pose = std::nullopt,
                        const world::CameraIntrinsics& intrinsics = {});

  agent::RobotDescription describe() const override;
  double now() const override { return time_s_; }
  // Frames come out at 1/fps intervals of robot time; nothing after the last. Frames of another size are resized.
  std::optional<agent::CameraFrame> next_frame() override;

  std::size_t frame_count() const { return paths_.size(); }

 private:
  std::vector<std::filesystem::path> paths_;
  bool rgb_ = false;
  double fps_ = 30;
  std::optional<world::Pose2D> known_pose_;
  world::CameraIntrinsics intrinsics_;
  std::size_t next_ = 0;
  double time_s_ = 0;
};

}  // namespace autocolor::sources
