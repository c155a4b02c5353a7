#include "core/vision/object_ranging.hpp"

#include <cmath>

namespace autocolor::vision {

double ray_elevation_tan(const world::CameraIntrinsics& intrinsics, const world::CameraPose& camera_in_robot, double u,
                         double v) {
  // The ray's own horizontal norm handles a tilted column.
  const Eigen::Vector3d ray = world::pixel_ray(intrinsics, camera_in_robot, u, v);
  return ray.z() / ray.head<2>().norm();
}

std::optional<EdgeRanging> range_from_edges(const world::CameraIntrinsics& intrinsics,
                                            const world::CameraPose& camera_in_robot, double u,
                                            std::span<const HeightEdge> edges) {
  if (edges.empty()) return std::nullopt;
  auto elevation_tan = [&](const HeightEdge& edge) {
    return ray_elevation_tan(intrinsics, camera_in_robot, u, edge.v);
  };
  const double camera_height = camera_in_robot.position.z();
  EdgeRanging result;
  result.camera_xy = camera_in_robot.position.head<2>();
  std::size_t low = 0, high = 0;
  for (std::size_t i = 1; i < edges.size(); ++i) {
    if (edges[i].height_mm < edges[low].height_mm) low = i;
    if (edges[i].height_mm > edges[high].height_mm) high = i;
  }
  const double tan_high = elevation_tan(edges[high]);
  if (low != high && edges[high].height_mm > edges[low].height_mm) {
    const double tan_low = elevation_tan(edges[low]);
    if (tan_high - tan_low < 1e-6) return std::nullopt;  // the taller part does not appear higher: not this object
    result.distance_mm = (edges[high].height_mm - edges[low].height_mm) / (tan_high - tan_low);
    result.camera_height_mm = edges[high].height_mm - result.distance_mm * tan_high;
  } else {
    const double rise = edges[high].height_mm - camera_height;
    if (std::abs(tan_high) < 1e-3 || rise / tan_high <= 0) return std::nullopt;
    result.distance_mm = rise / tan_high;
    result.camera_height_mm = camera_height;
  }
  if (!(result.distance_mm > 0)) return std::nullopt;
  const double v_mid = 0.5 * (edges[low].v + edges[high].v);
  const Eigen::Vector3d centre_ray = world::pixel_ray(intrinsics, camera_in_robot, u, v_mid);
  result.azimuth = std::atan2(centre_ray.y(), centre_ray.x());
  return result;
}

world::RangeBearing body_range_bearing(const EdgeRanging& ranging, double extra_depth_mm) {
  const double reach = ranging.distance_mm + extra_depth_mm;
  const Eigen::Vector2d point =
      ranging.camera_xy + reach * Eigen::Vector2d(std::cos(ranging.azimuth), std::sin(ranging.azimuth));
  return world::range_bearing({}, point);
}

double range_error_per_pixel(const world::CameraIntrinsics& intrinsics, double distance_mm, double height_mm) {
  return distance_mm * distance_mm / (intrinsics.fy() * height_mm);
}

}  // namespace autocolor::vision
