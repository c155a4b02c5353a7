#pragma once
// What the known structure predicts the camera sees from a pose: for every pixel, which surface (carpet, line,
// an object's band, a beacon's pole) its ray meets first, how far away, and that surface's color.
// This is the robot's only source of labels while it learns (paper §V-B, Execution).

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

using color::FieldColor;

enum class SurfaceKind : std::uint8_t { Nothing, Carpet, Line, ObjectPart };

// One surface of the structure. For ObjectPart, `band` indexes FieldObject::bands, or is kBelowBands for the
// part of an object below its lowest band (a beacon's white pole) or an object without bands.
struct Surface {
  static constexpr int kBelowBands = -1;
  SurfaceKind kind = SurfaceKind::Nothing;
  int object = -1;
  int band = kBelowBands;

  static Surface carpet() { return {SurfaceKind::Carpet, -1, kBelowBands}; }
  static Surface line() { return {SurfaceKind::Line, -1, kBelowBands}; }
  static Surface part(int object, int band) { return {SurfaceKind::ObjectPart, object, band}; }
  friend bool operator==(const Surface&, const Surface&) = default;
};

// Surfaces are stored per pixel as a 16-bit code; up to kMaxBandsPerObject bands an object.
inline constexpr int kMaxBandsPerObject = 15;
std::uint16_t surface_code(const Surface& surface);
Surface surface_of_code(std::uint16_t code);

// The color a surface has by the structure, or nothing (background, a distractor robot's body).
std::optional<FieldColor> surface_color(const world::FieldStructure& field, const Surface& surface);

struct StructureView {
  cv::Mat1w surface;   // surface_code() of the first surface each pixel's centre ray meets
  cv::Mat1f depth_mm;  // distance along that ray; +inf where it meets nothing
  color::LabelImage labels;  // label_of(surface color), kUnknownLabel where the surface has none
  // Per surface code, the pixels whose ray meets that object part with every other object ignored: its
  // unoccluded silhouette, counted as the render tests each object anyway.
  std::vector<int> silhouette_counts;

  // Pixels showing `surface` (255) and the rest (0).
  cv::Mat1b mask_of(const Surface& surface) const;
  // The pixels of an object part's unoccluded silhouette (render_object's mask_of(part), without a second render).
  int silhouette_pixels(const Surface& part) const;
};

// Ray-casts every pixel centre: objects (beacons as banded cylinders, goals and robots as boxes, the ball as a
// sphere; the nearest hit wins), else the carpet plane, where painted lines are Line and the rest Carpet;
// beyond the carpet and above the horizon Nothing.
StructureView render_structure(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                               const world::CameraPose& camera);

// The same for one object alone (no carpet, no other object): its unoccluded silhouette.
StructureView render_object(const world::FieldStructure& field, int object, const world::CameraIntrinsics& intrinsics,
                            const world::CameraPose& camera);

}  // namespace autocolor::learning
