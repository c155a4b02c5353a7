#pragma once
// PNG (and other OpenCV-readable) images as YCbCr frames and label images.
// A YCbCr PNG stores Y, Cb, Cr in its first, second and third channel (the slots PNG calls R, G, B), as the
// ERS-7 frames in data/ do; an RGB PNG is an ordinary color image, converted to YCbCr on reading.

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "core/color/ycbcr.hpp"

namespace autocolor::io {

enum class Colorspace { YCbCr, Rgb };

// "YCbCr" or "RGB"; throws std::invalid_argument for anything else.
Colorspace parse_colorspace(std::string_view name);
std::string_view colorspace_name(Colorspace colorspace);

// A 3-channel 8-bit image as a YCbCr frame; throws InputError naming the file (missing, unreadable, wrong type).
color::YccImage read_ycc_image(const std::filesystem::path& path, Colorspace colorspace);
// A 1-channel 8-bit image; throws InputError naming the file.
color::LabelImage read_label_image(const std::filesystem::path& path);

// Encoded PNG bytes of a 3-channel BGR picture, a YCbCr frame (in the convention above) or a label image.
std::vector<std::uint8_t> encode_png(const cv::Mat& image);
std::vector<std::uint8_t> encode_ycc_png(const color::YccImage& frame, Colorspace colorspace);

}  // namespace autocolor::io
