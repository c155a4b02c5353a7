#include "io/image_files.hpp"

#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace autocolor::io {

Colorspace parse_colorspace(std::string_view name) {
  if (name == "YCbCr") return Colorspace::YCbCr;
  if (name == "RGB") return Colorspace::Rgb;
  throw std::invalid_argument("unknown colorspace \"" + std::string(name) + "\" (expected \"YCbCr\" or \"RGB\")");
}

std::string_view colorspace_name(Colorspace colorspace) { return colorspace == Colorspace::YCbCr ? "YCbCr" : "RGB"; }

namespace {

// Decodes from bytes we read ourselves, so a missing file and an undecodable one get different messages.
cv::Mat decode(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw InputError(path, "not a readable image");
  return image;
}

std::string describe(const cv::Mat& image) {
  return std::to_string(image.channels()) + " channel(s) of " + (image.depth() == CV_8U ? "8" : "non-8") + " bits";
}

}  // namespace

color::YccImage read_ycc_image(const std::filesystem::path& path, Colorspace colorspace) {
  const cv::Mat image = decode(path);
  if (image.type() != CV_8UC3) throw InputError(path, "expected 3 channels of 8 bits, got " + describe(image));
  // OpenCV hands PNG channels over in B, G, R order: the file's third channel first.
  if (colorspace == Colorspace::Rgb) return color::bgr_image_to_ycc(image);
  color::YccImage ycc;
  cv::cvtColor(image, ycc, cv::COLOR_BGR2RGB);
  return ycc;
}

color::LabelImage read_label_image(const std::filesystem::path& path) {
  const cv::Mat image = decode(path);
  if (image.type() != CV_8UC1) throw InputError(path, "expected 1 channel of 8 bits, got " + describe(image));
  return image;
}

std::vector<std::uint8_t> encode_png(const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("PNG encoding failed");
  return bytes;
}

std::vector<std::uint8_t> encode_ycc_png(const color::YccImage& frame, Colorspace colorspace) {
  if (colorspace == Colorspace::Rgb) return encode_png(color::ycc_image_to_bgr(frame));
  cv::Mat3b swapped;
  cv::cvtColor(frame, swapped, cv::COLOR_RGB2BGR);
  return encode_png(swapped);
}

}  // namespace autocolor::io
