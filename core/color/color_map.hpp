#pragma once
// The color map (paper eq. 1): a lookup table over quantised YCbCr giving each cell a label or kUnknownLabel,
// built from per-color models (eq. 2) with equal priors, and applied to whole frames (the per-frame hot path).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/color/color_model.hpp"
#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"

namespace autocolor::color {

// A color's model and the label (index into the map's label names) it stands for.
struct LabelledModel {
  Label label = 0;
  ColorModel model;
};

struct ColorMapOptions {
  int bits_per_channel = 7;   // 5..8: the table has 2^(3 bits) cells, 128^3 (2 MiB) at 7 bits
  double likely_mass = 0.995;  // a cell outside every model's highest-density region of this mass is unknown
  int threads = 1;            // threads that build the table (>= 1)

  // Empty when valid, else what is wrong.
  std::string validation_error() const;
};

inline constexpr int kMinBitsPerChannel = 5;
inline constexpr int kMaxBitsPerChannel = 8;
inline constexpr std::size_t kMaxLabelCount = kUnknownLabel;  // labels 0..254; 255 means unknown

// The level (0..255) a cell along one channel stands for: the middle of the levels it covers.
double cell_center_level(int cell, int bits_per_channel);

// Copyable value; immutable once built. The table index of a pixel is
// (y >> s) << 2b | (cb >> s) << b | (cr >> s), with b bits per channel and s = 8 - b.
class ColorMap {
 public:
  // Each cell gets the label of the model with the highest density at the cell's center (equal priors), or
  // kUnknownLabel when the center lies outside every model's likely region (likely_log_density_threshold).
  // Throws std::invalid_argument for invalid options, labels beyond the names, or a label with two models.
  static ColorMap build(std::vector<std::string> label_names, std::vector<LabelledModel> models,
                        const ColorMapOptions& options);

  // Assembles a map from stored parts (e.g. a file); throws std::invalid_argument naming what disagrees.
  ColorMap(int bits_per_channel, double likely_mass, std::vector<std::string> label_names,
           std::vector<LabelledModel> models, std::vector<Label> table);

  int bits_per_channel() const { return bits_per_channel_; }
  double likely_mass() const { return likely_mass_; }
  const std::vector<std::string>& label_names() const { return label_names_; }
  const std::vector<LabelledModel>& models() const { return models_; }
  std::span<const Label> table() const { return table_; }

  std::size_t cell_index(const cv::Vec3b& pixel) const {
    const int s = 8 - bits_per_channel_, b = bits_per_channel_;
    return static_cast<std::size_t>((pixel[0] >> s) << (2 * b) | (pixel[1] >> s) << b | (pixel[2] >> s));
  }
  Label lookup(const cv::Vec3b& pixel) const { return table_[cell_index(pixel)]; }

  // Labels every pixel of `frame` into `out`, which must already have the frame's size (throws
  // std::invalid_argument otherwise); allocates nothing.
  void apply(const YccImage& frame, LabelImage& out) const;
  LabelImage apply(const YccImage& frame) const;

 private:
  ColorMap() = default;

  int bits_per_channel_ = 7;
  double likely_mass_ = 0.995;
  std::vector<std::string> label_names_;
  std::vector<LabelledModel> models_;
  std::vector<Label> table_;
};

}  // namespace autocolor::color
