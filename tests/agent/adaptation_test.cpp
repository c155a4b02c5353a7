// Algorithm 1 in the agent, on hand-made frames: a pink band on green, its labels from the adapter's own map,
// its eq.-4 coverage counted from those labels, as the vision pipeline would.
#include "core/agent/illumination_adapter.hpp"

#include <cmath>
#include <algorithm>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/illumination/model_merge.hpp"
#include "core/illumination/rg_histogram.hpp"

namespace autocolor::agent {
namespace {

using color::FieldColor;

constexpr int kWidth = 80, kHeight = 60;
const cv::Rect kBand(30, 20, 20, 20);

color::GaussianModel gaussian(double y, double cb, double cr, double sd) {
  color::GaussianModel model;
  model.mean = {y, cb, cr};
  model.covariance = Eigen::Matrix3d::Identity() * sd * sd;
  model.sample_count = 1000;
  return model;
}

color::ColorMap two_color_map(const Eigen::Vector3d& pink, const Eigen::Vector3d& green) {
  std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  std::vector<color::LabelledModel> models = {
      {color::label_of(FieldColor::Green), gaussian(green.x(), green.y(), green.z(), 6)},
      {color::label_of(FieldColor::Pink), gaussian(pink.x(), pink.y(), pink.z(), 6)}};
  return color::ColorMap::build(std::move(names), std::move(models), {});
}

// Green everywhere, pink in the band, both with noise of 4 levels.
color::YccImage paint(const Eigen::Vector3d& pink, const Eigen::Vector3d& green, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, 4);
  color::YccImage frame(kHeight, kWidth);
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      const Eigen::Vector3d& base = kBand.contains({u, v}) ? pink : green;
      for (int c = 0; c < 3; ++c)
        frame(v, u)[c] = static_cast<unsigned char>(std::clamp(std::lround(base[c] + noise(rng)), 0L, 255L));
    }
  return frame;
}

// One pink beacon band over the band's box, its coverage counted from `labels` (eq. 4).
vision::FrameObjects pink_detection(const color::LabelImage& labels) {
  vision::FrameObjects objects;
  vision::Detection detection;
  detection.object_index = 0;
  detection.box = kBand;
  detection.band_count = 1;
  detection.bands[0].color = FieldColor::Pink;
  detection.bands[0].box = kBand;
  detection.bands[0].counted_pixels = kBand.area();
  detection.bands[0].color_pixels = cv::countNonZero(labels(kBand) == color::label_of(FieldColor::Pink));
  objects.detections.push_back(detection);
  return objects;
}

const Eigen::Vector3d kPink{150, 140, 190}, kGreen{100, 110, 90};

IlluminationAdapterOptions minor_only() {
  IlluminationAdapterOptions options;
  options.mode = AdaptMode::Minor;
  return options;
}

KnownIllumination known_illumination(const std::string& name, const Eigen::Vector3d& pink,
                                     const Eigen::Vector3d& green, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<illumination::RgPdf> pdfs;
  for (int i = 0; i < 40; ++i) pdfs.push_back(illumination::rg_histogram(paint(pink, green, rng)).pdf());
  return {name, two_color_map(pink, green), illumination::IlluminationModel(std::move(pdfs))};
}

// Runs `frames` frames of the band's pink moving linearly from `from` to `to`; returns the last frame's
// share of band pixels labelled pink.
double run_drift(IlluminationAdapter& adapter, const Eigen::Vector3d& from, const Eigen::Vector3d& to, int frames,
                 std::mt19937_64& rng, int* minor_updates = nullptr) {
  double last_share = 0;
  for (int i = 0; i < frames; ++i) {
    const double s = frames > 1 ? static_cast<double>(i) / (frames - 1) : 1.0;
    const color::YccImage frame = paint(from + s * (to - from), kGreen, rng);
    const color::LabelImage labels = adapter.map().apply(frame);
    const vision::FrameObjects objects = pink_detection(labels);
    last_share = objects.detections[0].bands[0].ratio();
    const AdaptationStep step = adapter.observe(frame, labels, objects, i / 30.0);
    if (minor_updates)
      for (const AdaptationEvent& event : step.events) *minor_updates += event.kind == AdaptationEventKind::kMinorUpdate;
  }
  return last_share;
}

