#pragma once
// The paper's Table III (§VI-B): find-and-walk-to-object (the ball, near the opponent's penalty box) from near
// the centre, under constant light, a slow change, a sudden change and a sudden change followed by a slow
// one, with the adaptations each row names. The lights a sudden change leads to are learned beforehand.

#include <cstdint>
#include <string>
#include <vector>

#include "core/agent/illumination_adapter.hpp"
#include "robot/scenario/scenario.hpp"
#include "server/cli/experiments/find_object.hpp"
#include "server/cli/experiments/localize_experiment.hpp"

namespace autocolor::experiments {

enum class LightChange { Constant, Slow, Sudden, SuddenThenSlow };
const char* light_change_name(LightChange change);

// One source: the robot starts under `start`; a sudden change jumps to `sudden`; a slow one dims `start` to
// `slow_to` and stays there (or, after a sudden change, `sudden` to `sudden_slow_to`).
struct Table3Illuminant {
  std::string name;
  scenario::Lighting start, slow_to, sudden, sudden_slow_to;
};
std::vector<Table3Illuminant> default_table3_illuminants();

struct Table3Condition {
  LightChange change = LightChange::Constant;
  agent::AdaptMode adapt = agent::AdaptMode::None;
};
// The paper's six rows.
std::vector<Table3Condition> paper_table3_conditions();

struct Table3Options {
  int trials = 15;  // per condition and illuminant
  std::uint64_t seed = 1;
  std::vector<Table3Illuminant> illuminants = default_table3_illuminants();
  std::vector<Table3Condition> conditions = paper_table3_conditions();
  world::Pose2D start{200, 0, 0};        // near the centre, facing the opponent's (yellow) goal
  double start_jitter_mm = 100, start_jitter_rad = 0.15;
  Eigen::Vector2d ball{1850, -250};      // near the opponent's penalty box
  double reach_mm = 300;                 // reached: the body centre this close to the ball (ground truth)
  double time_limit_s = 60;              // not reached by then: a fail
  double sudden_at_s = 1.0;              // as the robot starts walking towards the seen ball
  double slow_start_s = 0, slow_s = 5;   // a slow change alone: while the robot walks (the paper's 5 s)
  double sudden_slow_after_s = 3, sudden_slow_s = 5;  // the slow change after a sudden one (the paper's 3 s, 5 s)
  FindObjectOptions find;
  agent::IlluminationAdapterOptions adapter;  // mode set per condition

  std::string validation_error() const;
};

struct Table3Trial {
  Table3Condition condition;
  std::string illuminant;
  int trial = 0;
  bool reached = false;
  double time_s = 0;  // to reach, or the limit
  int minor_updates = 0, switches = 0, new_illuminations = 0;
};

struct Table3Row {
  Table3Condition condition;
  MeanSd time_s;  // over the trials that reached the ball
  int fails = 0, trials = 0;
  int minor_updates = 0, switches = 0, new_illuminations = 0;
};

struct Table3Result {
  std::vector<Table3Row> rows;
  std::vector<Table3Trial> trials;
  double robot_seconds = 0;
};

// Throws std::invalid_argument for invalid options or a scenario without a ball.
Table3Result run_table3_experiment(const scenario::Scenario& scenario, const Table3Options& options);

}  // namespace autocolor::experiments
