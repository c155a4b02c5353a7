#include "core/vision/pipeline.hpp"

#include <stdexcept>
#include <string>

namespace autocolor::vision {

bool labels_follow_field_colors(const color::ColorMap& map) {
  const auto& names = map.label_names();
  if (names.size() > color::kFieldColorCount) return false;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] != color::kFieldColorNames[i]) return false;
  return true;
}

VisionPipeline::VisionPipeline(world::FieldStructure structure, world::CameraIntrinsics intrinsics,
                               RecognitionOptions options, world::HeadGeometry head_geometry)
    : labels_(intrinsics.height, intrinsics.width, color::kUnknownLabel),
      regions_(intrinsics.width, intrinsics.height),
      recognizer_(std::move(structure), intrinsics, options, head_geometry),
      objects_(recognizer_.make_output()) {}

const FrameObjects& VisionPipeline::process(const color::YccImage& frame, const color::ColorMap& map,
                                            const world::HeadAngles& head) {
  if (frame.rows != labels_.rows || frame.cols != labels_.cols)
    throw std::invalid_argument("VisionPipeline: frame is " + std::to_string(frame.cols) + "x" +
                                std::to_string(frame.rows) + ", the camera's " + std::to_string(labels_.cols) + "x" +
                                std::to_string(labels_.rows));
  map.apply(frame, labels_);
  return process_labels(labels_, head);
}

const FrameObjects& VisionPipeline::process_labels(const color::LabelImage& labels, const world::HeadAngles& head) {
  regions_.extract(labels);
  recognizer_.recognize(regions_, labels, head, objects_);
  return objects_;
}

}  // namespace autocolor::vision
