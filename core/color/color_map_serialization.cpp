#include "core/color/color_map_serialization.hpp"

#include <array>
#include <bit>
#include <cassert>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include <zstd.h>

namespace autocolor::color {
namespace {

static_assert(std::endian::native == std::endian::little, "the format is little-endian; add byte swaps here");

constexpr std::array<char, 5> kMagic = {'A', 'C', 'M', 'A', 'P'};
constexpr std::size_t kHeaderSize = 5 + 4 + 1 + 8 + 8;  // magic, version, bits, body size, compressed size
constexpr int kCompressionLevel = 9;
enum class ModelKind : std::uint8_t { Gaussian = 0, Histogram = 1 };

[[noreturn]] void fail(const std::string& what) { throw ColorMapFormatError("color map file: " + what); }

class Writer {
 public:
  template <typename T>
  void put(T value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes.insert(bytes.end(), p, p + size);
  }
  std::vector<std::uint8_t> bytes;
};

// Reads fields in order; running out of bytes names the field that was cut off.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size, std::string_view where) : data_(data), size_(size), where_(where) {}
  template <typename T>
  T get(std::string_view field) {
    T value;
    std::memcpy(&value, take(sizeof(T), field), sizeof(T));
    return value;
  }
  const std::uint8_t* take(std::size_t count, std::string_view field) {
    if (count > size_ - offset_)
      fail("truncated " + std::string(where_) + ": " + std::string(field) + " needs " + std::to_string(count) +
           " bytes at offset " + std::to_string(offset_) + ", " + std::to_string(size_ - offset_) + " left");
    const std::uint8_t* p = data_ + offset_;
    offset_ += count;
    return p;
  }
  std::size_t remaining() const { return size_ - offset_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
  std::string_view where_;
};

void write_model(Writer& w, const LabelledModel& labelled) {
  w.put<std::uint8_t>(labelled.label);
  if (const auto* g = std::get_if<GaussianModel>(&labelled.model)) {
    w.put(ModelKind::Gaussian);
    w.put(g->sample_count);
    for (int i = 0; i < 3; ++i) w.put(g->mean[i]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) w.put(g->covariance(r, c));
  } else {
    const auto& h = std::get<HistogramModel>(labelled.model);
    w.put(ModelKind::Histogram);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(h.bins_per_channel));
    w.put(h.sample_count);
    w.put_bytes(h.counts.data(), h.counts.size() * sizeof(double));
  }
}

LabelledModel read_model(Reader& r) {
  LabelledModel labelled;
  labelled.label = r.get<std::uint8_t>("model label");
  const auto kind = r.get<std::uint8_t>("model kind");
  if (kind == static_cast<std::uint8_t>(ModelKind::Gaussian)) {
    GaussianModel g;
    g.sample_count = r.get<double>("gaussian sample count");
    for (int i = 0; i < 3; ++i) g.mean[i] = r.get<double>("gaussian mean");
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 3; ++c) g.covariance(row, c) = r.get<double>("gaussian covariance");
    labelled.model = g;
  } else if (kind == static_cast<std::uint8_t>(ModelKind::Histogram)) {
    HistogramModel h;
    const auto bins = r.get<std::uint32_t>("histogram bins");
    if (bins < 1 || bins > 256) fail("histogram bins per channel must be 1..256, got " + std::to_string(bins));
    h.bins_per_channel = static_cast<int>(bins);
    h.sample_count = r.get<double>("histogram sample count");
    h.counts.resize(std::size_t{bins} * bins * bins);
    std::memcpy(h.counts.data(), r.take(h.counts.size() * sizeof(double), "histogram counts"),
                h.counts.size() * sizeof(double));
    labelled.model = std::move(h);
  } else {
    fail("unknown model kind " + std::to_string(kind) + " (0 = gaussian, 1 = histogram)");
  }
  return labelled;
}

}  // namespace

