// `autocolor colormap ...` end to end: the real executable on folders this test writes.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/color/display_palette.hpp"
#include "io/image_files.hpp"
#include "io/file_bytes.hpp"
#include "tests/io/labelled_folder_fixtures.hpp"
#include "tests/support/temp_folder.hpp"

namespace autocolor::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct CommandResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

CommandResult autocolor(const autocolor::testing::TempFolder& temp, const std::string& arguments) {
  const std::string command = std::string(AUTOCOLOR_EXECUTABLE) + " " + arguments + " > " +
                              (temp / "stdout").string() + " 2> " + (temp / "stderr").string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(temp / "stdout"), slurp(temp / "stderr")};
}

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(ColormapCli, TrainThenEvalReachesTheBayesBound) {
  autocolor::testing::TempFolder temp;
  const double step = 20, sigma = 5;
  write_labelled_folder(temp / "train", testing::three_color_folder(step, sigma, 6, 1));
  write_labelled_folder(temp / "test", testing::three_color_folder(step, sigma, 6, 2, Colorspace::Rgb));
  const std::string map = (temp / "map.acmap").string();
  const CommandResult train = autocolor(temp, "colormap train --images " + (temp / "train").string() + " --out " + map + " --seed 3");
  ASSERT_EQ(train.exit_code, 0) << train.err;
  EXPECT_THAT(train.out, HasSubstr("white: gaussian"));

  const CommandResult eval = autocolor(temp, "colormap eval --json --map " + map + " --images " + (temp / "test").string());
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const nlohmann::json score = nlohmann::json::parse(eval.out);
  // Equal priors, three colors stepped along Y: the outer colors err on one side, the middle on both.
  const double bayes = 1 - 4.0 / 3.0 * standard_normal_cdf(-step / (2 * sigma));
  // Losses allowed: 0.5% outside the 99.5% regions, 1% estimation and quantisation (RGB round trip of the
  // test folder included), 3 standard errors of the accuracy over ~9000 pixels (0.6%).
  EXPECT_GT(score["accuracy"].get<double>(), bayes - 0.005 - 0.01 - 0.006);
  EXPECT_LT(score["accuracy"].get<double>(), bayes + 0.006);
  std::size_t support = 0;
  for (const std::string name : {"green", "white", "orange"}) {
    ASSERT_TRUE(score["per_label"].contains(name)) << name;
    EXPECT_GT(score["per_label"][name]["precision"].get<double>(), 0.9);
    EXPECT_GT(score["per_label"][name]["recall"].get<double>(), 0.9);
    support += score["per_label"][name]["support"].get<std::size_t>();
  }
  EXPECT_EQ(support, score["pixels"].get<std::size_t>());
}

TEST(ColormapCli, SegmentDrawsLabelsInTheirColors) {
  autocolor::testing::TempFolder temp;
  write_labelled_folder(temp / "train", testing::three_color_folder(20, 5, 2, 4));
  const std::string map = (temp / "map.acmap").string();
  ASSERT_EQ(autocolor(temp, "colormap train --images " + (temp / "train").string() + " --out " + map).exit_code, 0);
  const color::YccImage frame(1, 2, cv::Vec3b(120, 120, 140));  // white's mean
  color::YccImage two = frame.clone();
  two(0, 1) = cv::Vec3b(10, 250, 10);  // far from every color
  write_file_atomically(temp / "in.png", encode_ycc_png(two, Colorspace::YCbCr));
  const CommandResult run = autocolor(temp, "colormap segment --map " + map + " --image " + (temp / "in.png").string() +
                                      " --out " + (temp / "out.png").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const cv::Mat3b out = cv::imread((temp / "out.png").string());
  EXPECT_EQ(out(0, 0), color::display_bgr("white"));
  EXPECT_EQ(out(0, 1), cv::Vec3b(0, 0, 0));
}

// Bad input: exit code 2, one line naming the file, and no output file.
TEST(ColormapCli, BadInputFailsCleanlyAndWritesNothing) {
  autocolor::testing::TempFolder temp;
  const std::string map = (temp / "map.acmap").string();
  CommandResult run = autocolor(temp, "colormap train --images " + (temp / "nowhere").string() + " --out " + map);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, StartsWith("autocolor: error: " + (temp / "nowhere").string() + ": no such folder"));
  EXPECT_FALSE(std::filesystem::exists(map));

  write_labelled_folder(temp / "train", testing::three_color_folder(20, 5, 2, 5));
  std::filesystem::remove(temp / "train/labels/frame1.png");
  run = autocolor(temp, "colormap train --images " + (temp / "train").string() + " --out " + map);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("images/frame1.png: has no label image"));
  EXPECT_FALSE(std::filesystem::exists(map));

  std::ofstream(temp / "bad.acmap") << "ACMAP but not really";
  run = autocolor(temp, "colormap eval --map " + (temp / "bad.acmap").string() + " --images " + (temp / "train").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("bad.acmap: color map file: "));

  run = autocolor(temp, "colormap train --images " + (temp / "train").string());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("--out"));
}

}  // namespace
}  // namespace autocolor::io
