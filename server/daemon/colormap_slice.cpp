#include "server/daemon/colormap_slice.hpp"

#include <cassert>

#include "server/daemon/image_encoding.hpp"

namespace autocolor::daemon {

std::optional<SliceAxis> parse_slice_axis(std::string_view text) {
  if (text == "y") return SliceAxis::Y;
  if (text == "cb") return SliceAxis::Cb;
  if (text == "cr") return SliceAxis::Cr;
  return std::nullopt;
}

color::LabelImage colormap_slice(const color::ColorMap& map, SliceAxis axis, int index) {
  const int bits = map.bits_per_channel(), cells = 1 << bits;
  assert(index >= 0 && index < cells);
  const auto table = map.table();
  color::LabelImage plane(cells, cells);
  for (int row = 0; row < cells; ++row) {
    for (int col = 0; col < cells; ++col) {
      int y = index, cb = col, cr = row;
      if (axis == SliceAxis::Cb) y = col, cb = index, cr = row;
      if (axis == SliceAxis::Cr) y = col, cb = row, cr = index;
      plane(row, col) = table[static_cast<std::size_t>(y) << (2 * bits) | static_cast<std::size_t>(cb) << bits |
                              static_cast<std::size_t>(cr)];
    }
  }
  return plane;
}

std::string colormap_slice_png(const color::ColorMap& map, SliceAxis axis, int index) {
  return encode_label_png(colormap_slice(map, axis, index), map.label_names());
}

}  // namespace autocolor::daemon
