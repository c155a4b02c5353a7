#include "core/learning/sample_extraction.hpp"

#include <cmath>
#include <random>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/learning/synthetic_frames.hpp"

namespace autocolor::learning {
namespace {

using test::purity;
const world::CameraIntrinsics kErs7;

// The robot looking at a beacon (yellow band under pink) from about 0.8 m, and the frame its camera takes.
struct Shot {
  world::FieldStructure field = autocolor::test::legged_league_field();
  world::Pose2D body;
  world::HeadAngles head;
  color::LabelImage truth;
  color::YccImage frame;

  Shot(const world::Pose2D& true_body, const world::HeadAngles& true_head, std::uint64_t seed,
       world::FieldStructure scene = autocolor::test::legged_league_field())
      : field(std::move(scene)), body(true_body), head(true_head) {
    std::mt19937_64 rng(seed);
    truth = autocolor::test::render_label_scene(field, kErs7, world::camera_pose(body, head)).labels;
    frame = test::paint_labels(truth, rng);
  }
  BelievedView believed(const world::Pose2D& error = {}, const PoseUncertainty& uncertainty = {}) const {
    return {{body.x + error.x, body.y + error.y, body.theta + error.theta}, head, uncertainty, {}};
  }
};

world::Pose2D facing(double x, double y, double target_x, double target_y) {
  return {x, y, std::atan2(target_y - y, target_x - x)};
}
const world::Pose2D kNearBeacon = facing(900, 1300, 1350, 1950);  // beacon-pink-over-yellow at 0.8 m

TEST(ExtractSamples, AtTheTruePoseEveryColorIsAtLeast99PercentPure) {
  struct Case {
    FieldColor color;
    world::Pose2D body;
    world::HeadAngles head;
  };
  const Case cases[] = {
      {FieldColor::Pink, kNearBeacon, {}},
      {FieldColor::Yellow, kNearBeacon, {}},
      {FieldColor::Blue, facing(-1600, 0, -2850, 0), {}},
      {FieldColor::Orange, facing(0, -300, 500, -300), {0, -0.4}},
      {FieldColor::Green, {-900, 0, 0}, {0, -0.4}},
      {FieldColor::White, {-900, 0, 0}, {0, -0.4}},
  };
  for (const Case& c : cases) {
    const Shot shot(c.body, c.head, 1);
    const ExtractionResult result = extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, c.color, nullptr);
    ASSERT_TRUE(result.ok()) << color::name_of(c.color) << ": " << result.message;
    EXPECT_GE(result.samples.size(), 50u) << result.message;
    EXPECT_GE(purity(result.mask, shot.truth, c.color), 0.99) << result.message;
  }
}

// Pose errors of 100 mm along each axis combined with ±5° of heading.
std::vector<world::Pose2D> pose_errors() {
  std::vector<world::Pose2D> errors;
  for (double dx : {-100.0, 0.0, 100.0})
    for (double dy : {-100.0, 0.0, 100.0})
      for (double dtheta : {-5.0, 5.0})
        if (dx == 0 || dy == 0) errors.push_back({dx, dy, world::deg_to_rad(dtheta)});
  return errors;
}
const PoseUncertainty kUncertain{100, world::deg_to_rad(5)};

TEST(ExtractSamples, WithPoseErrorAKnownBandAnchorsThePinkBand) {
  // 100 mm / 5° shifts the beacon by ~17 px, more than half its width: only the anchor keeps pink clean.
  const color::ColorMap knows_yellow = test::map_knowing({FieldColor::Yellow});
  const Shot shot(kNearBeacon, {}, 2);
  for (const world::Pose2D& error : pose_errors()) {
    const ExtractionResult result =
        extract_color_samples(shot.field, kErs7, shot.believed(error, kUncertain), shot.frame, FieldColor::Pink, &knows_yellow);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_TRUE(result.anchored);
    EXPECT_GE(result.samples.size(), 150u) << result.message;
    EXPECT_GE(purity(result.mask, shot.truth, FieldColor::Pink), 0.99) << result.message;
  }
}

TEST(ExtractSamples, WithPoseErrorAndNoRegistrationTheMarginGrowsAndNothingImpureIsTaken) {
  // Unregistered, the margin covers one sigma of the pixel shift: the beacon's band is then too small and is
  // rejected rather than sampled impurely; the goal, wider than the shift, still gives pure samples.
  const Shot beacon(kNearBeacon, {}, 3);
  const Shot goal(facing(-1300, 300, -2850, 0), {}, 4);
  ExtractionOptions unregistered;
  unregistered.own_blob_registration = false;
  for (const world::Pose2D& error : pose_errors()) {
    const ExtractionResult band = extract_color_samples(beacon.field, kErs7, beacon.believed(error, kUncertain),
                                                        beacon.frame, FieldColor::Pink, nullptr, unregistered);
    EXPECT_EQ(band.rejection, Rejection::TooFewPixels) << band.message;
    EXPECT_GE(band.margin_x_px, 15);
    const ExtractionResult blue = extract_color_samples(goal.field, kErs7, goal.believed(error, kUncertain), goal.frame,
                                                        FieldColor::Blue, nullptr, unregistered);
    ASSERT_TRUE(blue.ok()) << blue.message;
    EXPECT_GE(purity(blue.mask, goal.truth, FieldColor::Blue), 0.99) << blue.message;
  }
}

TEST(ExtractSamples, WithPoseErrorAPartIsRegisteredByItsOwnBlob) {
  // The same pose errors shift the band by up to more than half its width; its chroma, unlike its neighbours',
  // finds it when the middle of the prediction still lies on it (4 of the 10 errors; the others are rejected),
  // and the anchored margin then suffices. The far goal, wider, is registered under 9 of them (the tenth moves
  // the middle of its prediction off it). Nothing taken is impure.
  const Shot beacon(kNearBeacon, {}, 3);
  const Shot far_goal(facing(500, 800, -2850, 0), {}, 4);  // 3.4 m
  const std::vector<world::Pose2D> errors = pose_errors();
  for (const auto& [shot, color, min_registered] :
       {std::tuple{&beacon, FieldColor::Pink, std::size_t{4}}, std::tuple{&far_goal, FieldColor::Blue, errors.size() - 1}}) {
    std::size_t registered = 0;
    for (const world::Pose2D& error : errors) {
      const ExtractionResult result =
          extract_color_samples(shot->field, kErs7, shot->believed(error, kUncertain), shot->frame, color, nullptr);
      if (!result.ok()) continue;
      EXPECT_GE(purity(result.mask, shot->truth, color), 0.99) << result.message;
      if (!result.blob_registered) continue;
      ++registered;
      EXPECT_EQ(result.margin_x_px, ExtractionOptions{}.anchored_margin_px);
      EXPECT_GE(result.samples.size(), 0.5 * result.predicted_pixels) << result.message;
    }
    EXPECT_GE(registered, min_registered) << color::name_of(color);
  }
}

TEST(ExtractSamples, APinkBandWhoseKnownNeighbourIsNotWherePredictedIsUnanchoredNotSlidElsewhere) {
  // 20° of heading moves the beacon ~70 px at 0.8 m, past the anchor search; the view registration by the carpet
  // would slide the band onto whatever unknown lies there, so the extraction refuses instead.
  const color::ColorMap knows_yellow_green = test::map_knowing({FieldColor::Yellow, FieldColor::Green});
  const Shot shot(kNearBeacon, {}, 2);
  for (double degrees : {-20.0, 20.0}) {
    const ExtractionResult result =
        extract_color_samples(shot.field, kErs7, shot.believed({0, 0, world::deg_to_rad(degrees)}, kUncertain),
                              shot.frame, FieldColor::Pink, &knows_yellow_green);
    EXPECT_EQ(result.rejection, Rejection::Unanchored) << result.message;
    EXPECT_FALSE(result.view_registered);
    EXPECT_TRUE(result.samples.empty());
  }
}

TEST(ExtractSamples, PositionErrorAcrossTheSightLinePushesTheAnchorOutOfItsSearchOnlyNearerThanTheClosedForm) {
  // The head centres the band the believed pose predicts; the robot truly stands 200 mm to the side (challenge-5's
  // two unanchored pink bands: 210-243 mm at 0.35-0.38 m). At camera range r that moves the beacon by fx·200/r px,
  // and the yellow anchor is found while that is at most the search plus the band's width fx·100/r: from
  // r = fx·(200 - 100)/40 = 480 mm on (planning::ViewOptions keeps anchored bands beyond it).
  const color::ColorMap knows = test::map_knowing({FieldColor::Yellow, FieldColor::Green, FieldColor::White});
  const double error_mm = 200, diameter_mm = 100;
  const double closed_form_mm = kErs7.fx() * (error_mm - diameter_mm) / ExtractionOptions{}.anchor_search_px;
  ASSERT_NEAR(closed_form_mm, 480, 1);
  const Eigen::Vector2d beacon(1350, 1950);  // pink over yellow
  const double heading = std::atan2(650, 450);
  const Eigen::Vector2d along(std::cos(heading), std::sin(heading)), across(-along.y(), along.x());
  const world::HeadGeometry geometry;
  const auto look = [&](double camera_range_mm, double side) {
    const world::HeadAngles head{0, std::atan2(350 - geometry.neck_height_mm, camera_range_mm)};  // the pink band's middle
    const double camera_ahead_mm = geometry.neck_forward_mm + geometry.camera_forward_mm * std::cos(head.tilt);
    const Eigen::Vector2d believed = beacon - (camera_range_mm + camera_ahead_mm) * along;
    const Eigen::Vector2d truth = believed + side * error_mm * across;
    const Shot shot({truth.x(), truth.y(), heading}, head, 7);
    const BelievedView view{{believed.x(), believed.y(), heading}, head, {40, world::deg_to_rad(2)}, geometry};
    return std::pair{extract_color_samples(shot.field, kErs7, view, shot.frame, FieldColor::Pink, &knows), shot.truth};
  };
  for (double side : {-1.0, 1.0}) {
    const auto [near, near_truth] = look(0.9 * closed_form_mm, side);
    EXPECT_EQ(near.rejection, Rejection::Unanchored) << near.message;
    EXPECT_TRUE(near.samples.empty());
    const auto [beyond, beyond_truth] = look(1.1 * closed_form_mm, side);
    ASSERT_TRUE(beyond.ok()) << beyond.message;
    EXPECT_TRUE(beyond.anchored);
    // Seen from the side the band's box is not the predicted one's; the scale alignment leaves up to 5% off it.
    EXPECT_GE(purity(beyond.mask, beyond_truth, FieldColor::Pink), 0.94) << beyond.message;
    const auto [far, far_truth] = look(1.5 * closed_form_mm, side);
    ASSERT_TRUE(far.ok() && far.anchored) << far.message;
    EXPECT_GE(purity(far.mask, far_truth, FieldColor::Pink), 0.99) << far.message;
  }
}

TEST(ExtractSamples, LinesTooThinForThePoseErrorsMarginAreFoundByTheKnownCarpet) {
  // 100 mm of position error moves a line 0.5-1 m ahead by more than its width; the margin would erase it. With
  // the carpet known, the pixels near the predicted lines that are not carpet are the lines.
  const color::ColorMap knows_green = test::map_knowing({FieldColor::Green});
  const Shot shot({-900, 0, 0}, {0, -0.4}, 5);
  std::size_t found = 0;
  for (const world::Pose2D& error : pose_errors()) {
    const ExtractionResult result = extract_color_samples(shot.field, kErs7, shot.believed(error, kUncertain),
                                                          shot.frame, FieldColor::White, &knows_green);
    if (!result.ok()) continue;
    // The test map's carpet is its nominal color and noise alone; the noise's tail it leaves unclassified is the
    // up to 2% that is not line.
    EXPECT_GE(purity(result.mask, shot.truth, FieldColor::White), 0.98) << result.message;
    found += result.found_by_carpet;
  }
  EXPECT_EQ(found, pose_errors().size());
  // Without the carpet known nothing locates them, and the margin leaves too little.
  const ExtractionResult unknown_carpet = extract_color_samples(shot.field, kErs7, shot.believed(pose_errors()[0], kUncertain),
                                                                shot.frame, FieldColor::White, nullptr);
  EXPECT_FALSE(unknown_carpet.ok()) << unknown_carpet.message;
}

TEST(ExtractSamples, PixelsOfAKnownColorAreNeverSamples) {
  // Without anchoring (disabled) and a pose error that slides the pink prediction onto the yellow band,
  // the known yellow pixels are left out.
  const Shot shot(kNearBeacon, {}, 5);
  const color::ColorMap knows_yellow = test::map_knowing({FieldColor::Yellow});
  ExtractionOptions no_anchor;
  no_anchor.min_anchor_pixels = 1'000'000;
  no_anchor.max_outlier_share = 0.99;
  no_anchor.max_chroma_sd = 1000;
  const world::Pose2D farther{-90, -130, 0};  // believed farther: the predicted pink band slides down
  const BelievedView believed = shot.believed(farther);
  const ExtractionResult blind = extract_color_samples(shot.field, kErs7, believed, shot.frame, FieldColor::Pink, nullptr, no_anchor);
  const ExtractionResult helped =
      extract_color_samples(shot.field, kErs7, believed, shot.frame, FieldColor::Pink, &knows_yellow, no_anchor);
  ASSERT_TRUE(blind.ok() && helped.ok()) << blind.message << " / " << helped.message;
  // The case does slide onto yellow; the map leaves unknown the 0.5% of yellow pixels beyond its likely mass.
  const double blind_yellow = purity(blind.mask, shot.truth, FieldColor::Yellow);
  EXPECT_GT(blind_yellow, 0.05);
  EXPECT_LT(purity(helped.mask, shot.truth, FieldColor::Yellow), 0.01 * blind_yellow + 0.005);
}

// A map whose yellow reaches far beyond the samples it was fitted on (its Gaussian 40 levels wide in Cb, as a
// histogram blurred for other views of 30 line pixels reached heldout-13's dim goal) calls the whole pink band
// yellow. The band is not where yellow was seen: unlike yellow's samples, it is taken as pink. Had yellow been
// fitted on the band itself, or were its samples not kept, the region would be misplaced as before.
TEST(ExtractSamples, PixelsAKnownColorsMapReachesButItsSamplesDoNotAreSamples) {
  const Shot shot(kNearBeacon, {}, 5);
  const auto& nominal = test::kNominalYcc[color::label_of(FieldColor::Yellow)];
  color::GaussianModel wide_yellow;
  wide_yellow.mean = {double(nominal[0]), double(nominal[1]), double(nominal[2])};
  wide_yellow.covariance = Eigen::Vector3d(30 * 30, 40 * 40, 30 * 30).asDiagonal();
  wide_yellow.sample_count = 1000;
  const color::ColorMap map = color::ColorMap::build({color::kFieldColorNames.begin(), color::kFieldColorNames.end()},
                                                     {{color::label_of(FieldColor::Yellow), wide_yellow}}, {});
  std::vector<cv::Vec3b> yellow_band, pink_band;
  for (int v = 0; v < shot.truth.rows; ++v)
    for (int u = 0; u < shot.truth.cols; ++u) {
      if (shot.truth(v, u) == color::label_of(FieldColor::Yellow)) yellow_band.push_back(shot.frame(v, u));
      if (shot.truth(v, u) == color::label_of(FieldColor::Pink)) pink_band.push_back(shot.frame(v, u));
    }
  ASSERT_GT(yellow_band.size(), 100u);
  ASSERT_GT(pink_band.size(), 100u);
  ExtractionOptions no_anchor;
  no_anchor.min_anchor_pixels = 1'000'000;
  const auto extract_pink = [&](std::span<const cv::Vec3b> yellow_fitted_on) {
    KnownColors known(&map);
    known.fitted_samples[color::label_of(FieldColor::Yellow)] = yellow_fitted_on;
    return extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, FieldColor::Pink, known, no_anchor);
  };

