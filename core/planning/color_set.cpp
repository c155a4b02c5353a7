#include "core/planning/color_set.hpp"

namespace autocolor::planning {

std::string ColorSet::to_string() const {
  std::string text = "{";
  for (std::size_t i = 0; i < color::kFieldColorCount; ++i) {
    const auto color = static_cast<FieldColor>(i);
    if (!contains(color)) continue;
    if (text.size() > 1) text += ", ";
    text += color::name_of(color);
  }
  return text + "}";
}

}  // namespace autocolor::planning
