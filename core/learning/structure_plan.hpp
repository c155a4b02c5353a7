#pragma once
// The plan a robot without planner models follows, derived from the field's structure alone: yellow from 1.1 m in
// front of its goal towards the field's centre, then pink from the beacon whose other band is yellow (the
// structure anchors it by the yellow already known), then blue from the pink-blue beacon (the order of the
// heuristic sequences of the paper's [7]).

#include <vector>

#include "core/learning/learning_session.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

// Throws std::invalid_argument naming the object when the field lacks one of those three.
std::vector<LearningStep> structure_plan(const world::FieldStructure& field);

}  // namespace autocolor::learning
