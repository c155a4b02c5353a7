#pragma once
// A light never met (the paper describes it, §V-A2, but reports no numbers): the robot knows one
// illumination; the light changes to one it has no model for. Measured: the robot time to detect it, the
// robot time to learn its colors with the learning session (planned by Algorithm 2), the new map's segmentation accuracy, and that the
// robot recognises both lights again (switching, not relearning) when each returns.

#include <cstdint>
#include <string>

#include "core/agent/head_scan.hpp"
#include "core/agent/illumination_adapter.hpp"
#include "core/learning/learning_session.hpp"
#include "robot/scenario/scenario.hpp"

namespace autocolor::experiments {

struct UnknownLightOptions {
  std::uint64_t seed = 1;
  scenario::Lighting known{1400, 3300};   // learned beforehand (the baseline)
  scenario::Lighting unknown{650, 5500};  // never met: dimmer and much cooler
  double change_at_s = 3;                 // the unknown light comes on
  double known_returns_at_s = 300;        // the known one comes back (after the learning is done)
  double unknown_returns_at_s = 320;      // and the new one once more
  double end_s = 335;
  int evaluation_frames = 20;             // ground-truth frames at random poses for the accuracy
  agent::HeadScan scan{1.2, 3.0, -0.1};
  agent::IlluminationAdapterOptions adapter;
  learning::SessionOptions session;
  // Algorithm 2 plans the learning (its training phase runs first, on the same field); false: a plan derived
  // from the structure (each moving color from in front of an object that shows it).
  bool global_planner = true;
  std::size_t planner_training_moves = 2000;

  std::string validation_error() const;
};

struct UnknownLightResult {
  bool detected = false;
  double detect_s = 0;          // robot time from the change to the confirmed "new illumination"
  bool learned = false;
  double learn_s = 0;           // robot time the learning session took
  std::string learn_message;    // why learning failed, when it did
  std::string plan_method;      // "global planner (p = …)" or "structure-derived plan" (and why)
  double accuracy_learned = 0;  // the learned map on frames under the new light
  double accuracy_known_map = 0;  // the known light's map on the same frames (what the robot had)
  double accuracy_baseline = 0;   // a labelled baseline map of the new light on the same frames
  bool recognised_known_again = false;    // switched back to the known illumination when it returned
  bool recognised_unknown_again = false;  // switched to the learned one (no second learning) when it returned
  int learnings = 0;
  std::size_t illuminations = 0;  // known at the end
  std::vector<agent::AdaptationEvent> events;
};

UnknownLightResult run_unknown_light_experiment(const scenario::Scenario& scenario, const UnknownLightOptions& options);

}  // namespace autocolor::experiments
