#include "robot/sources/folder_source.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "robot/sources/frame_conversion.hpp"
#include "robot/sources/ycc_png.hpp"

namespace autocolor::sources {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& path) {
  std::ifstream file(path);
  try {
    return nlohmann::json::parse(file);
  } catch (const nlohmann::json::exception& error) {
    throw SourceError(path.string() + ": not valid JSON: " + error.what());
  }
}

bool colorspace_is_rgb(const nlohmann::json& document, const fs::path& path) {
  if (!document.contains("colorspace")) return false;
  const nlohmann::json& value = document["colorspace"];
  if (value == "RGB") return true;
  if (value == "YCbCr") return false;
  throw SourceError(path.string() + ": colorspace: expected \"YCbCr\" or \"RGB\"");
}

}  // namespace

FolderSource::FolderSource(const fs::path& folder, std::optional<world::Pose2D> known_pose,
                           const world::CameraIntrinsics& intrinsics)
    : known_pose_(known_pose), intrinsics_(intrinsics) {
  if (!fs::is_directory(folder)) throw SourceError(folder.string() + ": not a folder");
  const fs::path frames_folder = fs::is_directory(folder / "images") ? folder / "images" : folder;
  for (const fs::directory_entry& entry : fs::directory_iterator(frames_folder))
    if (entry.is_regular_file() && entry.path().extension() == ".png") paths_.push_back(entry.path());
  std::sort(paths_.begin(), paths_.end());
  if (paths_.empty()) throw SourceError(frames_folder.string() + ": no .png frames");
  if (fs::exists(folder / "labels.json")) rgb_ = colorspace_is_rgb(read_json(folder / "labels.json"), folder / "labels.json");
  if (fs::exists(folder / "meta.json")) {
    const fs::path meta_path = folder / "meta.json";
    const nlohmann::json meta = read_json(meta_path);
    if (meta.contains("colorspace")) rgb_ = colorspace_is_rgb(meta, meta_path);
    if (meta.contains("fps")) {
      if (!meta["fps"].is_number() || !(meta["fps"].get<double>() > 0))
        throw SourceError(meta_path.string() + ": fps: expected a number > 0");
      fps_ = meta["fps"].get<double>();
    }
  }
}

agent::RobotDescription FolderSource::describe() const { return {"recorded", intrinsics_, false, known_pose_}; }

std::optional<agent::CameraFrame> FolderSource::next_frame() {
  if (next_ >= paths_.size()) return std::nullopt;
  const fs::path& path = paths_[next_];
  color::YccImage frame;
  if (rgb_) {
    const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw SourceError(path.string() + ": cannot read the image");
    frame = bgr_to_camera_frame(bgr, intrinsics_);
  } else {
    frame = resize_to_camera(read_ycc_png(path), intrinsics_);
  }
  time_s_ = static_cast<double>(next_) / fps_;
  return agent::CameraFrame{std::move(frame), time_s_, {}, next_++};
}

}  // namespace autocolor::sources
