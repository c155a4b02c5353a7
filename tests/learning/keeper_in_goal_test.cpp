// Against the simulated ERS-7 on heldout-10, where a dark blue keeper stands in the mouth of the yellow goal,
// in the middle of the goal's predicted region and taller in the image than the goal's back: the chroma blob
// at the region's core is the keeper's, a third of the goal's width.

#include <random>

#include <gtest/gtest.h>

#include "core/learning/learning_session.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "tests/learning/simulated_scenes.hpp"
#include "tests/learning/synthetic_frames.hpp"

namespace autocolor::learning {
namespace {

TEST(KeeperInGoal, TheGoalIsNotLearnedFromTheKeeperInItsMouth) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-10.json");
  // Where Table I's heuristic plan from start 4 (seed 1001) looked, and learned the keeper's dark blue as yellow
  // (recall 0): the belief and the head as the session had them.
  const world::Pose2D believed{1470.27, 625.56, -0.012629};
  const world::HeadAngles head{0.076161, -0.089147};
  const PoseUncertainty sigma{40, world::deg_to_rad(2)};
  const SessionResult scanned = test::start_scan(scene, 4);
  std::mt19937_64 rng(3);
  ASSERT_TRUE(scanned.colors.knows(FieldColor::Green) && scanned.colors.knows(FieldColor::White));

  // The body anywhere within the belief's error of it: whether the region's core lands on the keeper turns on
  // a few pixels. No frame may give the goal the keeper's pixels.
  sim::FrameSimulator simulator(scene);
  sim::SimulatedFrame frame;
  int learned = 0;
  for (double dx : {-20.0, 0.0, 20.0})
    for (double dy : {-20.0, 0.0, 20.0})
      for (double dtheta_deg : {-1.5, 0.0, 1.5}) {
        const world::Pose2D truth{believed.x + dx, believed.y + dy, believed.theta + world::deg_to_rad(dtheta_deg)};
        simulator.render(world::camera_pose(truth, head), scene.lighting.at(0), rng, frame);
        const ExtractionResult result = extract_color_samples(scene.field, simulator.intrinsics(),
                                                              {believed, head, sigma, {}}, frame.image,
                                                              FieldColor::Yellow, scanned.colors.map());
        if (!result.ok()) continue;
        ++learned;
        // A few mixed edge pixels at most (98.8% pure at worst). Registered by the keeper's blob, 7 of these
        // frames took the keeper.
        EXPECT_GE(test::purity(result.mask, frame.labels, FieldColor::Yellow), 0.97)
            << "truth (" << truth.x << ", " << truth.y << ", " << dtheta_deg << " deg off): " << result.message;
      }
  // The goal's flanks beside the keeper are learnable from most of them.
  EXPECT_GE(learned, 20);
}

}  // namespace
}  // namespace autocolor::learning
