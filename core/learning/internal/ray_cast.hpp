#pragma once
// Ray intersections with the structure's solids. Rays start at `origin` with unit direction `ray`; each
// function returns the distance to the first hit in front of the origin.

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/world/field.hpp"

namespace autocolor::learning::internal {

// A vertical cylinder standing on the carpet: its side and its top cap.
std::optional<double> hit_cylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                   const Eigen::Vector2d& centre, double radius, double top);

std::optional<double> hit_sphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                 const Eigen::Vector3d& centre, double radius);

// A box on the carpet: `width_mm` across the facing direction, `depth_mm` along it, `height_mm` tall.
std::optional<double> hit_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                              const world::FieldObject& box);

// The first hit of the ray with one object of any kind.
std::optional<double> hit_object(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                 const world::FieldObject& object);

// The corners of a box that holds the object's solid (its own for goals and robots, the axis-aligned one around
// a cylinder or sphere): its image lies within theirs.
std::array<Eigen::Vector3d, 8> bounding_corners(const world::FieldObject& object);

}  // namespace autocolor::learning::internal
