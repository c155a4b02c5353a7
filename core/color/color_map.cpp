#include "core/color/color_map.hpp"

#include <cstring>
#include <stdexcept>

#ifdef __BMI2__
#include <immintrin.h>
#endif

#include "core/color/internal/table_builder.hpp"

namespace autocolor::color {

std::string ColorMapOptions::validation_error() const {
  if (bits_per_channel < kMinBitsPerChannel || bits_per_channel > kMaxBitsPerChannel)
    return "bits_per_channel must be in 5..8, got " + std::to_string(bits_per_channel);
  if (!(likely_mass > 0.0 && likely_mass < 1.0))
    return "likely_mass must be in (0, 1), got " + std::to_string(likely_mass);
  if (threads < 1) return "threads must be >= 1, got " + std::to_string(threads);
  return {};
}

double cell_center_level(int cell, int bits_per_channel) {
  const int width = 1 << (8 - bits_per_channel);
  return cell * width + (width - 1) / 2.0;
}

namespace {

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument("color map: " + what); }

void check_labels_and_models(const std::vector<std::string>& names, const std::vector<LabelledModel>& models) {
  if (names.size() > kMaxLabelCount)
    reject("at most " + std::to_string(kMaxLabelCount) + " labels, got " + std::to_string(names.size()));
  std::vector<bool> has_model(names.size(), false);
  for (const LabelledModel& m : models) {
    if (m.label >= names.size())
      reject("model label " + std::to_string(m.label) + " beyond the " + std::to_string(names.size()) +
             " label names");
    if (has_model[m.label]) reject("label '" + names[m.label] + "' has two models");
    has_model[m.label] = true;
    const bool valid = std::visit([](const auto& model) { return is_valid(model); }, m.model);
    if (!valid) reject("the model of label '" + names[m.label] + "' has invalid parameters");
  }
}

}  // namespace

ColorMap ColorMap::build(std::vector<std::string> label_names, std::vector<LabelledModel> models,
                         const ColorMapOptions& options) {
  if (const std::string error = options.validation_error(); !error.empty()) reject(error);
  check_labels_and_models(label_names, models);
  ColorMap map;
  map.bits_per_channel_ = options.bits_per_channel;
  map.likely_mass_ = options.likely_mass;
  map.table_ = internal::build_table(models, options.bits_per_channel, options.likely_mass, options.threads);
  map.label_names_ = std::move(label_names);
  map.models_ = std::move(models);
  return map;
}

ColorMap::ColorMap(int bits_per_channel, double likely_mass, std::vector<std::string> label_names,
                   std::vector<LabelledModel> models, std::vector<Label> table)
    : bits_per_channel_(bits_per_channel),
      likely_mass_(likely_mass),
      label_names_(std::move(label_names)),
      models_(std::move(models)),
      table_(std::move(table)) {
  const ColorMapOptions options{bits_per_channel, likely_mass, 1};
  if (const std::string error = options.validation_error(); !error.empty()) reject(error);
  check_labels_and_models(label_names_, models_);
  const std::size_t cells = std::size_t{1} << (3 * bits_per_channel);
  if (table_.size() != cells)
    reject("table has " + std::to_string(table_.size()) + " cells, " + std::to_string(bits_per_channel) +
           " bits per channel need " + std::to_string(cells));
  for (Label l : table_)
    if (l != kUnknownLabel && l >= label_names_.size())
      reject("table cell holds label " + std::to_string(l) + " beyond the " + std::to_string(label_names_.size()) +
             " label names");
}

namespace {

// Labels `count` consecutive YCbCr pixels (3 bytes each).
void apply_run(const std::uint8_t* in, Label* out, std::size_t count, const Label* table, int bits) {
  const int s = 8 - bits;
  std::size_t i = 0;
#ifdef __BMI2__
  // A 4-byte load at a pixel, byte-swapped, holds Y, Cb, Cr in its top three bytes; pext gathers each
  // channel's top `bits` bits straight into the table index. The run's last pixel is done below so the
  // load never reads past the run.
  const std::uint32_t top = (0xFFu << s) & 0xFFu;
  const std::uint32_t mask = top << 24 | top << 16 | top << 8;
  for (; i + 1 < count; ++i) {
    std::uint32_t word;
    std::memcpy(&word, in + 3 * i, sizeof word);
    out[i] = table[_pext_u32(__builtin_bswap32(word), mask)];
  }
#endif
  for (; i < count; ++i) {
    const std::uint8_t* p = in + 3 * i;
    out[i] = table[(p[0] >> s) << (2 * bits) | (p[1] >> s) << bits | (p[2] >> s)];
  }
}

}  // namespace

void ColorMap::apply(const YccImage& frame, LabelImage& out) const {
  if (out.size() != frame.size())
    throw std::invalid_argument("color map apply: label image is " + std::to_string(out.cols) + "x" +
                                std::to_string(out.rows) + ", the frame " + std::to_string(frame.cols) + "x" +
                                std::to_string(frame.rows));
  if (frame.isContinuous() && out.isContinuous()) {
    apply_run(frame.ptr<std::uint8_t>(0), out.ptr<Label>(0), frame.total(), table_.data(), bits_per_channel_);
    return;
  }
  for (int row = 0; row < frame.rows; ++row)
    apply_run(frame.ptr<std::uint8_t>(row), out.ptr<Label>(row), static_cast<std::size_t>(frame.cols),
              table_.data(), bits_per_channel_);
}

LabelImage ColorMap::apply(const YccImage& frame) const {
  LabelImage out(frame.size());
  apply(frame, out);
  return out;
}

}  // namespace autocolor::color
