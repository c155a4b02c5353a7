#include "server/daemon/image_encoding.hpp"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/color/display_palette.hpp"

namespace autocolor::daemon {
namespace {

std::string encode(const char* extension, const cv::Mat& bgr, const std::vector<int>& parameters) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(extension, bgr, bytes, parameters)) throw std::runtime_error(std::string("cannot encode ") + extension);
  return {bytes.begin(), bytes.end()};
}

}  // namespace

std::string encode_jpeg(const color::YccImage& frame, int quality) {
  return encode(".jpg", color::ycc_image_to_bgr(frame), {cv::IMWRITE_JPEG_QUALITY, quality});
}

std::string encode_label_png(const color::LabelImage& labels, std::span<const std::string> label_names) {
  return encode(".png", color::render_labels(labels, label_names), {cv::IMWRITE_PNG_COMPRESSION, 1});
}

std::string encode_rgb_png(const cv::Mat3b& rgb) {
  cv::Mat3b bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return encode(".png", bgr, {cv::IMWRITE_PNG_COMPRESSION, 1});
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

}  // namespace autocolor::daemon
