#include "core/learning/structure_plan.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace autocolor::learning {

namespace {
constexpr double kDistanceMm = 1100;  // from each object, towards the field's centre
}  // namespace

std::vector<LearningStep> structure_plan(const world::FieldStructure& field) {
  const auto in_front = [&field](const char* id, FieldColor color) {
    const world::FieldObject* object = field.find(id);
    if (!object) throw std::invalid_argument(std::string("structure plan: the field has no object '") + id + "'");
    const Eigen::Vector2d towards_centre = -object->position.normalized();
    const Eigen::Vector2d at = object->position + kDistanceMm * towards_centre;
    return LearningStep{{at.x(), at.y(), std::atan2(-towards_centre.y(), -towards_centre.x())}, color};
  };
  return {in_front("goal-yellow", FieldColor::Yellow), in_front("beacon-pink-yellow", FieldColor::Pink),
          in_front("beacon-pink-blue", FieldColor::Blue)};
}

}  // namespace autocolor::learning
