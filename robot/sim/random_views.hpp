#pragma once
// Labelled datasets from random views: the body anywhere on the playing area facing anywhere, the head anywhere
// in the part of its pan/tilt range that looks at the field. `autocolor sim dataset`, the labelled baseline maps
// of the experiments and the daemon, and the tests all draw their frames this way.

#include <cstdint>
#include <random>
#include <vector>

#include "core/color/training.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"
#include "core/world/pose.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"

namespace autocolor::sim {

struct RandomView {
  world::Pose2D body;
  world::HeadAngles head;
};

// Draws x, y, heading, pan and tilt from `rng`, in that order.
RandomView draw_random_view(const world::FieldStructure& field, std::mt19937_64& rng);

// `count` frames with their ground-truth labels under `lighting`; the views and the noise come from one
// generator seeded with `seed`, so the same arguments give the same frames.
std::vector<color::LabelledFrame> render_labelled_frames(const scenario::Scenario& scenario,
                                                         const scenario::Lighting& lighting, int count,
                                                         std::uint64_t seed);

}  // namespace autocolor::sim
