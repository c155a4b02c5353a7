#pragma once
// Recognition of the field's known objects among a frame's regions: two-colored beacons (which color is on top
// tells them apart), goals, the ball, the carpet and points on the white lines. Every candidate must agree with
// the structure and the camera model (size, shape, the camera height its edges imply), so clutter stays out.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"
#include "core/vision/regions.hpp"
#include "core/vision/row_coverage.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"
#include "core/world/pose.hpp"

namespace autocolor::vision {

// Paper eq. 4 for one color of a detection: numPixels_l / totalPixels. For a beacon's band and the ball, the
// pixels within the bounding rectangle: a cylinder or a sphere fills its box alike from every side. For a goal,
// over its region's rows (row_coverage.hpp), its color among the pixels there of its color or of none: a box
// seen from anywhere fills its rectangle as the view has it (0.89 ± 0.10 over 63 views under the map's light,
// over the rows 0.97 ± 0.04; under a light 300 K off, 0.56 and 0.65).
struct ColorCoverage {
  color::FieldColor color = color::FieldColor::Green;
  cv::Rect box;
  int color_pixels = 0;    // pixels labelled `color` among the counted ones
  int counted_pixels = 0;  // the box's area, or a goal's rows' pixels of its color or of none

  double ratio() const { return counted_pixels > 0 ? static_cast<double>(color_pixels) / counted_pixels : 0.0; }
};

struct Detection {
  int object_index = -1;  // into the recognizer's FieldStructure::objects
  world::ObjectKind kind = world::ObjectKind::Beacon;
  cv::Rect box;                          // the whole object
  std::array<ColorCoverage, 2> bands{};  // per colored part, bottom to top; a beacon has two, others one
  int band_count = 0;
  double confidence = 0;             // in (0, 1]: how well shape, size and geometry fit the known object
  world::RangeBearing measurement;   // from the body centre to the object's footprint centre; bearing left positive
  double range_sd_mm = 0;            // the range error of a one-row error in the object's image height
  bool clipped = false;              // touches the image border, so part of it is out of view
  // Touches the left or right border: its centre may be out of view, so its bearing is that of the visible part
  // (goals 0.7–2.5 m away cut at the side: 8.3° off on average, up to 26°, against 1.5° in full view).
  bool cut_at_side = false;
  // A goal with a nearer object of another known color in front of one side (heldout-7's yellow goal before the
  // blue one: the blue goal's bearing 16° off): its centre may be hidden, its bearing the visible part's as well.
  bool hidden_at_side = false;

  std::span<const ColorCoverage> coverage() const { return {bands.data(), static_cast<std::size_t>(band_count)}; }
};

// The green carpet: all its pixels, and eq. 4 over the rows of its largest region (row_coverage.hpp). Over the
// box the share swung with the view, which takes in the wall beyond the carpet's edge (0.91 ± 0.12 over 292
// views under one light; over the rows 0.999 ± 0.004, falling to 0.987 at 2800 K and 0.935 at 5000 K with a
// map learned at 3500 K).
struct CarpetObservation {
  int pixels = 0;
  cv::Rect box;               // of the largest region
  RowCount counted;           // green and unlabelled in its rows
  std::vector<RowSpan> rows;  // top row first

  double ratio() const { return counted.ratio(); }
};

// A pixel on a white line between green, and where it lies on the carpet in the robot frame.
struct LinePoint {
  float u = 0, v = 0;
  Eigen::Vector2d ground_mm = Eigen::Vector2d::Zero();
};

struct RecognitionOptions {
  int min_band_pixels = 5;         // smaller pink/yellow/blue regions are noise
  int min_goal_pixels = 30;
  int min_ball_pixels = 4;
  double min_fill_ratio = 0.45;    // region pixels over its box; hollow or straggly blobs are clutter
  double max_band_width_ratio = 2.0;
  double max_size_mismatch = 2.0;  // observed over model-predicted image size, either way
  // How far the camera height implied by an object's edges may differ from the model's: jitter tilts the camera.
  double camera_height_tolerance_mm = 20;
  double camera_height_tolerance_per_mm = 0.03;  // grows with distance: a tilt error δ moves it by D·δ (1.7°)
  int line_scan_step = 4;      // every n-th column is scanned for line points
  int max_line_width_px = 16;
  std::size_t max_line_points = 256;
  std::size_t max_candidates_per_color = 64;  // beyond this many regions of one color, the rest are ignored
};

struct FrameObjects {
  std::vector<Detection> detections;  // at most one per known object
  std::vector<LinePoint> line_points;
  CarpetObservation carpet;
};

// Owns a copy of the structure and its scratch lists; recognize() allocates nothing when `out` came from
// make_output(). Not thread-safe.
class ObjectRecognizer {
 public:
  explicit ObjectRecognizer(world::FieldStructure structure, world::CameraIntrinsics intrinsics = {},
                            RecognitionOptions options = {}, world::HeadGeometry head_geometry = {});

  FrameObjects make_output() const;

  // `labels` is the image the regions came from; `head` the head angles at exposure.
  void recognize(const RegionExtractor& regions, const color::LabelImage& labels, const world::HeadAngles& head,
                 FrameObjects& out);

  const world::FieldStructure& structure() const { return structure_; }
  const world::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const RecognitionOptions& options() const { return options_; }

 private:
  struct Candidate {
    std::int32_t region = -1;
    bool used = false;
  };
  void collect_candidates(std::span<const Region> regions);
  void find_beacons(std::span<const Region> regions, const color::LabelImage& labels, FrameObjects& out);
  void find_goals(const RegionExtractor& extracted, const color::LabelImage& labels, FrameObjects& out);
  void find_ball(std::span<const Region> regions, const color::LabelImage& labels, FrameObjects& out);
  void find_carpet(const RegionExtractor& regions, const color::LabelImage& labels, FrameObjects& out) const;
  void find_line_points(const color::LabelImage& labels, FrameObjects& out) const;
  bool touches_border(const Region& region) const;
  bool touches_side(const Region& region) const;
  // Whether a yellow or blue region is a beacon's band rather than a goal: white pole below, pink beside.
  bool stands_on_pole(const color::LabelImage& labels, const Region& region) const;
  bool borders_pink(std::span<const Region> regions, const Region& region) const;
  // Whether a goal's region, ranged at `distance_mm`, stands on the carpet: at most its goal line between them.
  bool stands_on_goal_line(const color::LabelImage& labels, const Region& region, double distance_mm) const;
  double camera_height_tolerance(double distance_mm) const;

  world::FieldStructure structure_;
  world::CameraIntrinsics intrinsics_;
  RecognitionOptions options_;
  world::HeadGeometry head_geometry_;
  world::CameraPose camera_;  // of the frame being recognised, in the robot frame
  // Known objects by color: beacon_[bottom][top], goal_[color], the ball; -1 where the structure has none.
  std::array<std::array<int, color::kFieldColorCount>, color::kFieldColorCount> beacon_{};
  std::array<int, color::kFieldColorCount> goal_{};
  int ball_ = -1;
  double max_distance_mm_ = 0;  // nothing on the field is farther than the carpet's diagonal
  std::array<std::vector<Candidate>, color::kFieldColorCount> candidates_;
};

}  // namespace autocolor::vision