TEST(AdaptMode, NamesRoundTrip) {
  for (AdaptMode mode : {AdaptMode::None, AdaptMode::Minor, AdaptMode::Major, AdaptMode::Both})
    EXPECT_EQ(adapt_mode_from_name(adapt_mode_name(mode)), mode);
  EXPECT_FALSE(adapt_mode_from_name("all").has_value());
  EXPECT_TRUE(adapts_minor(AdaptMode::Both) && adapts_major(AdaptMode::Both));
  EXPECT_FALSE(adapts_minor(AdaptMode::Major) || adapts_major(AdaptMode::Minor));
}

TEST(InnerRegion, ShrinksByTheMarginAndStaysInTheImage) {
  EXPECT_EQ(inner_region({10, 10, 20, 10}, 0.2, {100, 100}), cv::Rect(14, 12, 12, 6));
  EXPECT_EQ(inner_region({95, 0, 10, 3}, 0.2, {100, 100}), cv::Rect(97, 0, 3, 3));
  EXPECT_EQ(inner_region({5, 5, 1, 1}, 0.4, {100, 100}).area(), 1);
}

// Eq. 4 with N = 15: a change needs more than 60% (10 or more) of the last 15 sightings below the threshold.
TEST(MinorChangeDetector, TriggersOnMoreThanSixtyPercentOfTheWindow) {
  MinorChangeOptions options;
  options.window_frames = 15;
  options.reference_frames = 10;
  options.min_samples = 10;
  MinorChangeDetector detector(options);
  color::YccImage frame(kHeight, kWidth, cv::Vec3b(150, 140, 190));
  color::LabelImage labels(kHeight, kWidth, color::label_of(FieldColor::Pink));
  const auto observe_ratio = [&](double ratio) {
    vision::FrameObjects objects = pink_detection(labels);
    objects.detections[0].bands[0].color_pixels = static_cast<int>(std::lround(ratio * kBand.area()));
    return detector.observe(frame, labels, objects).size();
  };
  for (int i = 0; i < 10; ++i) EXPECT_EQ(observe_ratio(0.8), 0u);  // the reference: 0.8
  // 6 sightings at the reference, then 9 below (0.6 < 0.85 · 0.8): exactly 60% is not a change.
  for (int i = 0; i < 6; ++i) EXPECT_EQ(observe_ratio(0.8), 0u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(observe_ratio(0.6), 0u);
  EXPECT_EQ(detector.state(FieldColor::Pink).frames_below, 9);
  EXPECT_EQ(observe_ratio(0.6), 1u);  // 10 of 15
  // 0.69 is above 0.85 · 0.8 = 0.68: not below.
  detector.consume(FieldColor::Pink);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(observe_ratio(0.69), 0u);
  EXPECT_EQ(detector.state(FieldColor::Pink).frames_below, 0);
}

TEST(MinorChangeDetector, CollectsOnlyTheColorsAndUnknownPixelsOfTheInnerRegion) {
  MinorChangeOptions options;
  options.reference_frames = 1;
  options.region_margin = 0.25;
  MinorChangeDetector detector(options);
  color::YccImage frame(kHeight, kWidth, cv::Vec3b(10, 20, 30));
  color::LabelImage labels(kHeight, kWidth, color::label_of(FieldColor::Green));
  const cv::Rect inner = inner_region(kBand, 0.25, frame.size());  // 10 × 10
  labels(inner).setTo(color::label_of(FieldColor::Pink));
  frame(inner).setTo(cv::Vec3b(150, 140, 190));
  // One row of the inner region unknown (counted), one row yellow (left out).
  labels(cv::Rect(inner.x, inner.y, inner.width, 1)).setTo(color::kUnknownLabel);
  labels(cv::Rect(inner.x, inner.y + 1, inner.width, 1)).setTo(color::label_of(FieldColor::Yellow));
  const vision::FrameObjects objects = pink_detection(labels);
  detector.observe(frame, labels, objects);  // the reference
  detector.observe(frame, labels, objects);
  const auto samples = detector.samples(FieldColor::Pink);
  EXPECT_EQ(samples.size(), static_cast<std::size_t>(inner.area() - inner.width));
  for (const cv::Vec3b& pixel : samples) EXPECT_EQ(pixel, cv::Vec3b(150, 140, 190));
}

// The closed loop: the band's pink darkens and shifts by 40 levels over 20 s. Without minor updates the map
// loses it; with them it follows, and each update is an eq.-5 merge of the old model with the new pixels.
TEST(IlluminationAdapter, MinorUpdatesFollowASlowDrift) {
  const Eigen::Vector3d drifted = kPink + Eigen::Vector3d(-40, 8, -12);
  std::mt19937_64 rng(3);
  IlluminationAdapterOptions none = minor_only();
  none.mode = AdaptMode::None;
  IlluminationAdapter fixed({known_illumination("A", kPink, kGreen, 1)}, 0, none);
  EXPECT_LT(run_drift(fixed, kPink, drifted, 600, rng), 0.05);

  IlluminationAdapter adapter({known_illumination("A", kPink, kGreen, 1)}, 0, minor_only());
  int updates = 0;
  EXPECT_GT(run_drift(adapter, kPink, drifted, 600, rng, &updates), 0.9);
  EXPECT_GE(updates, 1);
  EXPECT_EQ(adapter.minor_updates(), static_cast<std::size_t>(updates));
  ASSERT_NE(adapter.tracked(), nullptr);  // Ê revised: the 40 learned pdfs plus one per update
  EXPECT_EQ(adapter.tracked()->histograms().size(), 40u + static_cast<std::size_t>(updates));
  EXPECT_EQ(adapter.known().size(), 1u);
  // The known illumination's own map is untouched: the revisions belong to Ê.
  const auto& models = adapter.known()[0].map.models();
  const auto pink = std::find_if(models.begin(), models.end(),
                                 [](const auto& m) { return m.label == color::label_of(FieldColor::Pink); });
  EXPECT_NEAR((std::get<color::GaussianModel>(pink->model).mean - kPink).norm(), 0, 1e-12);
}

TEST(IlluminationAdapter, Equation5CovarianceIsTheKalmanUpdate) {
  IlluminationAdapterOptions options = minor_only();
  options.gaussian_covariance = GaussianMergeCovariance::kEquation5;
  options.minor.reference_frames = 5;
  IlluminationAdapter adapter({known_illumination("A", kPink, kGreen, 1)}, 0, options);
  const color::GaussianModel old_pink = gaussian(kPink.x(), kPink.y(), kPink.z(), 6);
  std::mt19937_64 rng(4);
  const Eigen::Vector3d shifted = kPink + Eigen::Vector3d(-24, 0, 0);  // half out of the likely region
  for (int i = 0; i < 5; ++i) {  // the reference under the learned light
    const color::YccImage frame = paint(kPink, kGreen, rng);
    const color::LabelImage labels = adapter.map().apply(frame);
    adapter.observe(frame, labels, pink_detection(labels), i / 30.0);
  }
  // Collect what the detector collects until the first update, then compare with eq. 5 on those pixels.
  for (int i = 0; i < 100 && adapter.minor_updates() == 0; ++i) {
    const color::YccImage frame = paint(shifted, kGreen, rng);
    const color::LabelImage labels = adapter.map().apply(frame);
    const vision::FrameObjects objects = pink_detection(labels);
    MinorChangeDetector shadow = adapter.minor_detector();
    shadow.observe(frame, labels, objects);
    const std::vector<cv::Vec3b> samples(shadow.samples(FieldColor::Pink).begin(),
                                         shadow.samples(FieldColor::Pink).end());
    adapter.observe(frame, labels, objects, (5 + i) / 30.0);
    if (adapter.minor_updates() == 0) continue;
    const color::GaussianModel expected = illumination::merge_gaussian(old_pink, color::fit_gaussian(samples));
    const auto& models = adapter.map().models();
    const auto pink = std::find_if(models.begin(), models.end(),
                                   [](const auto& m) { return m.label == color::label_of(FieldColor::Pink); });
    const auto& merged = std::get<color::GaussianModel>(pink->model);
    EXPECT_LT((merged.mean - expected.mean).norm(), 1e-9);
    EXPECT_LT((merged.covariance - expected.covariance).norm(), 1e-9);
  }
  EXPECT_EQ(adapter.minor_updates(), 1u);
}

class CountingLearner final : public IlluminationLearner {
 public:
  explicit CountingLearner(KnownIllumination learned) : learned_(std::move(learned)) {}
  std::optional<KnownIllumination> learn_new_illumination(double time_s, std::size_t index) override {
    ++calls;
    last_time_s = time_s;
    last_index = index;
    return learned_;
  }
  int calls = 0;
  double last_time_s = 0;
  std::size_t last_index = 0;

 private:
  KnownIllumination learned_;
};

struct MajorRun {
  std::vector<AdaptationEvent> events;
  int tests = 0;
};

MajorRun run_frames(IlluminationAdapter& adapter, const Eigen::Vector3d& pink, const Eigen::Vector3d& green,
                    double from_s, double seconds, std::mt19937_64& rng) {
  MajorRun run;
  for (int i = 0; i < static_cast<int>(std::lround(seconds * 30)); ++i) {
    const color::YccImage frame = paint(pink, green, rng);
    const color::LabelImage labels = adapter.map().apply(frame);
    const AdaptationStep step = adapter.observe(frame, labels, pink_detection(labels), from_s + i / 30.0);
    run.tests += step.test != nullptr;
    run.events.insert(run.events.end(), step.events.begin(), step.events.end());
  }
  return run;
}

// Lights A and B are known; C is not. The robot switches to B only after two agreeing tests, learns C through
// its learner, then recognises A again.
TEST(IlluminationAdapter, MajorChangesSwitchLearnAndReturn) {
  const Eigen::Vector3d pink_b{120, 110, 210}, green_b{80, 90, 120};    // a warmer light
  const Eigen::Vector3d pink_c{170, 165, 160}, green_c{120, 140, 70};   // a cooler one
  IlluminationAdapterOptions options;
  options.mode = AdaptMode::Major;
  options.confirm_tests = 2;
  CountingLearner learner(known_illumination("C", pink_c, green_c, 3));
  IlluminationAdapter adapter(
      {known_illumination("A", kPink, kGreen, 1), known_illumination("B", pink_b, green_b, 2)}, 0, options, &learner);
  std::mt19937_64 rng(5);

  MajorRun a = run_frames(adapter, kPink, kGreen, 0, 2, rng);
  EXPECT_EQ(a.tests, 4);  // every 0.5 s of robot time
  EXPECT_TRUE(a.events.empty());

  MajorRun b = run_frames(adapter, pink_b, green_b, 2, 2, rng);
  ASSERT_EQ(b.events.size(), 1u);
  EXPECT_EQ(b.events[0].kind, AdaptationEventKind::kSwitch);
  EXPECT_EQ(b.events[0].from, 0u);
  EXPECT_EQ(b.events[0].to, 1u);
  EXPECT_NEAR(b.events[0].time_s, 2.5, 1e-9);  // tests at 2.0 and 2.5 agree: the second acts
  EXPECT_EQ(adapter.current(), 1u);
  EXPECT_TRUE(std::equal(adapter.map().table().begin(), adapter.map().table().end(),
                         adapter.known()[1].map.table().begin()));

  MajorRun c = run_frames(adapter, pink_c, green_c, 4, 2, rng);
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_EQ(c.events[0].kind, AdaptationEventKind::kNewIllumination);
  EXPECT_EQ(c.events[1].kind, AdaptationEventKind::kLearned);
  EXPECT_EQ(learner.calls, 1);
  EXPECT_EQ(learner.last_index, 2u);
  EXPECT_EQ(adapter.known().size(), 3u);
  EXPECT_EQ(adapter.current(), 2u);

  MajorRun back = run_frames(adapter, kPink, kGreen, 6, 2, rng);
  ASSERT_EQ(back.events.size(), 1u);
  EXPECT_EQ(back.events[0].kind, AdaptationEventKind::kSwitch);
  EXPECT_EQ(adapter.current(), 0u);
  EXPECT_EQ(learner.calls, 1);
}

TEST(IlluminationAdapter, ASingleOutlyingTestIsNotAChange) {
  const Eigen::Vector3d pink_b{120, 110, 210}, green_b{80, 90, 120};
  IlluminationAdapterOptions options;
  options.mode = AdaptMode::Major;
  options.confirm_tests = 2;
  IlluminationAdapter adapter(
      {known_illumination("A", kPink, kGreen, 1), known_illumination("B", pink_b, green_b, 2)}, 0, options);
  std::mt19937_64 rng(6);
  // One test (at 0.0) sees B, the next (0.5) sees A again.
  EXPECT_TRUE(run_frames(adapter, pink_b, green_b, 0, 0.4, rng).events.empty());
  EXPECT_TRUE(run_frames(adapter, kPink, kGreen, 0.4, 2, rng).events.empty());
  EXPECT_EQ(adapter.current(), 0u);
}

TEST(IlluminationAdapter, WithoutALearnerANewLightIsReportedOnce) {
  const Eigen::Vector3d pink_c{170, 165, 160}, green_c{120, 140, 70};
  IlluminationAdapter adapter({known_illumination("A", kPink, kGreen, 1)}, 0);
  std::mt19937_64 rng(7);
  const MajorRun run = run_frames(adapter, pink_c, green_c, 0, 4, rng);
  ASSERT_EQ(run.events.size(), 2u);
  EXPECT_EQ(run.events[0].kind, AdaptationEventKind::kNewIllumination);
  EXPECT_EQ(run.events[1].kind, AdaptationEventKind::kLearningFailed);
  EXPECT_EQ(adapter.known().size(), 1u);
}

// The robot's look before learning sees the lamp that lights the field: `pink` and `green` paint its two views,
// taken 0.1 and 0.2 s after the confirming test.
class LookingLearner final : public IlluminationLearner {
 public:
  LookingLearner(KnownIllumination learned, const Eigen::Vector3d& pink, const Eigen::Vector3d& green)
      : learned_(std::move(learned)), pink_(pink), green_(green) {}
  std::vector<CameraFrame> confirmation_views(double time_s) override {
    look_times_s.push_back(time_s);
    return {{paint(pink_, green_, rng_), time_s + 0.1, {}, 0}, {paint(pink_, green_, rng_), time_s + 0.2, {}, 1}};
  }
  std::optional<KnownIllumination> learn_new_illumination(double time_s, std::size_t) override {
    learn_times_s.push_back(time_s);
    return learned_;
  }
  std::vector<double> look_times_s, learn_times_s;

 private:
  KnownIllumination learned_;
  Eigen::Vector3d pink_, green_;
  std::mt19937_64 rng_{11};
};

IlluminationAdapterOptions major_only() {
  IlluminationAdapterOptions options;
  options.mode = AdaptMode::Major;
  options.confirm_tests = 2;
  return options;
}

// A close-up: 6 tests (0.0 .. 2.5 s) see C's chromaticities while the lamp is still A's, as a goal filling the
// view does. Every second test confirms (2 agreeing tests), the look beside it is within A's range, and the
// count starts again: 3 looks at 0.5, 1.5, 2.5 s, none learns.
TEST(IlluminationAdapter, ACloseUpUnderTheSameLampIsNotLearned) {
  const Eigen::Vector3d pink_c{170, 165, 160}, green_c{120, 140, 70};
  LookingLearner learner(known_illumination("C", pink_c, green_c, 3), kPink, kGreen);
  IlluminationAdapter adapter({known_illumination("A", kPink, kGreen, 1)}, 0, major_only(), &learner);
  std::mt19937_64 rng(12);
  const MajorRun run = run_frames(adapter, pink_c, green_c, 0, 2.9, rng);
  EXPECT_EQ(run.tests, 6);
  ASSERT_EQ(learner.look_times_s.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(learner.look_times_s[i], 0.5 + 1.0 * static_cast<double>(i), 1e-9);
  ASSERT_EQ(run.events.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(run.events[i].kind, AdaptationEventKind::kNotConfirmed);
    EXPECT_NEAR(run.events[i].time_s, learner.look_times_s[i] + 0.2, 1e-9);  // decided once the look is done
  }
  EXPECT_TRUE(learner.learn_times_s.empty());
  EXPECT_EQ(adapter.known().size(), 1u);
  EXPECT_EQ(adapter.current(), 0u);
}

// A lamp step to C: the tests at 0.0 and 0.5 s agree, the look is out of A's range too, and C is learned at the
// confirming test, decided 0.2 s later when the look is done.
TEST(IlluminationAdapter, ALampStepIsLearnedAtTheConfirmingTest) {
  const Eigen::Vector3d pink_c{170, 165, 160}, green_c{120, 140, 70};
  LookingLearner learner(known_illumination("C", pink_c, green_c, 3), pink_c, green_c);
  IlluminationAdapter adapter({known_illumination("A", kPink, kGreen, 1)}, 0, major_only(), &learner);
  std::mt19937_64 rng(13);
  const MajorRun run = run_frames(adapter, pink_c, green_c, 0, 2, rng);
  ASSERT_EQ(learner.look_times_s.size(), 1u);
  EXPECT_NEAR(learner.look_times_s[0], 0.5, 1e-9);
  ASSERT_EQ(run.events.size(), 2u);
  EXPECT_EQ(run.events[0].kind, AdaptationEventKind::kNewIllumination);
  EXPECT_NEAR(run.events[0].time_s, 0.7, 1e-9);
  EXPECT_EQ(run.events[1].kind, AdaptationEventKind::kLearned);
  ASSERT_EQ(learner.learn_times_s.size(), 1u);
  EXPECT_NEAR(learner.learn_times_s[0], 0.7, 1e-9);
  EXPECT_EQ(adapter.current(), 1u);
}

// The tests see C, which no known light fits; the look sees B, a known one: the robot switches to B.
TEST(IlluminationAdapter, ALookWithinAnotherKnownLightSwitchesToIt) {
  const Eigen::Vector3d pink_b{120, 110, 210}, green_b{80, 90, 120};
  const Eigen::Vector3d pink_c{170, 165, 160}, green_c{120, 140, 70};
  LookingLearner learner(known_illumination("C", pink_c, green_c, 3), pink_b, green_b);
  IlluminationAdapter adapter(
      {known_illumination("A", kPink, kGreen, 1), known_illumination("B", pink_b, green_b, 2)}, 0, major_only(),
      &learner);
  std::mt19937_64 rng(14);
  const MajorRun run = run_frames(adapter, pink_c, green_c, 0, 0.9, rng);
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].kind, AdaptationEventKind::kSwitch);
  EXPECT_EQ(run.events[0].to, 1u);
  EXPECT_NEAR(run.events[0].time_s, 0.7, 1e-9);
  EXPECT_TRUE(learner.learn_times_s.empty());
  EXPECT_EQ(adapter.current(), 1u);
}

