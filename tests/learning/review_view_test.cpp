#include "core/learning/review_view.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tests/planning/default_field.hpp"

namespace autocolor::learning {
namespace {

constexpr double kTolerance = 0.5;

// What every candidate would be predicted to give, chosen at random; the candidate's index is its pose's x.
struct RandomScene {
  std::vector<ReviewCandidate> candidates;
  std::vector<std::optional<double>> outcome;  // per candidate: its sight change when it gives enough
};

RandomScene random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> change(0, std::numbers::pi), distance(100, 5000), unit(0, 1);
  const int turns = std::uniform_int_distribution<int>(0, 8)(rng);
  const int around = std::uniform_int_distribution<int>(0, 60)(rng);
  const double gives_enough = unit(rng);
  RandomScene scene;
  for (int i = 0; i < turns + around; ++i) {
    ReviewCandidate candidate{.pose = {static_cast<double>(i), 0, 0}};
    std::optional<double> outcome;
    if (i >= turns) {
      candidate.distance_mm = distance(rng);
      candidate.object = 0;
      // Few distinct changes, as around a field's objects (the same bearings at two ranges).
      candidate.sight_change = std::round(change(rng) * 4) / 4;
      if (unit(rng) < gives_enough) outcome = candidate.sight_change;
    } else if (unit(rng) < gives_enough) {
      outcome = change(rng);
    }
    scene.candidates.push_back(candidate);
    scene.outcome.push_back(outcome);
  }
  return scene;
}

// Every candidate predicted: the most change, then the nearest within the tolerance of it, the first on ties.
std::optional<world::Pose2D> brute_force(const RandomScene& scene) {
  double most_change = -1;
  for (const std::optional<double>& outcome : scene.outcome)
    if (outcome) most_change = std::max(most_change, *outcome);
  const ReviewCandidate* best = nullptr;
  for (std::size_t i = 0; i < scene.candidates.size(); ++i)
    if (scene.outcome[i] && *scene.outcome[i] >= most_change - kTolerance &&
        (!best || scene.candidates[i].distance_mm < best->distance_mm))
      best = &scene.candidates[i];
  if (!best) return std::nullopt;
  return best->pose;
}

TEST(ReviewView, ChoosesWhatPredictingEveryCandidateWouldAndPredictsEachAtMostOnce) {
  std::mt19937_64 rng(11);
  std::size_t predictions = 0, candidates = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const RandomScene scene = random_scene(rng);
    std::vector<int> times(scene.candidates.size());
    const ReviewPrediction predict = [&](const ReviewCandidate& candidate) {
      const std::size_t index = static_cast<std::size_t>(candidate.pose.x);
      ++times[index];
      ++predictions;
      return scene.outcome[index];
    };
    const std::optional<ReviewCandidate> chosen = choose_review_view(scene.candidates, predict, kTolerance);
    const std::optional<world::Pose2D> expected = brute_force(scene);
    ASSERT_EQ(chosen.has_value(), expected.has_value()) << "trial " << trial;
    if (chosen) {
      ASSERT_EQ(chosen->pose.x, expected->x) << "trial " << trial;
      ASSERT_EQ(chosen->sight_change, scene.outcome[static_cast<std::size_t>(expected->x)]) << "trial " << trial;
    }
    for (int count : times) ASSERT_LE(count, 1) << "trial " << trial;
    candidates += scene.candidates.size();
  }
  // The turns are predicted all; of those facing an object, only the ones that can still change the choice.
  EXPECT_LT(static_cast<double>(predictions), 0.5 * static_cast<double>(candidates));
}

TEST(ReviewView, SightChangeIsTheLeastAngleToAnyBearingSeen) {
  const std::vector<double> seen = {0.1, 2.0, -3.0};
  EXPECT_NEAR(sight_change(1.0, seen), 0.9, 1e-12);
  EXPECT_NEAR(sight_change(3.0, seen), 2 * std::numbers::pi - 6.0, 1e-12);  // across +-pi from -3.0
  EXPECT_NEAR(sight_change(0.1, seen), 0, 1e-12);
  EXPECT_THROW(sight_change(0, {}), std::invalid_argument);
}

TEST(ReviewView, CandidatesTurnInPlaceOrFaceAnObjectOfTheColorAtTheReviewsRanges) {
  const world::FieldStructure field = planning::test::default_field();
  const world::Router router(field);
  const ReviewOptions options;
  const world::Pose2D here{300, -200, 0.4};
  const std::vector<double> seen = {1.0, -2.0};
  const std::vector<int> skipped = {0};  // the first pink beacon: learned from
  const std::vector<ReviewCandidate> candidates =
      review_candidates(field, router, here, FieldColor::Pink, skipped, seen, options);
  int turns = 0;
  std::vector<int> around(field.objects.size());
  for (const ReviewCandidate& candidate : candidates) {
    if (candidate.object < 0) {
      EXPECT_EQ(candidate.pose.x, here.x);
      EXPECT_EQ(candidate.pose.y, here.y);
      EXPECT_NEAR(world::normalize_angle(candidate.pose.theta - here.theta), world::normalize_angle(turns * std::numbers::pi / 4), 1e-9);
      EXPECT_FALSE(candidate.sight_change.has_value());
      ++turns;
      continue;
    }
    ++around[static_cast<std::size_t>(candidate.object)];
    const Eigen::Vector2d sight = candidate.pose.position() - field.objects[static_cast<std::size_t>(candidate.object)].position;
    const double range = sight.norm();
    EXPECT_TRUE(std::abs(range - 900) < 1e-6 || std::abs(range - 1300) < 1e-6) << range;
    EXPECT_NEAR(world::normalize_angle(std::atan2(-sight.y(), -sight.x()) - candidate.pose.theta), 0, 1e-9);  // facing it
    const double bearing = std::atan2(sight.y(), sight.x());
    EXPECT_NEAR(*candidate.sight_change, std::min(std::abs(world::normalize_angle(bearing - seen[0])),
                                                  std::abs(world::normalize_angle(bearing - seen[1]))), 1e-9);
    EXPECT_NEAR(candidate.distance_mm, (candidate.pose.position() - here.position()).norm(), 1e-9);
    EXPECT_TRUE(router.can_stand(candidate.pose.position()));
  }
  EXPECT_EQ(turns, options.closing_headings);
  // The other three beacons carry pink; the learned-from one, the goals and the ball are not looked at.
  EXPECT_EQ(around[0], 0);
  for (std::size_t beacon : {1u, 2u, 3u}) EXPECT_GT(around[beacon], 0) << field.objects[beacon].id;
  for (std::size_t other = 4; other < field.objects.size(); ++other) EXPECT_EQ(around[other], 0) << field.objects[other].id;
}

}  // namespace
}  // namespace autocolor::learning
