#include "core/color/color_map_serialization.hpp"

#include <cstring>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

using ::testing::HasSubstr;

ColorMap example_map() {
  std::mt19937_64 rng(31);
  GaussianModel g = fit_gaussian(testing::gaussian_pixels({90, 110, 120}, testing::isotropic(6), 500, rng));
  HistogramModel h = fit_histogram(testing::gaussian_pixels({200, 60, 170}, testing::isotropic(9), 800, rng), 16);
  return ColorMap::build({"green", "orange", "ünïcode label"}, {{0, g}, {2, h}}, {6, 0.99, 2});
}

void expect_identical(const ColorMap& a, const ColorMap& b) {
  EXPECT_EQ(a.bits_per_channel(), b.bits_per_channel());
  EXPECT_EQ(a.likely_mass(), b.likely_mass());
  EXPECT_EQ(a.label_names(), b.label_names());
  ASSERT_TRUE(std::equal(a.table().begin(), a.table().end(), b.table().begin(), b.table().end()));
  ASSERT_EQ(a.models().size(), b.models().size());
  for (std::size_t i = 0; i < a.models().size(); ++i) {
    EXPECT_EQ(a.models()[i].label, b.models()[i].label);
    ASSERT_EQ(a.models()[i].model.index(), b.models()[i].model.index());
    if (const auto* ga = std::get_if<GaussianModel>(&a.models()[i].model)) {
      const auto& gb = std::get<GaussianModel>(b.models()[i].model);
      EXPECT_EQ(ga->mean, gb.mean);
      EXPECT_EQ(ga->covariance, gb.covariance);
      EXPECT_EQ(ga->sample_count, gb.sample_count);
    } else {
      const auto& ha = std::get<HistogramModel>(a.models()[i].model);
      const auto& hb = std::get<HistogramModel>(b.models()[i].model);
      EXPECT_EQ(ha.bins_per_channel, hb.bins_per_channel);
      EXPECT_EQ(ha.counts, hb.counts);
      EXPECT_EQ(ha.sample_count, hb.sample_count);
    }
  }
}

TEST(ColorMapSerialization, RoundTripIsBitExact) {
  const ColorMap map = example_map();
  const std::vector<std::uint8_t> bytes = serialize_color_map(map);
  const ColorMap back = deserialize_color_map(bytes);
  expect_identical(map, back);
  EXPECT_EQ(serialize_color_map(back), bytes);
}

TEST(ColorMapSerialization, HeaderLayoutIsAsDocumented) {
  const std::vector<std::uint8_t> bytes = serialize_color_map(example_map());
  ASSERT_GT(bytes.size(), 26u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 5), "ACMAP");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + 5, 4);
  EXPECT_EQ(version, kColorMapFormatVersion);
  EXPECT_EQ(bytes[9], 6);
  std::uint64_t compressed;
  std::memcpy(&compressed, bytes.data() + 18, 8);
  EXPECT_EQ(compressed + 26, bytes.size());
}

TEST(ColorMapSerialization, AFullSizeMapIsCompact) {
  std::mt19937_64 rng(32);
  std::vector<LabelledModel> models;
  for (int l = 0; l < 7; ++l)
    models.push_back({static_cast<Label>(l), fit_gaussian(testing::gaussian_pixels(
                                                 {40.0 + 25 * l, 90.0 + 10 * l, 200.0 - 15 * l},
                                                 testing::isotropic(6), 500, rng))});
  const ColorMap map = ColorMap::build({"a", "b", "c", "d", "e", "f", "g"}, models, {});
  EXPECT_LT(serialize_color_map(map).size(), 64u * 1024) << "a 2 MiB table of few regions compresses well";
}

void expect_rejected(const std::vector<std::uint8_t>& bytes, const std::string& message) {
  try {
    deserialize_color_map(bytes);
    ADD_FAILURE() << "accepted bytes that should fail with: " << message;
  } catch (const ColorMapFormatError& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(ColorMapSerialization, CorruptInputIsRejectedWithTheReason) {
  const std::vector<std::uint8_t> good = serialize_color_map(example_map());
  expect_rejected({}, "bad magic");
  expect_rejected({'A', 'C', 'M'}, "bad magic");
  std::vector<std::uint8_t> bytes = good;
  bytes[0] = 'X';
  expect_rejected(bytes, "bad magic");

  bytes = good;
  bytes[5] = 2;
  expect_rejected(bytes, "unsupported version 2 (this build reads version 1)");

  expect_rejected(std::vector<std::uint8_t>(good.begin(), good.begin() + 12), "truncated header");
  expect_rejected(std::vector<std::uint8_t>(good.begin(), good.end() - 10), "truncated");

  bytes = good;
  bytes.push_back(0);
  expect_rejected(bytes, "size mismatch: 1 trailing bytes");

  bytes = good;
  bytes[9] = 9;
  expect_rejected(bytes, "bits per channel must be 5..8, got 9");

  bytes = good;
  bytes[10] += 1;  // body size one more than the body
  expect_rejected(bytes, "size mismatch");

  bytes = good;
  bytes[good.size() / 2] ^= 0x55;  // damage inside the compressed body: the checksum catches it
  expect_rejected(bytes, "corrupt compressed body");
}

}  // namespace
}  // namespace autocolor::color
