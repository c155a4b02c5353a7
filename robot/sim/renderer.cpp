#include "robot/sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autocolor::sim {

void SurfaceImage::labels(const std::vector<Material>& materials, color::LabelImage& out) const {
  out.create(material.size());
  for (int row = 0; row < material.rows; ++row) {
    const std::uint8_t* in = material.ptr<std::uint8_t>(row);
    std::uint8_t* label = out.ptr<std::uint8_t>(row);
    for (int col = 0; col < material.cols; ++col) label[col] = materials[in[col]].label;
  }
}

SceneRenderer::SceneRenderer(const Scene& scene, const world::CameraIntrinsics& intrinsics)
    : scene_(scene), intrinsics_(intrinsics), rays_(rays_for({})), depth_(intrinsics.height, intrinsics.width) {}

SceneRenderer::PixelRays SceneRenderer::rays_for(const world::CameraPose& camera) const {
  PixelRays rays;
  const Eigen::Matrix3f r = camera.field_from_camera.cast<float>();
  rays.origin = camera.position.cast<float>();
  rays.right = r.col(0);
  rays.down = r.col(1);
  rays.forward = r.col(2);
  rays.a.resize(static_cast<std::size_t>(intrinsics_.width));
  rays.b.resize(static_cast<std::size_t>(intrinsics_.height));
  for (int col = 0; col < intrinsics_.width; ++col)
    rays.a[static_cast<std::size_t>(col)] = static_cast<float>((col + 0.5 - intrinsics_.cx()) / intrinsics_.fx());
  for (int row = 0; row < intrinsics_.height; ++row)
    rays.b[static_cast<std::size_t>(row)] = static_cast<float>((row + 0.5 - intrinsics_.cy()) / intrinsics_.fy());
  return rays;
}

namespace {
constexpr float kInfinity = std::numeric_limits<float>::infinity();

void write(const SurfaceHit& hit, int row, int col, SurfaceImage& out) {
  out.material(row, col) = hit.material;
  out.shade(row, col) = hit.shade;
  out.object_id(row, col) = hit.id;
}
void create(const world::CameraIntrinsics& intrinsics, SurfaceImage& out) {
  out.material.create(intrinsics.height, intrinsics.width);
  out.shade.create(intrinsics.height, intrinsics.width);
  out.object_id.create(intrinsics.height, intrinsics.width);
}
}  // namespace

std::optional<cv::Rect> SceneRenderer::screen_bounds(const BoxCorners& corners, const world::CameraPose& camera,
                                                     const PixelRays& rays) const {
  // Rays reach depth t along the optical axis at parameter t; a hit needs t > 0, so the part of the bounding box in
  // front of this plane holds every pixel the solid can cover. That part is a convex polytope whose vertices are
  // the corners in front and the points where the box's edges cross the plane; its image is their convex hull.
  constexpr float kNearMm = 1e-3f;
  const Eigen::Matrix3f camera_from_field = camera.field_from_camera.transpose().cast<float>();
  std::array<Eigen::Vector3f, 8> c;
  for (std::size_t i = 0; i < 8; ++i) c[i] = camera_from_field * (corners[i] - rays.origin);
  float min_u = kInfinity, max_u = -kInfinity, min_v = kInfinity, max_v = -kInfinity;
  const auto include = [&](const Eigen::Vector3f& p) {
    const float u = static_cast<float>(intrinsics_.cx() + intrinsics_.fx() * p.x() / p.z());
    const float v = static_cast<float>(intrinsics_.cy() + intrinsics_.fy() * p.y() / p.z());
    min_u = std::min(min_u, u), max_u = std::max(max_u, u), min_v = std::min(min_v, v), max_v = std::max(max_v, v);
  };
  for (std::size_t i = 0; i < 8; ++i) {
    if (c[i].z() >= kNearMm) include(c[i]);
    // The box's edges join corners whose indices differ in one bit (see Scene::bounding_corners).
    for (std::size_t bit : {1u, 2u, 4u}) {
      const std::size_t j = i ^ bit;
      if (j < i || (c[i].z() >= kNearMm) == (c[j].z() >= kNearMm)) continue;
      include(c[i] + (kNearMm - c[i].z()) / (c[j].z() - c[i].z()) * (c[j] - c[i]));
    }
  }
  const auto width = static_cast<float>(intrinsics_.width), height = static_cast<float>(intrinsics_.height);
  if (!(min_u <= max_u) || max_u < 0 || max_v < 0 || min_u > width || min_v > height) return std::nullopt;
  // One pixel of margin for rounding; clamped in float first so the casts stay in range.
  const int left = static_cast<int>(std::floor(std::max(min_u, -1.0f))) - 1;
  const int top = static_cast<int>(std::floor(std::max(min_v, -1.0f))) - 1;
  const int right = static_cast<int>(std::ceil(std::min(max_u, width + 1))) + 1;
  const int bottom = static_cast<int>(std::ceil(std::min(max_v, height + 1))) + 1;
  return cv::Rect(cv::Point(std::max(0, left), std::max(0, top)),
                  cv::Point(std::min(intrinsics_.width, right), std::min(intrinsics_.height, bottom)));
}