  const ExtractionResult rescued = extract_pink(yellow_band);
  ASSERT_TRUE(rescued.ok()) << rescued.message;
  EXPECT_NE(rescued.message.find("the map calls yellow are unlike its samples"), std::string::npos) << rescued.message;
  EXPECT_GT(purity(rescued.mask, shot.truth, FieldColor::Pink), 0.99);
  for (const std::span<const cv::Vec3b> fitted_on : {std::span<const cv::Vec3b>(pink_band), std::span<const cv::Vec3b>()}) {
    const ExtractionResult misplaced = extract_pink(fitted_on);
    EXPECT_EQ(misplaced.rejection, Rejection::TooSpread) << misplaced.message;
    EXPECT_NE(misplaced.message.find("the region is misplaced"), std::string::npos) << misplaced.message;
  }
}

TEST(ExtractSamples, RejectsAFarAwayObjectAsTooFewPixels) {
  const Shot shot(facing(-2400, -1600, 1350, 1950), {}, 6);  // 5.2 m from the beacon: bands of ~4 px
  const ExtractionResult result = extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, FieldColor::Pink, nullptr);
  EXPECT_EQ(result.rejection, Rejection::TooFewPixels) << result.message;
  EXPECT_GT(result.predicted_pixels, 0u);
}

