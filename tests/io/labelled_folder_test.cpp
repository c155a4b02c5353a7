#include "io/labelled_folder.hpp"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "io/input_error.hpp"
#include "tests/io/labelled_folder_fixtures.hpp"
#include "tests/support/temp_folder.hpp"

namespace autocolor::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

bool equal(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(LabelledFolder, ReadsBackWhatWasWritten) {
  for (const Colorspace colorspace : {Colorspace::YCbCr, Colorspace::Rgb}) {
    autocolor::testing::TempFolder temp;
    const LabelledFolder written = testing::three_color_folder(20, 5, 2, 1, colorspace);
    write_labelled_folder(temp.path(), written);
    const LabelledFolder read = read_labelled_folder(temp.path());
    EXPECT_EQ(read.colorspace, colorspace);
    EXPECT_EQ(read.label_names, written.label_names);
    EXPECT_EQ(read.image_names, written.image_names);
    ASSERT_EQ(read.frames.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(equal(read.frames[i].labels, written.frames[i].labels));
      if (colorspace == Colorspace::YCbCr) {
        EXPECT_TRUE(equal(read.frames[i].image, written.frames[i].image));
      } else {
        // Through 8-bit RGB and back: each channel within the rounding of two conversions.
        EXPECT_LE(cv::norm(read.frames[i].image, written.frames[i].image, cv::NORM_INF), 3.0);
      }
    }
  }
}

TEST(LabelledFolder, YCbCrPngStoresYInTheFirstChannel) {
  autocolor::testing::TempFolder temp;
  LabelledFolder folder;
  folder.label_names = {"green"};
  folder.image_names = {"one"};
  folder.frames.push_back({color::YccImage(1, 1, cv::Vec3b(10, 20, 30)), color::LabelImage(1, 1, color::Label{0})});
  write_labelled_folder(temp.path(), folder);
  const cv::Mat file = cv::imread((temp / "images/one.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(file.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));  // OpenCV's B, G, R = the file's third, second, first
}

TEST(LabelledFolder, UnlabelledValueBecomesUnknown) {
  autocolor::testing::TempFolder temp;
  write_labelled_folder(temp.path(), testing::three_color_folder(20, 5, 1, 2));
  write_text(temp / "labels.json", R"({"colorspace": "YCbCr", "unlabelled": 7, "labels": ["a", "b", "c"]})");
  cv::Mat1b labels(40, 52, uchar{7});
  labels(0, 0) = 2;
  cv::imwrite((temp / "labels/frame0.png").string(), labels);
  const LabelledFolder read = read_labelled_folder(temp.path());
  EXPECT_EQ(read.frames[0].labels(0, 0), 2);
  EXPECT_EQ(read.frames[0].labels(5, 5), color::kUnknownLabel);
}

// Each broken folder must fail with a message naming the file at fault and what is wrong with it.
class BrokenFolder : public ::testing::Test {
 protected:
  void SetUp() override { write_labelled_folder(temp.path(), testing::three_color_folder(20, 5, 2, 3)); }
  void expect_error(const std::string& file, const std::string& reason) {
    try {
      read_labelled_folder(temp.path());
      ADD_FAILURE() << "accepted a folder that should fail with: " << reason;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr((temp / file).string()), HasSubstr(reason)));
    }
  }
  autocolor::testing::TempFolder temp;
};

TEST_F(BrokenFolder, MissingFolder) {
  try {
    read_labelled_folder(temp / "nowhere");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("nowhere"), HasSubstr("no such folder")));
  }
}

TEST_F(BrokenFolder, MissingLabelsJson) {
  std::filesystem::remove(temp / "labels.json");
  expect_error("labels.json", "no such file");
}

TEST_F(BrokenFolder, LabelsJsonIsNotJson) {
  write_text(temp / "labels.json", R"({"colorspace": "YCbCr", "labels": [)");
  expect_error("labels.json", "not valid JSON");
}

TEST_F(BrokenFolder, LabelsJsonLacksAField) {
  write_text(temp / "labels.json", R"({"colorspace": "YCbCr", "unlabelled": 255})");
  expect_error("labels.json", "missing field \"labels\"");
  write_text(temp / "labels.json", R"({"unlabelled": 255, "labels": ["a"]})");
  expect_error("labels.json", "missing field \"colorspace\"");
  write_text(temp / "labels.json", R"({"colorspace": "RGB", "unlabelled": "none", "labels": ["a"]})");
  expect_error("labels.json", "\"unlabelled\" must be an integer");
}

TEST_F(BrokenFolder, UnknownColorspace) {
  write_text(temp / "labels.json", R"({"colorspace": "HSV", "unlabelled": 255, "labels": ["a", "b", "c"]})");
  expect_error("labels.json", "unknown colorspace \"HSV\"");
}

TEST_F(BrokenFolder, UnlabelledCollidesWithALabel) {
  write_text(temp / "labels.json", R"({"colorspace": "YCbCr", "unlabelled": 1, "labels": ["a", "b", "c"]})");
  expect_error("labels.json", "\"unlabelled\" value 1 is also the index of label \"b\"");
}

TEST_F(BrokenFolder, ImageWithoutItsLabel) {
  std::filesystem::remove(temp / "labels/frame1.png");
  expect_error("images/frame1.png", "has no label image");
}

TEST_F(BrokenFolder, MismatchedSizes) {
  cv::imwrite((temp / "labels/frame0.png").string(), cv::Mat1b(39, 52, uchar{0}));
  expect_error("labels/frame0.png", "is 52x39, its image 52x40");
}

TEST_F(BrokenFolder, LabelIndexBeyondTheList) {
  cv::Mat1b labels(40, 52, uchar{255});
  labels(3, 4) = 3;
  cv::imwrite((temp / "labels/frame1.png").string(), labels);
  expect_error("labels/frame1.png", "pixel (4, 3) has label index 3, beyond the 3 labels");
}

TEST_F(BrokenFolder, WrongImageTypes) {
  cv::imwrite((temp / "labels/frame0.png").string(), cv::Mat3b(40, 52, cv::Vec3b(0, 0, 0)));
  expect_error("labels/frame0.png", "expected 1 channel of 8 bits, got 3 channel(s)");
  write_labelled_folder(temp.path(), testing::three_color_folder(20, 5, 2, 3));
  cv::imwrite((temp / "images/frame1.png").string(), cv::Mat1b(40, 52, uchar{0}));
  expect_error("images/frame1.png", "expected 3 channels of 8 bits, got 1 channel(s)");
  write_text(temp / "images/frame1.png", "not a png");
  expect_error("images/frame1.png", "not a readable image");
}

TEST_F(BrokenFolder, NoImages) {
  std::filesystem::remove_all(temp / "images");
  std::filesystem::create_directories(temp / "images");
  expect_error("images", "no .png images");
}

}  // namespace
}  // namespace autocolor::io
