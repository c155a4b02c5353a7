#pragma once
// The models the search tests plan with: a MEM trained on 2000 synthetic moves, and the default field's FM from
// the geometry alone (no training counts). Each is built once per test program.

#include "core/planning/feasibility_model.hpp"
#include "core/planning/motion_error_model.hpp"
#include "tests/planning/default_field.hpp"
#include "tests/planning/synthetic_moves.hpp"

namespace autocolor::planning::test {

inline const MotionErrorModel& synthetic_mem() {
  static const MotionErrorModel model = MotionErrorModel::train(synthetic_moves(2000, 0.1, 11));
  return model;
}

inline const FeasibilityModel& default_geometric_fm() {
  static const FeasibilityModel model = FeasibilityModel::build(default_field(), PoseGrid::over_play_area());
  return model;
}

}  // namespace autocolor::planning::test
