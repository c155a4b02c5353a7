#include "core/learning/structure_view.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

#include "core/learning/internal/ray_cast.hpp"

namespace autocolor::learning {

namespace {
constexpr std::uint16_t kNothingCode = 0, kCarpetCode = 1, kLineCode = 2, kFirstPartCode = 3;
constexpr int kSlotsPerObject = kMaxBandsPerObject + 1;  // slot 0: below the bands

// Which part of an object a hit at height z belongs to. Objects other than beacons are one part.
int band_at_height(const world::FieldObject& object, double z) {
  if (object.kind != world::ObjectKind::Beacon) return object.bands.empty() ? Surface::kBelowBands : 0;
  for (std::size_t i = 0; i < object.bands.size(); ++i)
    if (z >= object.bands[i].bottom_mm && z <= object.bands[i].top_mm) return static_cast<int>(i);
  // Above every band only on the top cap's rim (rounding): the top band.
  if (!object.bands.empty() && z > object.bands.back().top_mm) return static_cast<int>(object.bands.size()) - 1;
  return Surface::kBelowBands;
}

StructureView render(const world::FieldStructure& field, std::optional<int> only_object,
                     const world::CameraIntrinsics& intrinsics, const world::CameraPose& camera) {
  StructureView view{cv::Mat1w(intrinsics.height, intrinsics.width, kNothingCode),
                     cv::Mat1f(intrinsics.height, intrinsics.width, std::numeric_limits<float>::infinity()),
                     color::LabelImage(intrinsics.height, intrinsics.width, color::kUnknownLabel)};
  const int first = only_object.value_or(0);
  const int last = only_object ? *only_object + 1 : static_cast<int>(field.objects.size());
  for (int v = 0; v < intrinsics.height; ++v) {
    for (int u = 0; u < intrinsics.width; ++u) {
      const Eigen::Vector3d ray = world::pixel_ray(intrinsics, camera, u + 0.5, v + 0.5);
      double nearest = std::numeric_limits<double>::infinity();
      Surface surface;
      for (int i = first; i < last; ++i) {
        const world::FieldObject& object = field.objects[static_cast<std::size_t>(i)];
        const std::optional<double> t = internal::hit_object(camera.position, ray, object);
        if (t && *t < nearest) {
          nearest = *t;
          surface = Surface::part(i, band_at_height(object, camera.position.z() + *t * ray.z()));
        }
      }
      if (!only_object && surface.kind == SurfaceKind::Nothing && ray.z() < -1e-9) {
        const double t = -camera.position.z() / ray.z();
        const Eigen::Vector2d ground = (camera.position + t * ray).head<2>();
        if (field.on_carpet(ground)) {
          nearest = t;
          surface = field.on_line(ground) ? Surface::line() : Surface::carpet();
        }
      }
      if (surface.kind == SurfaceKind::Nothing) continue;
      view.surface(v, u) = surface_code(surface);
      view.depth_mm(v, u) = static_cast<float>(nearest);
      if (const auto color = surface_color(field, surface)) view.labels(v, u) = color::label_of(*color);
    }
  }
  return view;
}
}  // namespace

std::uint16_t surface_code(const Surface& surface) {
  switch (surface.kind) {
    case SurfaceKind::Nothing: return kNothingCode;
    case SurfaceKind::Carpet: return kCarpetCode;
    case SurfaceKind::Line: return kLineCode;
    case SurfaceKind::ObjectPart:
      assert(surface.object >= 0 && surface.band < kMaxBandsPerObject);
      return static_cast<std::uint16_t>(kFirstPartCode + surface.object * kSlotsPerObject + surface.band + 1);
  }
  return kNothingCode;
}

Surface surface_of_code(std::uint16_t code) {
  if (code == kCarpetCode) return Surface::carpet();
  if (code == kLineCode) return Surface::line();
  if (code < kFirstPartCode) return {};
  const int index = code - kFirstPartCode;
  return Surface::part(index / kSlotsPerObject, index % kSlotsPerObject - 1);
}

std::optional<FieldColor> surface_color(const world::FieldStructure& field, const Surface& surface) {
  switch (surface.kind) {
    case SurfaceKind::Nothing: return std::nullopt;
    case SurfaceKind::Carpet: return FieldColor::Green;
    case SurfaceKind::Line: return FieldColor::White;
    case SurfaceKind::ObjectPart: {
      const world::FieldObject& object = field.objects.at(static_cast<std::size_t>(surface.object));
      if (surface.band >= 0) return object.bands.at(static_cast<std::size_t>(surface.band)).color;
      // Below a beacon's bands stands its white pole; other objects without bands have no field color.
      if (object.kind == world::ObjectKind::Beacon) return FieldColor::White;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

cv::Mat1b StructureView::mask_of(const Surface& wanted) const {
  cv::Mat1b mask;
  cv::compare(surface, surface_code(wanted), mask, cv::CMP_EQ);
  return mask;
}

StructureView render_structure(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                               const world::CameraPose& camera) {
  assert(field.objects.size() < (0xFFFF - kFirstPartCode) / kSlotsPerObject);
  return render(field, std::nullopt, intrinsics, camera);
}

StructureView render_object(const world::FieldStructure& field, int object, const world::CameraIntrinsics& intrinsics,
                            const world::CameraPose& camera) {
  assert(object >= 0 && object < static_cast<int>(field.objects.size()));
  return render(field, object, intrinsics, camera);
}

}  // namespace autocolor::learning
