// Against the simulated ERS-7 on heldout-5, where every target color has a look-alike beside it: the yellow
// goal's own blob runs on into the brown cardboard box behind it, whose chroma points the same way.

#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/learning/gaze.hpp"
#include "core/learning/learning_session.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "tests/learning/simulated_scenes.hpp"
#include "tests/learning/synthetic_frames.hpp"

namespace autocolor::learning {
namespace {

TEST(TouchingLookAlike, TheGoalsOwnBlobKeepsThePredictedSizeAndLeavesTheBoxBehindIt) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-5.json");
  // Where five of Table I's global plans looked for yellow (the tenth session's run, all five rejected then).
  const world::Pose2D looks[] = {{-577, -1468, 0},
                                 {1785, 439, world::deg_to_rad(-58)},
                                 {1802, 1492, world::deg_to_rad(-88)},
                                 {2399, 323, world::deg_to_rad(-90)},
                                 {614, 914, world::deg_to_rad(-64)}};
  const SessionResult scanned = test::start_scan(scene, 0);
  std::mt19937_64 rng(3);
  ASSERT_TRUE(scanned.colors.knows(FieldColor::Green) && scanned.colors.knows(FieldColor::White));

  ExtractionOptions unbounded;
  unbounded.min_own_blob_scale_error = std::numeric_limits<double>::infinity();
  sim::FrameSimulator simulator(scene);
  sim::SimulatedFrame frame;
  const PoseUncertainty sigma{30, world::deg_to_rad(1.5)};
  for (const world::Pose2D& body : looks) {
    const auto gaze = choose_gaze(scene.field, simulator.intrinsics(), {}, body, sigma, FieldColor::Yellow,
                                  scanned.colors, {});
    ASSERT_TRUE(gaze);
    simulator.render(world::camera_pose(body, gaze->head), scene.lighting.at(0), rng, frame);
    const BelievedView view{body, gaze->head, sigma, {}};
    const ExtractionResult bounded_result = extract_color_samples(scene.field, simulator.intrinsics(), view, frame.image,
                                                                  FieldColor::Yellow, scanned.colors.map());
    ASSERT_TRUE(bounded_result.ok()) << bounded_result.message;
    EXPECT_TRUE(bounded_result.blob_registered) << bounded_result.message;
    EXPECT_GE(bounded_result.samples.size(), 300u) << bounded_result.message;
    EXPECT_GE(test::purity(bounded_result.mask, frame.labels, FieldColor::Yellow), 0.99) << bounded_result.message;

    // Stretched to the blob, the region takes in the box (27-47% of it outliers): what the bound prevents.
    const ExtractionResult stretched = extract_color_samples(scene.field, simulator.intrinsics(), view, frame.image,
                                                             FieldColor::Yellow, scanned.colors.map(), unbounded);
    EXPECT_EQ(stretched.rejection, Rejection::TooSpread) << stretched.message;
    EXPECT_LT(test::purity(stretched.mask, frame.labels, FieldColor::Yellow), 0.8) << stretched.message;
  }
}

}  // namespace
}  // namespace autocolor::learning
