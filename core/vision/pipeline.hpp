#pragma once
// The per-frame vision path: frame → labels (through the color map) → regions → objects with range and
// bearing. Owns every buffer it writes, sized at construction, so that after the first frame it allocates nothing.

#include "core/color/color_map.hpp"
#include "core/color/ycbcr.hpp"
#include "core/vision/objects.hpp"
#include "core/vision/regions.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"

namespace autocolor::vision {

// The map's label indices must be FieldColor values (label names in kFieldColorNames order, as far as the map
// goes); `labels_follow_field_colors` checks that.
bool labels_follow_field_colors(const color::ColorMap& map);

// Not thread-safe; one per camera. Movable; results refer to its own buffers and stay valid until the next call.
class VisionPipeline {
 public:
  explicit VisionPipeline(world::FieldStructure structure, world::CameraIntrinsics intrinsics = {},
                          RecognitionOptions options = {}, world::HeadGeometry head_geometry = {});

  // Segments `frame` (the camera's size) with `map`, then recognises the objects in it.
  const FrameObjects& process(const color::YccImage& frame, const color::ColorMap& map, const world::HeadAngles& head);
  // The same from a frame someone else segmented (a replayed label image, a ground-truth one).
  const FrameObjects& process_labels(const color::LabelImage& labels, const world::HeadAngles& head);

  const color::LabelImage& labels() const { return labels_; }
  const RegionExtractor& regions() const { return regions_; }
  const FrameObjects& objects() const { return objects_; }
  const ObjectRecognizer& recognizer() const { return recognizer_; }

 private:
  color::LabelImage labels_;
  RegionExtractor regions_;
  ObjectRecognizer recognizer_;
  FrameObjects objects_;
};

}  // namespace autocolor::vision
