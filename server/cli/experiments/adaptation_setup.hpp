#pragma once
// What the adaptation experiments (Tables II, III, a light never met) share: the illuminations the robot knows
// beforehand — the paper's hand-labelled baseline, here a map trained on the simulator's ground-truth labels of
// 30 frames at random poses (as the localize experiment's baseline) with those frames' (r, g) histograms — and
// the measures taken on every frame.

#include <cstdint>
#include <string>
#include <vector>

#include "core/agent/illumination_adapter.hpp"
#include "core/color/training.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/simulated_robot.hpp"
#include "server/cli/experiments/localize_experiment.hpp"

namespace autocolor::experiments {

// As many random frames as an illumination's statistics hold (IlluminationModel::kDefaultCapacity): the
// distribution-free 95% bound is then the second-largest leave-one-out mean, so one odd frame (a view filled by
// one clipped surface) cannot widen it to nearly ln 2 (with 30 frames it is the largest: docs/results-adaptation.md).
inline constexpr int kBaselineFrames = 50;

inline constexpr int kObjectViewsPerObject = 2;
inline constexpr double kObjectViewNearMm = 500, kObjectViewFarMm = 2500;

// Trains the baseline map and the statistics of `lighting` from `frames` labelled frames at random poses (the
// statistics) plus kObjectViewsPerObject views of every object (the map only: every color gets samples, as a
// person hand-labelling images would see to). Randomness only from `seed`.
agent::KnownIllumination baseline_illumination(const scenario::Scenario& scenario, const scenario::Lighting& lighting,
                                               std::string name, std::uint64_t seed, int frames = kBaselineFrames);

// `per_object` labelled frames aimed at each object (beacons, goals, the ball) from random standpoints on the
// playing area kObjectViewNearMm..kObjectViewFarMm away.
std::vector<color::LabelledFrame> object_views(const scenario::Scenario& scenario, const scenario::Lighting& lighting,
                                               int per_object, std::uint64_t seed);

// Share of the frame's ground-truth labelled pixels (field colors) that `labels` gets right.
double segmentation_accuracy(const color::LabelImage& labels, const color::LabelImage& truth);

// A scenario whose light follows `schedule`.
scenario::Scenario with_lighting(scenario::Scenario scenario, scenario::LightingSchedule schedule);

std::string lighting_name(const scenario::Lighting& lighting);

}  // namespace autocolor::experiments
