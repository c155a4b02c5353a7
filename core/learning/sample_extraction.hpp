#pragma once
// Learning a color at a pose, the sampling half: the pixels the structure says show the target color, from the
// believed pose, corrected by an already-known band of the same object when there is one (else by the known
// colors around it), shrunk by a margin for the pose error left, cleared of pixels already classified as another
// known color; or why there are none to take.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>

#include "core/color/camera_response.hpp"
#include "core/color/color_map.hpp"
#include "core/color/label.hpp"
#include "core/learning/structure_view.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"
#include "core/world/pose.hpp"

namespace autocolor::learning {

// Why an attempt gave no samples.
enum class Rejection {
  None,          // samples taken
  NotInView,     // no surface of the color in the image from the believed pose
  TooFewPixels,  // the region left after the margin and the known colors is too small (far away, pose too unsure)
  Occluded,      // another known object stands in front of too much of it
  TooSpread,     // the pixels are too spread for one surface (an unknown occluder or mis-registration)
  Unanchored,    // a known band of the same object is predicted in view but not found near its prediction
};
std::string_view name_of(Rejection rejection);

// How far the believed pose may be off (one standard deviation per axis).
struct PoseUncertainty {
  double position_mm = 0;
  double heading_rad = 0;
};

// Where the robot believes its camera is when a frame is taken.
struct BelievedView {
  world::Pose2D body;
  world::HeadAngles head;  // as the joints report them for the frame
  PoseUncertainty uncertainty;
  world::HeadGeometry geometry;
};

struct ExtractionOptions {
  int margin_px = 1;               // erosion at an exact pose: edge pixels mix two surfaces
  double uncertainty_sigmas = 1;   // the margin also covers this many sigmas of the pixel shift from pose error
  int max_margin_px = 48;          // a pose needing more is too uncertain: TooFewPixels
  int anchored_margin_px = 2;      // erosion after a known band of the same object fixed the registration
  int anchor_search_px = 40;       // how far from its prediction a known band's blob may be found
  int max_registration_shift_px = 80;  // how far the view registration by known colors searches (x; y half)
  int min_anchor_pixels = 12;      // a known band smaller than this in the image anchors nothing
  // With no known band beside it, an object part is registered by its own blob (the pixels whose chroma points
  // the way its predicted core's does) before the known colors around it are tried.
  bool own_blob_registration = true;
  // ...whose size may differ from the prediction's by what this many sigmas of position error along the sight
  // line make of it, and at least this share (the edges of a far goal 14 px high are a pixel or two off).
  double own_blob_scale_sigmas = 3, min_own_blob_scale_error = 0.1;
  double min_anchor_scale = 0.6, max_anchor_scale = 1.6;  // observed / predicted size of the anchor blob
  std::size_t min_pixels = 30;     // fewer samples than this: TooFewPixels
  double max_occluded_share = 0.35;  // of an object part's own silhouette hidden by others: Occluded
  double max_chroma_sd = 24;       // robust (MAD) standard deviation of Cb or Cr, levels: TooSpread above
  double outlier_sds = 4;          // samples this many robust sds from the median are dropped as outliers
  // ...but along the shading line (from black through the median) a sample of an object is the same surface up to
  // this share of the median's distance from black, and off it up to face_chroma_share of the median's chroma
  // (its distance from grey in Cb, Cr): a box's faces are lit differently (a far goal's pixels were 26-34%
  // "outliers" per channel), and under a low sun with little fill light a face turned away is lit by the fill
  // alone, another mix of lights (heldout-9's blue goal: its side face 58% of the way to black from its lit
  // inside and 9.3 levels off the line in Cb, 8% of its chroma, where each face's own sd is a level or two:
  // 37-42% of the goal's pixels were outliers). A look-alike of another hue stays out (heldout-5's cardboard
  // box, a darker yellow 15 degrees off, a quarter of the chroma). A beacon's band too (sixteenth session): under
  // heldout-9's low sun its lit and shaded sides were 38% outliers. Not for carpet and lines (flat, one light).
  double max_shading_share = 0.65;
  double face_chroma_share = 0.1;
  double max_outlier_share = 0.25;  // more outliers than this share: TooSpread
  // ...unless the surface is dark (median Y at most max_censored_luma) and a channel is clipped at black in at
  // least min_censored_share of the samples: then they are tested again as a surface at the camera's black level
  // (internal::censored_spread, through the camera's response), whose noise above the clip the median and MAD
  // take for outliers (heldout-13's dim carpet, Y 25: 34-36% of it). A bright yellow's blue is clipped too, but
  // there the robust test's hue keeps a touching box out (27-47% of a goal's stretched own blob), which the
  // censored test per channel does not.
  double max_censored_luma = 64;
  double min_censored_share = 0.25;
  color::CameraResponse response;
  // Of the region after the margin, at least this share must not be other known colors, else TooSpread: the
  // pose or the registration put it on known surfaces.
  double min_unknown_share = 0.5;

