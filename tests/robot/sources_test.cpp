#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "robot/sources/folder_source.hpp"
#include "robot/sources/video_source.hpp"
#include "robot/sources/ycc_png.hpp"

namespace autocolor::sources {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("autocolor-sources-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(FolderSource, ReplaysYccFramesInNameOrderAtTheGivenRate) {
  const fs::path folder = fresh_folder("ycc");
  for (int i : {2, 0, 1}) write_ycc_png(folder / std::string("f").append(std::to_string(i)).append(".png"), color::YccImage(160, 208, cv::Vec3b(50 + i, 100, 200)));
  std::ofstream(folder / "meta.json") << R"({"colorspace": "YCbCr", "fps": 10})";
  FolderSource source(folder, world::Pose2D{100, 0, 0});
  EXPECT_FALSE(source.describe().can_move);
  ASSERT_TRUE(source.describe().known_pose.has_value());
  for (int i = 0; i < 3; ++i) {
    const auto frame = source.next_frame();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->image(5, 5), cv::Vec3b(50 + i, 100, 200));
    EXPECT_NEAR(frame->time_s, 0.1 * i, 1e-12);
  }
  EXPECT_FALSE(source.next_frame().has_value());
  fs::remove_all(folder);
}

TEST(FolderSource, ConvertsAndResizesRgbFramesOfALabelledFolder) {
  const fs::path folder = fresh_folder("rgb");
  fs::create_directories(folder / "images");
  cv::imwrite((folder / "images" / "a.png").string(), cv::Mat3b(320, 416, cv::Vec3b(0, 0, 255)));  // pure red, BGR
  std::ofstream(folder / "labels.json") << R"({"colorspace": "RGB", "unlabelled": 255, "labels": ["red"]})";
  FolderSource source(folder);
  const auto frame = source.next_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->image.size(), cv::Size(208, 160));
  const color::Ycc red = color::rgb_to_ycc({255, 0, 0});
  EXPECT_NEAR(frame->image(80, 100)[0], red.y, 1);
  EXPECT_NEAR(frame->image(80, 100)[2], red.cr, 1);
  fs::remove_all(folder);
}

TEST(FolderSource, BadInputNamesTheFile) {
  EXPECT_THROW(FolderSource("/nonexistent/frames"), SourceError);
  const fs::path folder = fresh_folder("bad");
  write_ycc_png(folder / "a.png", color::YccImage(160, 208, cv::Vec3b(1, 2, 3)));
  std::ofstream(folder / "meta.json") << R"({"fps": -3})";
  try {
    FolderSource source(folder);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    EXPECT_NE(std::string(error.what()).find("meta.json: fps"), std::string::npos) << error.what();
  }
  fs::remove_all(folder);
}

TEST(VideoSource, ReadsAVideoTheTestWrites) {
  const fs::path folder = fresh_folder("video");
  std::string location = (folder / "clip.avi").string();
  {
    cv::VideoWriter writer(location, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(208, 160));
    if (writer.isOpened()) {
      for (int i = 0; i < 6; ++i) writer.write(cv::Mat3b(160, 208, cv::Vec3b(40, 160, 40)));
    } else {
      // No video backend: VideoCapture also reads an image-sequence pattern.
      location = (folder / "frame_%03d.png").string();
      for (int i = 0; i < 6; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.png", i);
        cv::imwrite((folder / name).string(), cv::Mat3b(160, 208, cv::Vec3b(40, 160, 40)));
      }
    }
  }
  VideoSource source(location);
  EXPECT_EQ(source.describe().kind, "camera");
  int frames = 0;
  double last_time = -1;
  const color::Ycc green = color::rgb_to_ycc({40, 160, 40});
  while (const auto frame = source.next_frame()) {
    EXPECT_EQ(frame->image.size(), cv::Size(208, 160));
    EXPECT_NEAR(frame->image(80, 100)[0], green.y, 6);  // lossy codec
    EXPECT_NEAR(frame->image(80, 100)[2], green.cr, 6);
    EXPECT_GT(frame->time_s, last_time);
    last_time = frame->time_s;
    ++frames;
  }
  EXPECT_EQ(frames, 6);
  EXPECT_THROW(VideoSource((folder / "missing.avi").string()), SourceError);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace autocolor::sources