std::vector<std::uint8_t> serialize_color_map(const ColorMap& map) {
  Writer body;
  body.put(map.likely_mass());
  body.put<std::uint32_t>(static_cast<std::uint32_t>(map.label_names().size()));
  for (const std::string& name : map.label_names()) {
    body.put<std::uint32_t>(static_cast<std::uint32_t>(name.size()));
    body.put_bytes(name.data(), name.size());
  }
  body.put<std::uint32_t>(static_cast<std::uint32_t>(map.models().size()));
  for (const LabelledModel& m : map.models()) write_model(body, m);
  body.put_bytes(map.table().data(), map.table().size());

  // The zstd frame carries a checksum of the body, so a damaged file is rejected, not misread.
  std::vector<std::uint8_t> compressed(ZSTD_compressBound(body.bytes.size()));
  const std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_compressionLevel, kCompressionLevel);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_checksumFlag, 1);
  const std::size_t compressed_size = ZSTD_compress2(context.get(), compressed.data(), compressed.size(),
                                                     body.bytes.data(), body.bytes.size());
  assert(!ZSTD_isError(compressed_size));

  Writer out;
  out.put_bytes(kMagic.data(), kMagic.size());
  out.put(kColorMapFormatVersion);
  out.put<std::uint8_t>(static_cast<std::uint8_t>(map.bits_per_channel()));
  out.put<std::uint64_t>(body.bytes.size());
  out.put<std::uint64_t>(compressed_size);
  out.put_bytes(compressed.data(), compressed_size);
  return std::move(out.bytes);
}

ColorMap deserialize_color_map(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < kMagic.size() || std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0)
    fail("bad magic: not an ACMAP color map");
  Reader header(bytes.data(), bytes.size(), "header");
  header.take(kMagic.size(), "magic");
  const auto version = header.get<std::uint32_t>("version");
  if (version != kColorMapFormatVersion)
    fail("unsupported version " + std::to_string(version) + " (this build reads version " +
         std::to_string(kColorMapFormatVersion) + ")");
  const int bits = header.get<std::uint8_t>("bits per channel");
  if (bits < kMinBitsPerChannel || bits > kMaxBitsPerChannel)
    fail("bits per channel must be 5..8, got " + std::to_string(bits));
  const auto body_size = header.get<std::uint64_t>("body size");
  const auto compressed_size = header.get<std::uint64_t>("compressed size");
  static_assert(kHeaderSize == 26);
  if (compressed_size > header.remaining())
    fail("truncated: the compressed body declares " + std::to_string(compressed_size) + " bytes, " +
         std::to_string(header.remaining()) + " present");
  if (compressed_size < header.remaining())
    fail("size mismatch: " + std::to_string(header.remaining() - compressed_size) +
         " trailing bytes after the compressed body");
  // The body holds at least the table; a far larger declared size is corruption, not a reason to allocate.
  const std::size_t table_size = std::size_t{1} << (3 * bits);
  if (body_size < table_size || body_size > table_size + (std::size_t{1} << 30))
    fail("size mismatch: body size " + std::to_string(body_size) + " impossible for a " + std::to_string(bits) +
         "-bit table");
  const std::uint8_t* compressed = header.take(compressed_size, "compressed body");
  std::vector<std::uint8_t> body(body_size);
  const std::size_t got = ZSTD_decompress(body.data(), body.size(), compressed, compressed_size);
  if (ZSTD_isError(got)) fail(std::string("corrupt compressed body: ") + ZSTD_getErrorName(got));
  if (got != body_size)
    fail("size mismatch: the body decompresses to " + std::to_string(got) + " bytes, the header declares " +
         std::to_string(body_size));

  Reader r(body.data(), body.size(), "body");
  const auto likely_mass = r.get<double>("likely mass");
  const auto label_count = r.get<std::uint32_t>("label count");
  if (label_count > kMaxLabelCount) fail("label count " + std::to_string(label_count) + " above 255");
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < label_count; ++i) {
    const auto length = r.get<std::uint32_t>("label name length");
    const std::uint8_t* text = r.take(length, "label name");
    names.emplace_back(reinterpret_cast<const char*>(text), length);
  }
  const auto model_count = r.get<std::uint32_t>("model count");
  if (model_count > label_count) fail("model count " + std::to_string(model_count) + " above the label count");
  std::vector<LabelledModel> models;
  for (std::uint32_t i = 0; i < model_count; ++i) models.push_back(read_model(r));
  if (r.remaining() != table_size)
    fail("size mismatch: " + std::to_string(r.remaining()) + " bytes left for the table, " +
         std::to_string(bits) + " bits per channel need " + std::to_string(table_size));
  const std::uint8_t* table = r.take(table_size, "table");
  try {
    return ColorMap(bits, likely_mass, std::move(names), std::move(models),
                    std::vector<Label>(table, table + table_size));
  } catch (const std::invalid_argument& e) {
    fail(std::string("invalid contents: ") + e.what());
  }
}

}  // namespace autocolor::color