template <typename Solid>
void SceneRenderer::draw(const Solid& solid, const world::CameraPose& camera, const PixelRays& rays, SurfaceImage& out) {
  const std::optional<cv::Rect> bounds = screen_bounds(scene_.bounding_corners(solid), camera, rays);
  if (!bounds) return;
  const int left = bounds->x, top = bounds->y, right = bounds->x + bounds->width, bottom = bounds->y + bounds->height;
  for (int row = top; row < bottom; ++row) {
    float* depth = depth_.ptr<float>(row);
    for (int col = left; col < right; ++col) {
      SurfaceHit hit;
      hit.t = depth[col];
      if (scene_.intersect(solid, rays.at(col, row), hit)) {
        depth[col] = hit.t;
        write(hit, row, col, out);
      }
    }
  }
}

void SceneRenderer::render(const world::CameraPose& camera, SurfaceImage& out) {
  create(intrinsics_, out);
  const Eigen::Matrix3f r = camera.field_from_camera.cast<float>();
  PixelRays& rays = rays_;
  rays.origin = camera.position.cast<float>();
  rays.right = r.col(0);
  rays.down = r.col(1);
  rays.forward = r.col(2);
  const auto width = static_cast<std::size_t>(intrinsics_.width);
  direction_x_.resize(width), direction_y_.resize(width), direction_z_.resize(width), ground_cell_.resize(width);
  for (int row = 0; row < intrinsics_.height; ++row) {
    for (std::size_t col = 0; col < width; ++col) {
      const Eigen::Vector3f direction = rays.at(static_cast<int>(col), row).direction;
      direction_x_[col] = direction.x(), direction_y_[col] = direction.y(), direction_z_[col] = direction.z();
    }
    scene_.trace_background_row(rays.origin, direction_x_.data(), direction_y_.data(), direction_z_.data(),
                                intrinsics_.width,
                                {depth_.ptr<float>(row), out.shade.ptr<float>(row), out.material.ptr<std::uint8_t>(row),
                                 out.object_id.ptr<std::uint8_t>(row), ground_cell_.data()});
  }
  for (const CylinderSolid& solid : scene_.cylinders()) draw(solid, camera, rays, out);
  for (const BoxSolid& solid : scene_.boxes()) draw(solid, camera, rays, out);
  for (const SphereSolid& solid : scene_.spheres()) draw(solid, camera, rays, out);
}

void SceneRenderer::render_brute_force(const world::CameraPose& camera, SurfaceImage& out) const {
  create(intrinsics_, out);
  const PixelRays rays = rays_for(camera);
  for (int row = 0; row < intrinsics_.height; ++row) {
    for (int col = 0; col < intrinsics_.width; ++col) {
      const Ray ray = rays.at(col, row);
      SurfaceHit hit = scene_.trace_background_exact(ray);
      for (const CylinderSolid& solid : scene_.cylinders()) scene_.intersect(solid, ray, hit);
      for (const BoxSolid& solid : scene_.boxes()) scene_.intersect(solid, ray, hit);
      for (const SphereSolid& solid : scene_.spheres()) scene_.intersect(solid, ray, hit);
      write(hit, row, col, out);
    }
  }
}

}  // namespace autocolor::sim
