#include "robot/sim/renderer.hpp"

#include <algorithm>
#include <cmath>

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

template <typename Solid>
void SceneRenderer::draw(const Solid& solid, const world::CameraPose& camera, const PixelRays& rays, SurfaceImage& out) {
  // The pixels the solid's bounding box covers; none when it lies wholly behind the camera, all of them when it
  // straddles the camera's plane.
  int left = 0, top = 0, right = intrinsics_.width, bottom = intrinsics_.height;
  const Eigen::Matrix3f camera_from_field = camera.field_from_camera.transpose().cast<float>();
  float min_u = 1e30f, max_u = -1e30f, min_v = 1e30f, max_v = -1e30f;
  int behind = 0;
  for (const Eigen::Vector3f& corner : scene_.bounding_corners(solid)) {
    const Eigen::Vector3f c = camera_from_field * (corner - rays.origin);
    if (c.z() <= 1.0f) {
      ++behind;
      continue;
    }
    const float u = static_cast<float>(intrinsics_.cx() + intrinsics_.fx() * c.x() / c.z());
    const float v = static_cast<float>(intrinsics_.cy() + intrinsics_.fy() * c.y() / c.z());
    min_u = std::min(min_u, u), max_u = std::max(max_u, u), min_v = std::min(min_v, v), max_v = std::max(max_v, v);
  }
  if (behind == 8) return;
  if (behind == 0) {
    if (max_u < 0 || max_v < 0 || min_u > static_cast<float>(intrinsics_.width) || min_v > static_cast<float>(intrinsics_.height))
      return;
    left = std::max(0, static_cast<int>(std::floor(min_u)) - 1);
    top = std::max(0, static_cast<int>(std::floor(min_v)) - 1);
    right = std::min(intrinsics_.width, static_cast<int>(std::ceil(max_u)) + 1);
    bottom = std::min(intrinsics_.height, static_cast<int>(std::ceil(max_v)) + 1);
  }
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
  for (int row = 0; row < intrinsics_.height; ++row) {
    float* depth = depth_.ptr<float>(row);
    std::uint8_t* material = out.material.ptr<std::uint8_t>(row);
    std::uint8_t* id = out.object_id.ptr<std::uint8_t>(row);
    float* shade = out.shade.ptr<float>(row);
    for (int col = 0; col < intrinsics_.width; ++col) {
      const SurfaceHit hit = scene_.trace_background(rays.at(col, row));
      depth[col] = hit.t;
      material[col] = hit.material;
      id[col] = hit.id;
      shade[col] = hit.shade;
    }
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