TEST(ExtractSamples, RejectsABeaconBehindAnotherObjectAsOccluded) {
  world::FieldStructure field = autocolor::test::legged_league_field();
  world::FieldObject robot;  // another robot standing half a metre in front of the beacon
  robot.id = "robot";
  robot.kind = world::ObjectKind::Robot;
  robot.position = {1150, 1660};
  robot.width_mm = 90, robot.depth_mm = 200, robot.height_mm = 450;
  robot.facing_rad = kNearBeacon.theta;
  robot.is_landmark = false;
  field.objects.push_back(robot);
  const Shot shot(kNearBeacon, {}, 7, field);
  const ExtractionResult result = extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, FieldColor::Pink, nullptr);
  EXPECT_EQ(result.rejection, Rejection::Occluded) << result.message;
  EXPECT_GT(result.occluded_share, 0.35);
}

TEST(ExtractSamples, RejectsAnUnknownOccluderAsTooSpread) {
  Shot shot(kNearBeacon, {}, 8);
  // Something the structure does not know covers the left half of the pink band.
  const ExtractionResult clean = extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, FieldColor::Pink, nullptr);
  ASSERT_TRUE(clean.ok()) << clean.message;
  const cv::Rect box = cv::boundingRect(clean.mask);
  shot.frame(cv::Rect(box.x, box.y, box.width * 4 / 10, box.height)).setTo(cv::Vec3b(60, 140, 120));
  const ExtractionResult result = extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, FieldColor::Pink, nullptr);
  EXPECT_EQ(result.rejection, Rejection::TooSpread) << result.message;
}

