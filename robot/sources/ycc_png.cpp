#include "robot/sources/ycc_png.hpp"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace autocolor::sources {

// OpenCV keeps a PNG's channels in B, G, R order, so the PNG's (Y, Cb, Cr) arrive as (Cr, Cb, Y).
color::YccImage read_ycc_png(const std::filesystem::path& path) {
  const cv::Mat file = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (file.empty()) throw std::runtime_error(path.string() + ": cannot read the image");
  if (file.type() != CV_8UC3) throw std::runtime_error(path.string() + ": expected an 8-bit image with 3 channels");
  color::YccImage frame;
  cv::cvtColor(file, frame, cv::COLOR_BGR2RGB);
  return frame;
}

void write_ycc_png(const std::filesystem::path& path, const color::YccImage& frame) {
  cv::Mat file;
  cv::cvtColor(frame, file, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(path.string(), file)) throw std::runtime_error(path.string() + ": cannot write the image");
}

}  // namespace autocolor::sources
