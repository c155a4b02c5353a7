#pragma once
// The simulated world as geometry the renderer can trace: the carpet with its lines, the room's floor and walls,
// and a few solids (beacon cylinders, goal/robot/clutter boxes, the ball's sphere), each with a material and an id.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/world/field.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/materials.hpp"

namespace autocolor::sim {

// Values of the ground-truth object-id image: field object i has id kFirstObjectId + i, clutter box j has
// kFirstObjectId + (number of field objects) + j.
inline constexpr std::uint8_t kBackgroundId = 0, kCarpetId = 1, kLineId = 2, kFirstObjectId = 3;

// What a ray meets first.
struct SurfaceHit {
  float t = 0;          // ray parameter (the ray's direction need not be unit length)
  float shade = 1;      // light on the surface relative to a horizontal surface in the open
  std::uint8_t material = kWallMaterial;
  std::uint8_t id = kBackgroundId;
};

struct Ray {
  Eigen::Vector3f origin, direction;
};

// An upright cylinder standing on the carpet: a beacon. Its height is split into colored bands; below and
// between them it is white (the pole).
struct CylinderSolid {
  Eigen::Vector2f centre;
  float radius = 0, top = 0;
  std::vector<std::pair<float, std::uint8_t>> bands;  // (upper edge, material) bottom to top, covering 0..top
  std::uint8_t id = 0;
};

// An upright box rotated about its vertical axis: goals, robots, clutter. Local x points along `facing`.
struct BoxSolid {
  Eigen::Vector2f centre;
  float cos_facing = 1, sin_facing = 0;
  Eigen::Vector3f half_extent;  // along local x (depth), local y (width), and z (half the height)
  std::uint8_t material = 0, id = 0;
};

struct SphereSolid {
  Eigen::Vector3f centre;
  float radius = 0;
  std::uint8_t material = 0, id = 0;
};

// A soft dark patch on the ground beside an object: 1 - strength * exp(-d^2 / (2 sigma^2)).
struct GroundShadow {
  Eigen::Vector2f centre;
  float sigma = 0, strength = 0;
};

inline constexpr std::int32_t kNoCell = -1;

// The paint on the ground: which line primitives and shadows can touch each cell of a coarse grid, so a ground
// point tests only those (the exact tests match world::FieldStructure::on_line).
class GroundIndex {
 public:
  GroundIndex(const world::FieldStructure& field, const std::vector<GroundShadow>& shadows, const scenario::Room& room);

  bool on_line(float x, float y) const;
  float shadow_factor(float x, float y) const;

  // The renderer's hot path: the cell holding a point (kNoCell outside the grid), then both answers from that
  // cell. The grid's geometry is a value so that a loop over a row, holding a copy, vectorises.
  struct Grid {
    float origin_x, origin_y, inverse_cell;
    std::int32_t columns, rows;
    std::int32_t cell_index(float x, float y) const {
      const std::int32_t column = floor_to_int((x - origin_x) * inverse_cell);
      const std::int32_t row = floor_to_int((y - origin_y) * inverse_cell);
      const bool inside = (column >= 0) & (row >= 0) & (column < columns) & (row < rows);
      return inside ? row * columns + column : kNoCell;
    }
  };
  const Grid& grid() const { return grid_; }
  // std::floor for values well inside the int range, in operations that vectorise (std::floor does not, since it
  // may raise an inexact-result exception).
  static std::int32_t floor_to_int(float value) {
    const auto truncated = static_cast<std::int32_t>(value);
    return truncated - static_cast<std::int32_t>(value < static_cast<float>(truncated));
  }
  struct Paint {
    bool on_line;
    float shadow_factor;
  };
  Paint paint_in(std::int32_t cell_index, float x, float y) const;

 private:
  struct Segment {
    Eigen::Vector2f from, along;
    float inverse_length_squared;
  };
  struct Circle {
    Eigen::Vector2f centre;
    float radius;
  };
  struct Cell {
    std::uint32_t first_line = 0, line_count = 0, first_shadow = 0, shadow_count = 0;
  };
  const Cell* cell_at(float x, float y) const;
  bool on_line_in(const Cell& cell, float x, float y) const;
  float shadow_factor_in(const Cell& cell, float x, float y) const;

  float half_line_width_;
  Grid grid_;
  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
  std::vector<GroundShadow> shadows_;
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> line_entries_;    // indices: segments first, then circles (segments_.size() + k)
  std::vector<std::uint32_t> shadow_entries_;
};

using BoxCorners = std::array<Eigen::Vector3f, 8>;

class Scene {
 public:
  explicit Scene(const scenario::Scenario& scenario);

  const std::vector<Material>& materials() const { return materials_; }
  const std::vector<CylinderSolid>& cylinders() const { return cylinders_; }
  const std::vector<BoxSolid>& boxes() const { return boxes_; }
  const std::vector<SphereSolid>& spheres() const { return spheres_; }
  const world::FieldStructure& field() const { return field_; }

  // The floor, carpet or wall each of `count` rays from one origin with directions (dx[i], dy[i], dz[i]) meets
  // when no solid is in the way (the background of a row of pixels), written field by field into the arrays.
  struct BackgroundRow {
    float* t;
    float* shade;
    std::uint8_t* material;
    std::uint8_t* id;
    std::int32_t* cell;  // scratch: the ground cell each ray meets (kWallHit when it meets a wall)
  };
  void trace_background_row(const Eigen::Vector3f& origin, const float* dx, const float* dy, const float* dz, int count,
                            const BackgroundRow& out) const;
  // Same, but paint found by the exact (slow) world::FieldStructure::on_line: the oracle for the index.
  SurfaceHit trace_background_exact(const Ray& ray) const;

  // Whether the solid is met closer than hit.t; if so, hit is replaced.
  bool intersect(const CylinderSolid& solid, const Ray& ray, SurfaceHit& hit) const;
  bool intersect(const BoxSolid& solid, const Ray& ray, SurfaceHit& hit) const;
  bool intersect(const SphereSolid& solid, const Ray& ray, SurfaceHit& hit) const;

  // Corners of each solid's bounding box, for screen-space culling: 8 points per solid.
  BoxCorners bounding_corners(const CylinderSolid& solid) const;
  BoxCorners bounding_corners(const BoxSolid& solid) const;
  BoxCorners bounding_corners(const SphereSolid& solid) const;

 private:
  float shade(const Eigen::Vector3f& unit_normal) const;
  template <typename PaintAt>
  void trace_background_row_with(const Eigen::Vector3f& origin, const float* dx, const float* dy, const float* dz,
                                 int count, const BackgroundRow& out, PaintAt paint_at) const;

  world::FieldStructure field_;
  scenario::Room room_;
  Eigen::Vector3f light_direction_;  // unit, towards the light
  float ambient_share_, direct_scale_;
  std::vector<Material> materials_;
  std::vector<CylinderSolid> cylinders_;
  std::vector<BoxSolid> boxes_;
  std::vector<SphereSolid> spheres_;
  std::vector<GroundShadow> shadows_;
  GroundIndex ground_;
};

}  // namespace autocolor::sim
