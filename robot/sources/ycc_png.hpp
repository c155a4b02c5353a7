#pragma once
// YCbCr frames in PNG files. The convention is that of the real ERS-7 frames the project compares with: the PNG's
// first (red) channel holds Y, the second (green) Cb, the third (blue) Cr.

#include <filesystem>

#include "core/color/ycbcr.hpp"

namespace autocolor::sources {

// Throws std::runtime_error naming the file when it cannot be read or is not an 8-bit, 3-channel image.
color::YccImage read_ycc_png(const std::filesystem::path& path);
// Throws std::runtime_error naming the file when it cannot be written.
void write_ycc_png(const std::filesystem::path& path, const color::YccImage& frame);

}  // namespace autocolor::sources
