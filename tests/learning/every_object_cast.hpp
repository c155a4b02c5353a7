#pragma once
// The structure's nearest solid along each pixel's centre ray, every object tested at every pixel: the oracle the
// image-extent culling of render_structure must agree with, and its benchmark's baseline.

#include <limits>

#include <opencv2/core/mat.hpp>

#include "core/learning/internal/ray_cast.hpp"
#include "core/world/camera.hpp"

namespace autocolor::learning::test {

struct NearestSolids {
  cv::Mat1i object;    // index into FieldStructure::objects, -1 where the ray meets none
  cv::Mat1d depth_mm;  // +inf where it meets none
};

inline NearestSolids cast_every_object(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                       const world::CameraPose& camera) {
  NearestSolids nearest{cv::Mat1i(intrinsics.height, intrinsics.width, -1),
                        cv::Mat1d(intrinsics.height, intrinsics.width, std::numeric_limits<double>::infinity())};
  for (int v = 0; v < intrinsics.height; ++v)
    for (int u = 0; u < intrinsics.width; ++u) {
      const Eigen::Vector3d ray = world::pixel_ray(intrinsics, camera, u + 0.5, v + 0.5);
      for (std::size_t i = 0; i < field.objects.size(); ++i) {
        const std::optional<double> t = internal::hit_object(camera.position, ray, field.objects[i]);
        if (t && *t < nearest.depth_mm(v, u)) nearest.depth_mm(v, u) = *t, nearest.object(v, u) = static_cast<int>(i);
      }
    }
  return nearest;
}

}  // namespace autocolor::learning::test
