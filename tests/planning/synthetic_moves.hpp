#pragma once
// Synthetic training moves for the MEM: an error that grows linearly with the distance walked and with the
// number of localization colors not known, plus multiplicative measurement noise.

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/planning/motion_error_model.hpp"

namespace autocolor::planning::test {

// The noise-free error of a move: linear in distance and turn, scaled by 1 + 0.25 per unknown color.
inline PoseError synthetic_error(const world::Pose2D& delta, ColorSet known) {
  int unknown = 0;
  for (FieldColor color : kLocalizationColors) unknown += known.contains(color) ? 0 : 1;
  const double distance = std::hypot(delta.x, delta.y), scale = 1 + 0.25 * unknown;
  return {(30 + 0.06 * distance) * scale, (20 + 0.04 * distance) * scale,
          (0.02 + 0.05 * std::abs(delta.theta) + 0.00002 * distance) * scale};
}

inline std::vector<MoveSample> synthetic_moves(std::size_t count, double relative_noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> position(-3000, 3000), heading(-std::numbers::pi, std::numbers::pi);
  std::bernoulli_distribution known_bit(0.5);
  std::normal_distribution<double> noise(0, relative_noise);
  std::vector<MoveSample> moves;
  for (std::size_t i = 0; i < count; ++i) {
    MoveSample move;
    move.delta = {position(rng), position(rng), heading(rng)};
    for (FieldColor color : kLocalizationColors)
      if (known_bit(rng)) move.known = move.known.with(color);
    const PoseError truth = synthetic_error(move.delta, move.known);
    move.error = {truth.x_mm * std::max(0.0, 1 + noise(rng)), truth.y_mm * std::max(0.0, 1 + noise(rng)),
                  truth.theta_rad * std::max(0.0, 1 + noise(rng))};
    moves.push_back(move);
  }
  return moves;
}

}  // namespace autocolor::planning::test