TEST(IlluminationAdapter, ModesSwitchTheHalvesOff) {
  const Eigen::Vector3d pink_c{170, 165, 160}, green_c{120, 140, 70};
  IlluminationAdapterOptions options;
  options.mode = AdaptMode::Minor;
  IlluminationAdapter minor({known_illumination("A", kPink, kGreen, 1)}, 0, options);
  std::mt19937_64 rng(8);
  const MajorRun run = run_frames(minor, pink_c, green_c, 0, 3, rng);
  EXPECT_EQ(run.tests, 0);  // no Detect_major
  for (const AdaptationEvent& event : run.events) EXPECT_EQ(event.kind, AdaptationEventKind::kMinorUpdate);

  options.mode = AdaptMode::None;
  IlluminationAdapter none({known_illumination("A", kPink, kGreen, 1)}, 0, options);
  const MajorRun nothing = run_frames(none, pink_c, green_c, 0, 3, rng);
  EXPECT_EQ(nothing.tests, 0);
  EXPECT_TRUE(nothing.events.empty());
}

TEST(IlluminationAdapter, RejectsBadArguments) {
  EXPECT_THROW(IlluminationAdapter({}, 0), std::invalid_argument);
  EXPECT_THROW(IlluminationAdapter({known_illumination("A", kPink, kGreen, 1)}, 1), std::invalid_argument);
  IlluminationAdapterOptions options;
  options.confirm_tests = 0;
  EXPECT_THROW(IlluminationAdapter({known_illumination("A", kPink, kGreen, 1)}, 0, options), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::agent