TEST(ExtractSamples, NothingOfTheColorInViewIsNotInView) {
  const Shot shot({0, 0, 0}, {}, 9);  // the beacons stand 55° or more to the side
  const ExtractionResult result = extract_color_samples(shot.field, kErs7, shot.believed(), shot.frame, FieldColor::Pink, nullptr);
  EXPECT_EQ(result.rejection, Rejection::NotInView) << result.message;
  EXPECT_EQ(name_of(result.rejection), "not_in_view");
}

// From behind the centre looking at the +y side both of its beacons are in view, 3.4 m away: one result for each
// pink band, both too small, and the single extraction is the rejection of the larger silhouette. Near one
// beacon, the one band in view is the extraction.
TEST(ExtractSamples, EachSurfaceInViewIsSampledAndTheSingleExtractionIsTheBestOfThem) {
  const Shot far(facing(0, -1400, 0, 1950), {}, 9);
  const FieldColor pink[] = {FieldColor::Pink};
  const std::vector<ExtractionResult> each =
      extract_each_surface(far.field, kErs7, far.believed(), far.frame, pink, nullptr).front();
  ASSERT_EQ(each.size(), 2u);
  EXPECT_NE(each[0].surface.object, each[1].surface.object);
  for (const ExtractionResult& result : each) EXPECT_EQ(result.rejection, Rejection::TooFewPixels) << result.message;
  const ExtractionResult& larger = each[0].silhouette_pixels >= each[1].silhouette_pixels ? each[0] : each[1];
  const ExtractionResult single = extract_color_samples(far.field, kErs7, far.believed(), far.frame, FieldColor::Pink, nullptr);
  EXPECT_EQ(single.surface.object, larger.surface.object);
  EXPECT_EQ(single.rejection, larger.rejection);

  const Shot near(kNearBeacon, {}, 9);
  const std::vector<ExtractionResult> one =
      extract_each_surface(near.field, kErs7, near.believed(), near.frame, pink, nullptr).front();
  ASSERT_EQ(one.size(), 1u);
  ASSERT_TRUE(one[0].ok()) << one[0].message;
  EXPECT_EQ(extract_color_samples(near.field, kErs7, near.believed(), near.frame, FieldColor::Pink, nullptr).samples.size(),
            one[0].samples.size());
}

}  // namespace
}  // namespace autocolor::learning

