#include "core/localization/particle_filter.hpp"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/localization/simulated_walk.hpp"
#include "tests/support/label_scene.hpp"
#include "tests/support/pose_matchers.hpp"

namespace autocolor::localization {
namespace {

using test::landmark_positions;

const std::vector<Eigen::Vector2d> kLandmarks = landmark_positions(autocolor::test::legged_league_field());
// A loop over the field visiting both halves.
const std::vector<Eigen::Vector2d> kRoute = {{1500, 800}, {1500, -900}, {-1200, -900}, {-1500, 900}, {0, 0}};

struct TrackError {
  double mean_position_mm = 0, max_position_mm = 0, mean_heading_rad = 0, max_heading_rad = 0;
};

TrackError follow(ParticleFilter& filter, const std::vector<test::Step>& steps, const test::ObservationModel& model,
                  std::mt19937_64& world_rng, std::mt19937_64& filter_rng, std::size_t skip_first = 0) {
  TrackError error;
  std::size_t counted = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    filter.predict(steps[k].odometry, filter_rng);
    const auto seen = test::observe(kLandmarks, steps[k].truth_after, steps[k].pan, model, world_rng);
    filter.update(seen, filter_rng);
    if (k < skip_first) continue;
    const world::Pose2D estimate = filter.estimate().mean;
    const double position = std::hypot(estimate.x - steps[k].truth_after.x, estimate.y - steps[k].truth_after.y);
    const double heading = std::abs(world::normalize_angle(estimate.theta - steps[k].truth_after.theta));
    error.mean_position_mm += position;
    error.mean_heading_rad += heading;
    error.max_position_mm = std::max(error.max_position_mm, position);
    error.max_heading_rad = std::max(error.max_heading_rad, heading);
    ++counted;
  }
  error.mean_position_mm /= static_cast<double>(counted);
  error.mean_heading_rad /= static_cast<double>(counted);
  return error;
}

TEST(ParticleFilter, TracksAScriptedWalkFromAKnownStart) {
  std::mt19937_64 world_rng(1), filter_rng(2);
  const world::Pose2D start{-2000, 0, 0};
  const auto steps = test::scripted_walk(start, kRoute, world_rng);
  ParticleFilter filter;
  filter.reset(start, {50, 50, 0.05}, filter_rng);
  const TrackError error = follow(filter, steps, {}, world_rng, filter_rng);
  std::printf("walk of %zu frames: position mean %.0f max %.0f mm, heading mean %.1f max %.1f deg\n", steps.size(),
              error.mean_position_mm, error.max_position_mm, world::rad_to_deg(error.mean_heading_rad),
              world::rad_to_deg(error.max_heading_rad));
  // With 5% range noise at 1–4 m a single fix is good to ≈100–200 mm; the filter must do at least as well on
  // average and never drift farther than a beacon's spacing would let it.
  EXPECT_LT(error.mean_position_mm, 50);
  EXPECT_LT(error.max_position_mm, 200);
  EXPECT_LT(error.mean_heading_rad, world::deg_to_rad(2));
  EXPECT_LT(error.max_heading_rad, world::deg_to_rad(8));
}

TEST(ParticleFilter, FindsItselfFromAUniformStart) {
  std::mt19937_64 world_rng(3), filter_rng(4);
  const world::Pose2D start{800, -600, 2.0};
  const auto steps = test::scripted_walk(start, kRoute, world_rng);
  ParticleFilter filter;
  filter.reset_uniform(filter_rng);
  const TrackError error = follow(filter, steps, {}, world_rng, filter_rng, 150);
  std::printf("global localization, after 150 frames: position mean %.0f max %.0f mm\n", error.mean_position_mm,
              error.max_position_mm);
  // Measured over seeds: mean 13–38 mm, max 33–283 mm (a frame seeing one far landmark).
  EXPECT_LT(error.mean_position_mm, 80);
  EXPECT_LT(error.max_position_mm, 400);
}

TEST(ParticleFilter, RecoversFromKidnappingWithinStatedFrames) {
  // After 300 frames of tracking the robot is carried 2.4 m away and turned; it walks on from there. Recovered =
  // back within 250 mm and 10° and staying there.
  constexpr int kRecoveryFrameLimit = 90;  // 3 s at 30 Hz: one head sweep (measured: 41–43)
  constexpr std::size_t kKidnapAt = 300;
  int worst = 0;
  for (std::uint64_t seed = 10; seed < 15; ++seed) {
    std::mt19937_64 world_rng(seed), filter_rng(seed + 100);
    const world::Pose2D start{-2000, 0, 0};
    auto steps = test::scripted_walk(start, kRoute, world_rng);
    steps.resize(kKidnapAt);
    const world::Pose2D carried_to{1000, -800, 2.5};
    const auto after = test::scripted_walk(carried_to, {{-1000, -500}, {0, 1000}}, world_rng);
    steps.insert(steps.end(), after.begin(), after.end());
    ASSERT_GT(steps.size(), kKidnapAt + kRecoveryFrameLimit + 30);
    ParticleFilter filter;
    filter.reset(start, {50, 50, 0.05}, filter_rng);
    int recovered_after = -1;
    for (std::size_t k = 0; k < kKidnapAt + kRecoveryFrameLimit + 30; ++k) {
      filter.predict(steps[k].odometry, filter_rng);
      filter.update(test::observe(kLandmarks, steps[k].truth_after, steps[k].pan, {}, world_rng), filter_rng);
      if (k < kKidnapAt) continue;
      const world::Pose2D estimate = filter.estimate().mean;
      const bool close = std::hypot(estimate.x - steps[k].truth_after.x, estimate.y - steps[k].truth_after.y) < 250 &&
                         std::abs(world::normalize_angle(estimate.theta - steps[k].truth_after.theta)) < 0.17;
      if (close && recovered_after < 0) recovered_after = static_cast<int>(k - kKidnapAt);
      if (!close) recovered_after = -1;
    }
    std::printf("seed %llu: recovered %d frames after the kidnapping\n", static_cast<unsigned long long>(seed),
                recovered_after);
    ASSERT_GE(recovered_after, 0) << "seed " << seed;
    worst = std::max(worst, recovered_after);
  }
  EXPECT_LE(worst, kRecoveryFrameLimit);
}

TEST(ParticleFilter, SameSeedSameTrack) {
  auto run = [] {
    std::mt19937_64 world_rng(7), filter_rng(8);
    const auto steps = test::scripted_walk({0, 0, 0}, {{1000, 500}}, world_rng);
    ParticleFilter filter;
    filter.reset({0, 0, 0}, {50, 50, 0.05}, filter_rng);
    std::vector<double> track;
    for (const auto& step : steps) {
      filter.predict(step.odometry, filter_rng);
      filter.update(test::observe(kLandmarks, step.truth_after, step.pan, {}, world_rng), filter_rng);
      const auto e = filter.estimate().mean;
      track.insert(track.end(), {e.x, e.y, e.theta});
    }
    return track;
  };
  EXPECT_EQ(run(), run());
}

TEST(ParticleFilter, EstimateCovarianceMatchesTheSpreadItWasGiven) {
  ParticleFilterOptions options;
  options.particle_count = 4000;
  ParticleFilter filter(options);
  std::mt19937_64 rng(9);
  // Heading near ±π checks the circular mean.
  filter.reset({100, -200, std::numbers::pi - 0.02}, {80, 40, 0.1}, rng);
  const PoseEstimate estimate = filter.estimate();
  // Standard errors of 4000 samples: mean sd/√n (≈1.3 mm), variance ≈ √(2/n) ≈ 2.2% relative.
  EXPECT_THAT(estimate.mean, autocolor::test::PoseNear(world::Pose2D{100, -200, std::numbers::pi - 0.02}, 6, 0.01));
  EXPECT_NEAR(std::sqrt(estimate.covariance(0, 0)), 80, 80 * 0.05);
  EXPECT_NEAR(std::sqrt(estimate.covariance(1, 1)), 40, 40 * 0.05);
  EXPECT_NEAR(std::sqrt(estimate.covariance(2, 2)), 0.1, 0.1 * 0.05);
  EXPECT_NEAR(estimate.covariance(0, 1), 0, 80 * 40 * 0.1);
}

TEST(ParticleFilter, OneObservationPullsParticlesOntoItsRangeCircle) {
  // Particles spread far wider than the sensor's sd (a nearly flat prior), one landmark seen at 2 m and no
  // outliers: the weighted mean range to it is the observed range, up to the circle's area bias σ²/r (31 mm)
  // and the Monte Carlo error of the ≈400 particles in the band (σ/√400 ≈ 13 mm).
  ParticleFilterOptions options;
  options.particle_count = 4000;
  options.sensor.outlier_share = 0;
  ParticleFilter filter(options);
  std::mt19937_64 rng(12);
  filter.reset({0, 0, 0}, {2000, 2000, 0.5}, rng);
  const LandmarkObservation seen{{1350, 1950}, 2000, 0.9};
  filter.update(std::span(&seen, 1), rng);
  double mean_range = 0, total = 0;
  for (std::size_t i = 0; i < filter.size(); ++i) {
    const auto p = filter.particle(i);
    mean_range += filter.weight(i) * std::hypot(1350 - p.x, 1950 - p.y);
    total += filter.weight(i);
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
  const double sd = filter.options().sensor.range_floor_mm + filter.options().sensor.range_relative * 2000;
  EXPECT_NEAR(mean_range / total, 2000 + sd * sd / 2000, 0.2 * sd);
}

TEST(ParticleFilter, RejectsUnusableOptionsWithAReason) {
  ParticleFilterOptions options;
  options.fast_rate = 0.01;
  std::string error;
  EXPECT_FALSE(options.is_valid(&error));
  EXPECT_THAT(error, testing::HasSubstr("fast_rate"));
  EXPECT_THROW(ParticleFilter{options}, std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::localization
