#include "core/planning/motion_error_model.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/planning/synthetic_moves.hpp"

namespace autocolor::planning {
namespace {

constexpr double kNoise = 0.10;  // relative measurement noise of the synthetic errors

const MotionErrorModel& trained_model() {
  static const MotionErrorModel model = MotionErrorModel::train(test::synthetic_moves(2000, kNoise, 1));
  return model;
}

TEST(MotionErrorModel, LearnsTheSyntheticErrorWithinTheNoise) {
  // Against the noise-free truth on held-out moves, the net must be closer than one noisy measurement is
  // (RMS of the noise = 10% of the truth): a model worse than that has not learned the function.
  const std::vector<MoveSample> held_out = test::synthetic_moves(500, 0.0, 2);
  const MemErrorSummary summary = evaluate(trained_model(), held_out);
  EXPECT_LT(summary.rms.x_mm, kNoise * summary.mean_measured.x_mm);
  EXPECT_LT(summary.rms.y_mm, kNoise * summary.mean_measured.y_mm);
  EXPECT_LT(summary.rms.theta_rad, kNoise * summary.mean_measured.theta_rad);
}

TEST(MotionErrorModel, ErrorGrowsWithDistanceAndWithFewerColorsKnown) {
  const MotionErrorModel& model = trained_model();
  const ColorSet all{FieldColor::Pink, FieldColor::Yellow, FieldColor::Blue, FieldColor::Green, FieldColor::White};
  const world::Pose2D near{500, 0, 0}, far{2500, 0, 0};
  EXPECT_LT(model.predict(near, all).x_mm, model.predict(far, all).x_mm);
  EXPECT_LT(model.predict(far, all).x_mm, model.predict(far, kKnownBeforeMoving).x_mm);
  // The synthetic truth's ratio for 3 unknown colors against none is 1.75; with each prediction within the
  // noise's 10%, the ratio lies within [1.75 · 0.9 / 1.1, 1.75 · 1.1 / 0.9].
  const double ratio = model.predict(far, kKnownBeforeMoving).x_mm / model.predict(far, all).x_mm;
  EXPECT_GT(ratio, 1.75 * 0.9 / 1.1);
  EXPECT_LT(ratio, 1.75 * 1.1 / 0.9);
}

TEST(MotionErrorModel, FastForwardPassMatchesOpenCv) {
  const MotionErrorModel& model = trained_model();
  for (const MoveSample& move : test::synthetic_moves(50, 0.0, 3)) {
    const PoseError fast = model.predict(move.delta, move.known);
    const PoseError reference = model.predict_with_opencv(move.delta, move.known);
    EXPECT_NEAR(fast.x_mm, reference.x_mm, 1e-9 * (1 + reference.x_mm));
    EXPECT_NEAR(fast.y_mm, reference.y_mm, 1e-9 * (1 + reference.y_mm));
    EXPECT_NEAR(fast.theta_rad, reference.theta_rad, 1e-9);
  }
}

TEST(MotionErrorModel, WriteReadRoundTripIsBitExact) {
  const MotionErrorModel& model = trained_model();
  const std::string bytes = model.write();
  const MotionErrorModel restored = MotionErrorModel::read(bytes);
  EXPECT_EQ(restored.write(), bytes);
  for (const MoveSample& move : test::synthetic_moves(50, 0.0, 4)) {
    const PoseError a = model.predict(move.delta, move.known), b = restored.predict(move.delta, move.known);
    EXPECT_EQ(a.x_mm, b.x_mm);
    EXPECT_EQ(a.y_mm, b.y_mm);
    EXPECT_EQ(a.theta_rad, b.theta_rad);
  }
}

TEST(MotionErrorModel, TrainingIsDeterministic) {
  const std::vector<MoveSample> moves = test::synthetic_moves(300, kNoise, 5);
  EXPECT_EQ(MotionErrorModel::train(moves).write(), MotionErrorModel::train(moves).write());
}

TEST(MotionErrorModel, RejectsBadBytesAndTooFewSamples) {
  EXPECT_THROW(MotionErrorModel::read("not yaml at all: ["), MotionErrorModelError);
  EXPECT_THAT([] { MotionErrorModel::read("%YAML:1.0\n---\nformat: something-else\n"); },
              testing::ThrowsMessage<MotionErrorModelError>(testing::HasSubstr("format")));
  EXPECT_THAT([] { MotionErrorModel::train(test::synthetic_moves(5, 0, 1)); },
              testing::ThrowsMessage<MotionErrorModelError>(testing::HasSubstr("at least 10")));
}

}  // namespace
}  // namespace autocolor::planning
