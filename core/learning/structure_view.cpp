#include "core/learning/structure_view.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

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

// The pixels an object can cover: a rectangle around its bounding corners' images (the whole image when one is
// behind the camera, none when all are: every pixel's ray points ahead), a pixel beyond for rounding. A field's
// clutter and robots each cover a few percent of a view, and a ray need not be cast at the rest.
struct ImageExtent {
  int object;
  int u_begin, u_end, v_begin, v_end;  // half-open
};

std::optional<ImageExtent> image_extent(const world::FieldStructure& field, int object,
                                        const world::CameraIntrinsics& intrinsics, const world::CameraPose& camera) {
  ImageExtent extent{object, 0, intrinsics.width, 0, intrinsics.height};
  double u_low = std::numeric_limits<double>::infinity(), u_high = -u_low, v_low = u_low, v_high = -u_low;
  const auto corners = internal::bounding_corners(field.objects[static_cast<std::size_t>(object)]);
  if (std::all_of(corners.begin(), corners.end(), [&](const Eigen::Vector3d& corner) {
        return (camera.field_from_camera.transpose() * (corner - camera.position)).z() <= 0;
      }))
    return std::nullopt;
  for (const Eigen::Vector3d& corner : corners) {
    const std::optional<Eigen::Vector2d> pixel = world::project(intrinsics, camera, corner);
    if (!pixel) return extent;
    u_low = std::min(u_low, pixel->x()), u_high = std::max(u_high, pixel->x());
    v_low = std::min(v_low, pixel->y()), v_high = std::max(v_high, pixel->y());
  }
  // Pixel u's centre is at u + 0.5.
  const auto first = [](double low) { return static_cast<int>(std::floor(std::max(-1e6, low) - 0.5)) - 1; };
  const auto past = [](double high) { return static_cast<int>(std::ceil(std::min(1e6, high) - 0.5)) + 2; };
  extent.u_begin = std::max(0, first(u_low)), extent.u_end = std::min(intrinsics.width, past(u_high));
  extent.v_begin = std::max(0, first(v_low)), extent.v_end = std::min(intrinsics.height, past(v_high));
  if (extent.u_begin >= extent.u_end || extent.v_begin >= extent.v_end) return std::nullopt;
  return extent;
}

StructureView render(const world::FieldStructure& field, std::optional<int> only_object,
                     const world::CameraIntrinsics& intrinsics, const world::CameraPose& camera) {
  StructureView view{cv::Mat1w(intrinsics.height, intrinsics.width, kNothingCode),
                     cv::Mat1f(intrinsics.height, intrinsics.width, std::numeric_limits<float>::infinity()),
                     color::LabelImage(intrinsics.height, intrinsics.width, color::kUnknownLabel),
                     std::vector<int>(kFirstPartCode + field.objects.size() * kSlotsPerObject, 0)};
  const int first = only_object.value_or(0);
  const int last = only_object ? *only_object + 1 : static_cast<int>(field.objects.size());
  std::vector<ImageExtent> extents;
  for (int i = first; i < last; ++i)
    if (const std::optional<ImageExtent> extent = image_extent(field, i, intrinsics, camera)) extents.push_back(*extent);
  const world::PixelRays rays(intrinsics, camera);
  std::vector<const ImageExtent*> in_row;
  for (int v = 0; v < intrinsics.height; ++v) {
    in_row.clear();
    for (const ImageExtent& extent : extents)
      if (v >= extent.v_begin && v < extent.v_end) in_row.push_back(&extent);
    // One object alone covers only its extent: the rest of the image stays Nothing without a ray.
    if (only_object && in_row.empty()) continue;
    const int u_begin = only_object ? in_row.front()->u_begin : 0;
    const int u_end = only_object ? in_row.front()->u_end : intrinsics.width;
    for (int u = u_begin; u < u_end; ++u) {
      const Eigen::Vector3d ray = rays(u + 0.5, v + 0.5);
      double nearest = std::numeric_limits<double>::infinity();
      Surface surface;
      for (const ImageExtent* extent : in_row) {
        if (u < extent->u_begin || u >= extent->u_end) continue;
        const world::FieldObject& object = field.objects[static_cast<std::size_t>(extent->object)];
        const std::optional<double> t = internal::hit_object(camera.position, ray, object);
        if (!t) continue;
        const Surface part = Surface::part(extent->object, band_at_height(object, camera.position.z() + *t * ray.z()));
        ++view.silhouette_counts[surface_code(part)];
        if (*t < nearest) {
          nearest = *t;
          surface = part;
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

int StructureView::silhouette_pixels(const Surface& part) const {
  assert(part.kind == SurfaceKind::ObjectPart);
  return silhouette_counts.at(surface_code(part));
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
