#include "core/learning/internal/known_colors.hpp"

namespace autocolor::learning::internal {

KnownColorLabels known_color_labels(const color::ColorMap* map) {
  KnownColorLabels known;
  if (!map) return known;
  for (const color::LabelledModel& model : map->models()) {
    const auto field_color = color::field_color_from_name(map->label_names().at(model.label));
    if (field_color) known[color::label_of(*field_color)] = model.label;
  }
  return known;
}

}  // namespace autocolor::learning::internal
