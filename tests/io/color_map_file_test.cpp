#include "io/color_map_file.hpp"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/color/color_map_serialization.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "tests/support/color_samples.hpp"
#include "tests/support/temp_folder.hpp"

namespace autocolor::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

color::ColorMap small_map() {
  std::mt19937_64 rng(51);
  const auto g = color::fit_gaussian(autocolor::testing::gaussian_pixels({80, 100, 160}, autocolor::testing::isotropic(5), 300, rng));
  return color::ColorMap::build({"pink"}, {{0, g}}, {5, 0.995, 1});
}

std::size_t entries(const std::filesystem::path& folder) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(folder), {}));
}

TEST(ColorMapFile, RoundTripThroughAFile) {
  autocolor::testing::TempFolder temp;
  const color::ColorMap map = small_map();
  write_color_map_file(temp / "map.acmap", map);
  EXPECT_EQ(entries(temp.path()), 1u);  // no temporary file left behind
  EXPECT_EQ(color::serialize_color_map(read_color_map_file(temp / "map.acmap")), color::serialize_color_map(map));
}

TEST(ColorMapFile, ErrorsNameTheFile) {
  autocolor::testing::TempFolder temp;
  try {
    read_color_map_file(temp / "missing.acmap");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("missing.acmap"), HasSubstr("no such file")));
  }
  std::ofstream(temp / "junk.acmap") << "PNG and other things";
  try {
    read_color_map_file(temp / "junk.acmap");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("junk.acmap"), HasSubstr("bad magic")));
  }
}

TEST(ColorMapFile, FailedWriteLeavesNothing) {
  autocolor::testing::TempFolder temp;
  EXPECT_THROW(write_color_map_file(temp / "no-such-dir" / "map.acmap", small_map()), InputError);
  EXPECT_EQ(entries(temp.path()), 0u);
  // A directory in the way of the rename: the old entry stays, the temporary goes.
  std::filesystem::create_directories(temp / "map.acmap" / "inside");
  EXPECT_THROW(write_color_map_file(temp / "map.acmap", small_map()), InputError);
  EXPECT_EQ(entries(temp.path()), 1u);
}

TEST(FileBytes, AtomicWriteReplacesWholeFile) {
  autocolor::testing::TempFolder temp;
  const std::vector<std::uint8_t> first(1000, 1), second = {9, 8, 7};
  write_file_atomically(temp / "f", first);
  write_file_atomically(temp / "f", second);
  EXPECT_EQ(read_file_bytes(temp / "f"), second);
}

}  // namespace
}  // namespace autocolor::io