  // Empty when valid, else what is wrong.
  std::string validation_error() const;
};

// What is known of the colors learned so far: their map (nullptr for none; its labels are matched to field colors
// by name, and only labels with a model count as known), and per field color the samples its model was fitted on,
// where they are kept. A region the map puts mostly on other known colors is misplaced, unless those pixels are
// unlike the samples of the colors the map gives them: then the map's generalisation reaches a surface its colors
// were never seen on (heldout-13's dim yellow goal, 28 levels from the lines' white in Cb, all white in a map fitted
// on 30 line pixels, yellow not yet known).
struct KnownColors {
  KnownColors(const color::ColorMap* known_map = nullptr) : map(known_map) {}  // NOLINT: a map alone, no samples kept
  const color::ColorMap* map = nullptr;
  std::array<std::span<const cv::Vec3b>, color::kFieldColorCount> fitted_samples{};
};

struct ExtractionResult {
  Rejection rejection = Rejection::NotInView;
  std::string message;                  // what was seen, for people: why rejected, or what was taken
  std::vector<cv::Vec3b> samples;       // YCbCr pixels taken (outliers removed)
  cv::Mat1b mask;                       // where they were taken (255), image-sized; empty when not in view
  Surface surface;                      // the surface sampled (or the one that was rejected)
  bool anchored = false;                // a known band of the same object registered the region
  bool blob_registered = false;         // else the part's own blob did
  bool view_registered = false;         // else the known colors around it did (carpet, lines, known objects)
  bool found_by_carpet = false;         // lines too thin for the margin: the pixels near them the carpet is not
  cv::Point2d anchor_shift{0, 0};       // pixels any of them moved the predicted region by
  int margin_x_px = 0, margin_y_px = 0;  // the erosion used
  double occluded_share = 0;            // of the part's silhouette hidden by other objects
  std::size_t predicted_pixels = 0;     // visible predicted region before the margin
  std::size_t silhouette_pixels = 0;    // the part's own silhouette in the image, occluders ignored

  bool ok() const { return rejection == Rejection::None; }
};

// Tries every surface of `color` in the structure (the carpet for green, the lines and the beacons' poles for
// white, each object band of that color otherwise) and returns the one giving the most samples, or, when none gives
// any, the rejection of the one with the largest silhouette in view.
ExtractionResult extract_color_samples(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                       const BelievedView& view, const color::YccImage& frame, FieldColor color,
                                       const KnownColors& known, const ExtractionOptions& options = {});

// The same for every surface of each of `colors` whose silhouette is in view, each with its samples or its
// rejection, one list per color: the structure is rendered and the frame classified once for all of them.
std::vector<std::vector<ExtractionResult>> extract_each_surface(const world::FieldStructure& field,
                                                                const world::CameraIntrinsics& intrinsics,
                                                                const BelievedView& view, const color::YccImage& frame,
                                                                std::span<const FieldColor> colors,
                                                                const KnownColors& known,
                                                                const ExtractionOptions& options = {});

// Of one color's surfaces, the one that gave the most samples; nullptr when none gave any.
ExtractionResult* most_samples_taken(std::span<ExtractionResult> results);

}  // namespace autocolor::learning
