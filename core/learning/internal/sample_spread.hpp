#pragma once
// Whether a set of pixels can come from one surface: a robust (median, MAD) spread per channel, and the
// samples left once the outliers far from the median are dropped.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "core/color/camera_response.hpp"

namespace autocolor::learning::internal {

struct RobustSpread {
  cv::Vec3d median{0, 0, 0};
  cv::Vec3d sd{0, 0, 0};  // 1.4826 · MAD per channel (Y, Cb, Cr), floored at one level
  std::vector<cv::Vec3b> inliers;
  double outlier_share = 0;
};

// A sample's offset from the median splits into a part along the shading line (from black (0, 128, 128)
// through the median: one surface lit more or less, e.g. a goal's front and side faces, moves only along it)
// and the rest. An outlier lies more than `outlier_sds` robust sds of that rest from it in any channel, or
// along the line farther than both twice that many robust sds and `shading_share` of the median's distance
// from black (a face that much darker or brighter is the same surface). Off the line a sample is within reach up to
// `face_chroma_share` of the median's chroma (its distance from grey in Cb, Cr) whatever the sds: faces lit by
// different mixes of two lights turn a little in hue.
RobustSpread robust_spread(std::span<const cv::Vec3b> samples, double outlier_sds, double shading_share,
                           double face_chroma_share = 0);

// One color pooled from several views (frames), each set of which passed the one-surface test alone. A view whose
// region registered onto another surface passes it too (a line's region slid onto the goal behind the line, all
// yellow) and is the pool's outlier: its median lies beyond the reach robust_spread gives a sample of the pooled
// set, and the pool's median beyond the reach around the view's own samples. Off the shading line either reach is
// at least `view_chroma_reach` levels: one surface seen from other poses is lit by other mixes of the lights
// (heldout-14's white poles, in the fill alone, 10-12 levels bluer in Cb than the floodlit lines), another pigment
// lies far off (the yellow goal 60 levels from white in Cb). Tested both ways, a view lit up to 1 / (1 -
// shading_share) times as brightly as the pool stays (the poles are within the reach around the lines, 2.1 times
// as bright, though the lines are not within theirs). Returns the indices of the non-empty views that agree so.
std::vector<std::size_t> agreeing_views(std::span<const std::vector<cv::Vec3b>> views, double outlier_sds,
                                        double shading_share, double face_chroma_share, double view_chroma_reach);

// Whether two non-empty sets of samples could be two views of one surface, as agreeing_views tests a view and its
// pool.
bool could_be_one_surface(std::span<const cv::Vec3b> surface, std::span<const cv::Vec3b> view, double outlier_sds,
                          double shading_share, double face_chroma_share, double view_chroma_reach);

// A surface at the camera's black level in a channel (heldout-13's carpet at 180 lux, its red and blue): that
// channel's noise piles up at the clip and spreads far above it through the sRGB curve's toe (Cb 111-114 for 70% of
// the carpet's pixels, 115-135 for the rest), which a median and MAD take for outliers. Per RGB channel, in
// linear signal (the sRGB curve undone), a channel clipped at black in at least `min_censored_share` of the
// samples is taken as a normal censored at the clip: its mean and sd from the clipped share and the median of the
// samples above the clip. An inlier lies within `outlier_sds` sds of the mean in every channel (of the median,
// by the MAD, in a channel that is not censored; a channel with fewer than 10 samples above the clip keeps only
// its clipped ones). `median` and `sd` are robust_spread's, in YCbCr. Nothing when no channel is censored so.
std::optional<RobustSpread> censored_spread(std::span<const cv::Vec3b> samples, double outlier_sds,
                                            const color::CameraResponseModel& camera, double min_censored_share);

}  // namespace autocolor::learning::internal
