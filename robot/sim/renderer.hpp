#pragma once
// What every pixel of the camera sees, before light and sensor: the surface's material, its shading and the
// object it belongs to. Ground truth (labels, object ids) comes from the same pass.

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"
#include "robot/sim/scene.hpp"

namespace autocolor::sim {

struct SurfaceImage {
  cv::Mat1b material;   // index into Scene::materials()
  cv::Mat1f shade;      // light on the surface relative to a horizontal surface in the open
  cv::Mat1b object_id;  // kBackgroundId, kCarpetId, kLineId or kFirstObjectId + index

  // The ground-truth label of each pixel (FieldColor value, or kUnknownLabel for background and clutter).
  void labels(const std::vector<Material>& materials, color::LabelImage& out) const;
};

// Keeps a reference to the scene, which must outlive it. Not thread-safe (owns a depth buffer).
class SceneRenderer {
 public:
  SceneRenderer(const Scene& scene, const world::CameraIntrinsics& intrinsics);

  // Background per pixel from the ground index, then each solid only over the pixels its projected bounding
  // box covers. Allocates nothing once `out` has the image's size.
  void render(const world::CameraPose& camera, SurfaceImage& out);
  // Every pixel against every solid, paint from world::FieldStructure::on_line: the oracle and the baseline.
  void render_brute_force(const world::CameraPose& camera, SurfaceImage& out) const;

  const world::CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  // The ray through pixel (col, row) is origin + t (forward + a[col] right + b[row] down), in field coordinates.
  struct PixelRays {
    Eigen::Vector3f origin, forward, right, down;
    std::vector<float> a, b;  // fixed by the intrinsics
    Ray at(int col, int row) const {
      return {origin, forward + a[static_cast<std::size_t>(col)] * right + b[static_cast<std::size_t>(row)] * down};
    }
  };
  PixelRays rays_for(const world::CameraPose& camera) const;
  // The screen rectangle a solid with these bounding corners can cover, or nothing when it is off screen.
  std::optional<cv::Rect> screen_bounds(const BoxCorners& corners, const world::CameraPose& camera,
                                        const PixelRays& rays) const;
  template <typename Solid>
  void draw(const Solid& solid, const world::CameraPose& camera, const PixelRays& rays, SurfaceImage& out);

  const Scene& scene_;
  world::CameraIntrinsics intrinsics_;
  PixelRays rays_;
  cv::Mat1f depth_;
  std::vector<float> direction_x_, direction_y_, direction_z_;  // one row's ray directions
  std::vector<std::int32_t> ground_cell_;                       // and the ground cells they meet
};

}  // namespace autocolor::sim
