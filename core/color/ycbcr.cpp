#include "core/color/ycbcr.hpp"

namespace autocolor::color {

cv::Mat3b ycc_image_to_bgr(const YccImage& ycc) {
  cv::Mat3b bgr(ycc.size());
  for (int row = 0; row < ycc.rows; ++row) {
    const cv::Vec3b* in = ycc.ptr<cv::Vec3b>(row);
    cv::Vec3b* out = bgr.ptr<cv::Vec3b>(row);
    for (int col = 0; col < ycc.cols; ++col) {
      const Rgb rgb = ycc_to_rgb({double(in[col][0]), double(in[col][1]), double(in[col][2])});
      out[col] = {clamp_to_byte(rgb.b), clamp_to_byte(rgb.g), clamp_to_byte(rgb.r)};
    }
  }
  return bgr;
}

YccImage bgr_image_to_ycc(const cv::Mat3b& bgr) {
  YccImage ycc(bgr.size());
  for (int row = 0; row < bgr.rows; ++row) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(row);
    cv::Vec3b* out = ycc.ptr<cv::Vec3b>(row);
    for (int col = 0; col < bgr.cols; ++col) {
      const Ycc p = rgb_to_ycc({double(in[col][2]), double(in[col][1]), double(in[col][0])});
      out[col] = {clamp_to_byte(p.y), clamp_to_byte(p.cb), clamp_to_byte(p.cr)};
    }
  }
  return ycc;
}

}  // namespace autocolor::color
