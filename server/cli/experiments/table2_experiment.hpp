#pragma once
// The paper's Table II (§VI-B): the robot stands in place panning its head while the light changes slowly,
// over 20 s, between two conditions the major-change test does not tell apart; it averages the measured
// distance and angle to one object over the interval. With Adapt_major on in both rows, without and with
// Adapt_minor. 4 objects × 3 illuminants of different color temperatures × trials.

#include <cstdint>
#include <string>
#include <vector>

#include "core/agent/head_scan.hpp"
#include "core/agent/illumination_adapter.hpp"
#include "robot/scenario/scenario.hpp"
#include "server/cli/experiments/localize_experiment.hpp"

namespace autocolor::experiments {

// One light source: the slow change goes from `from` to `to`.
struct SlowChange {
  std::string name;
  scenario::Lighting from, to;
};

// Three sources of different color temperature (tungsten, halogen, cool fluorescent), each dimmed slowly from
// bright to dim: chromaticity barely moves (Detect_major stays quiet) while every YCbCr value falls.
std::vector<SlowChange> default_slow_changes();

struct Table2Options {
  int trials = 15;          // per object and illuminant
  std::uint64_t seed = 1;
  std::vector<SlowChange> illuminants = default_slow_changes();
  std::vector<std::string> objects = {"beacon-pink-yellow", "beacon-pink-blue", "goal-yellow", "goal-blue"};
  std::vector<agent::AdaptMode> modes = {agent::AdaptMode::Major, agent::AdaptMode::Both};
  double hold_s = 2;        // the first light holds this long (the minor-change references are measured)
  double ramp_s = 20;       // then changes linearly; the measurement averages over this interval
  double standoff_mm = 1500;  // the robot stands this far from the object, towards the field's centre, facing it
  agent::HeadScan scan{0.3, 4.0, -0.1};  // left to right, the object stays in view
  agent::IlluminationAdapterOptions adapter;  // its mode is set per row
  // The reference: the start light held over the interval, so the rows show the ranging's own error.
  bool constant_light = false;

  std::string validation_error() const;  // empty when valid
};

struct Table2Trial {
  agent::AdaptMode mode = agent::AdaptMode::Both;
  std::string illuminant, object;
  int trial = 0;
  int frames = 0, detected_frames = 0;
  double dist_err_mm = 0, ang_err_deg = 0;  // |mean measured − mean true| over the frames that detected it
  double segmentation = 0;                  // mean over the interval's frames
  int minor_updates = 0, major_detections = 0;  // major: switches and new illuminations acted on

  double detected_share() const { return frames ? static_cast<double>(detected_frames) / frames : 0.0; }
};

struct Table2Row {
  agent::AdaptMode mode = agent::AdaptMode::Both;
  MeanSd dist_err_mm, ang_err_deg, segmentation;
  MeanSd detected_share;  // of the interval's frames that recognised the object, per trial
  int trials = 0;
  int undetected_trials = 0;  // never detected the object in the interval (left out of the errors)
  int minor_updates = 0, major_detections = 0;
};

struct Table2Result {
  std::vector<Table2Row> rows;
  std::vector<Table2Trial> trials;
  std::size_t frames = 0;
  double robot_seconds = 0;
};

// Throws std::invalid_argument for invalid options or an object id the scenario lacks.
Table2Result run_table2_experiment(const scenario::Scenario& scenario, const Table2Options& options);

// A day of slow drift, compressed: the robot stands watching `object` with both adaptations while the light
// follows a day-shaped curve (dawn dim and warm, noon bright and cool, dusk dim and warm again). Minor changes
// must not breed maps: the major test should rarely call the light new. A new light is learned from the
// simulator's labels (fast), and every one is a stored map.
struct DriftDayOptions {
  std::uint64_t seed = 1;
  double day_s = 600;  // the day's length in robot time
  std::vector<scenario::Lighting> curve = {{500, 2800}, {1000, 3500}, {1500, 4000}, {1000, 3500}, {500, 2800}};
  std::string object = "beacon-pink-yellow";
  double standoff_mm = 1500;
  agent::HeadScan scan{0.3, 4.0, -0.1};
  agent::AdaptMode mode = agent::AdaptMode::Both;
  agent::IlluminationAdapterOptions adapter;
};

struct DriftDayResult {
  int minor_updates = 0, switches = 0, new_illuminations = 0;
  std::size_t stored_illuminations = 1;  // the start one plus every new one
  MeanSd segmentation;                   // per frame over the day
  double detected_share = 0;             // frames that recognised the object
};

DriftDayResult run_drift_day(const scenario::Scenario& scenario, const DriftDayOptions& options);

}  // namespace autocolor::experiments
