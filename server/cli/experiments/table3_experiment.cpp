#include "server/cli/experiments/table3_experiment.hpp"

#include <random>
#include <stdexcept>

#include "core/agent/light_doubt_guard.hpp"
#include "core/agent/localizing_robot.hpp"
#include "server/cli/experiments/adaptation_setup.hpp"

namespace autocolor::experiments {

using agent::AdaptMode;
using scenario::LightingKeyframe;
using scenario::Transition;

const char* light_change_name(LightChange change) {
  switch (change) {
    case LightChange::Constant: return "constant";
    case LightChange::Slow: return "slow";
    case LightChange::Sudden: return "sudden";
    case LightChange::SuddenThenSlow: return "sudden+slow";
  }
  return "?";
}

std::vector<Table3Illuminant> default_table3_illuminants() {
  // Each source starts bright; its sudden change is to another source (lamps switched), its slow one a dimming
  // to the paper's dimmest light (≈ 400 lux), as in Table II.
  return {{"tungsten 2700 K", {1400, 2700}, {400, 2750}, {700, 4000}, {1300, 4100}},
          {"halogen 3300 K", {1400, 3300}, {400, 3350}, {600, 2400}, {1200, 2450}},
          {"fluorescent 4000 K", {1400, 4000}, {400, 4100}, {700, 2700}, {1400, 2750}}};
}

std::vector<Table3Condition> paper_table3_conditions() {
  return {{LightChange::Constant, AdaptMode::None}, {LightChange::Slow, AdaptMode::Major},
          {LightChange::Slow, AdaptMode::Both},     {LightChange::Sudden, AdaptMode::Minor},
          {LightChange::Sudden, AdaptMode::Both},   {LightChange::SuddenThenSlow, AdaptMode::Both}};
}

std::string Table3Options::validation_error() const {
  if (trials < 1) return "trials must be at least 1";
  if (illuminants.empty() || conditions.empty()) return "illuminants and conditions must not be empty";
  if (!(reach_mm > 0) || !(time_limit_s > 0)) return "reach_mm and time_limit_s must be > 0";
  if (!(slow_s > 0) || !(sudden_slow_s > 0)) return "slow change durations must be > 0";
  if (!(slow_start_s >= 0)) return "the slow change must not start before 0 s";
  return adapter.validation_error();
}

namespace {

scenario::LightingSchedule schedule_of(LightChange change, const Table3Illuminant& light, const Table3Options& o) {
  switch (change) {
    case LightChange::Constant: return scenario::LightingSchedule::constant(light.start);
    case LightChange::Slow: {
      std::vector<LightingKeyframe> keys = {{0, light.start, Transition::Step}};
      if (o.slow_start_s > 0) keys.push_back({o.slow_start_s, light.start, Transition::Step});
      keys.push_back({o.slow_start_s + o.slow_s, light.slow_to, Transition::Ramp});
      return scenario::LightingSchedule(keys);
    }
    case LightChange::Sudden:
      return scenario::LightingSchedule(
          {{0, light.start, Transition::Step}, {o.sudden_at_s, light.sudden, Transition::Step}});
    case LightChange::SuddenThenSlow: {
      const double slow_from = o.sudden_at_s + o.sudden_slow_after_s;
      return scenario::LightingSchedule({{0, light.start, Transition::Step},
                                         {o.sudden_at_s, light.sudden, Transition::Step},
                                         {slow_from, light.sudden, Transition::Step},
                                         {slow_from + o.sudden_slow_s, light.sudden_slow_to, Transition::Ramp}});
    }
  }
  throw std::logic_error("unknown light change");
}

Table3Trial run_trial(const scenario::Scenario& base, int ball_index, const Table3Illuminant& light,
                      const std::vector<agent::KnownIllumination>& known, const Table3Condition& condition,
                      const Table3Options& options, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> jitter(0, 1);
  const world::Pose2D start{options.start.x + options.start_jitter_mm * jitter(rng),
                            options.start.y + options.start_jitter_mm * jitter(rng),
                            options.start.theta + options.start_jitter_rad * jitter(rng)};
  scenario::Scenario scenario = with_lighting(base, schedule_of(condition.change, light, options));
  scenario.start_poses = {start};
  sim::SimulatedRobotOptions robot_options;
  robot_options.seed = rng();
  robot_options.initial_head = options.find.search_scan.at(0);
  sim::SimulatedRobot robot(std::move(scenario), robot_options);
  agent::LocalizingRobot localizer(robot, base.field);
  localizer.start_at(start, rng);
  agent::IlluminationAdapterOptions adapter_options = options.adapter;
  adapter_options.mode = condition.adapt;
  agent::IlluminationAdapter adapter(known, 0, adapter_options);

  agent::LightDoubtGuard light_doubt;
  Table3Trial trial;
  trial.condition = condition;
  trial.illuminant = light.name;
  const Eigen::Vector2d ball = base.field.objects[static_cast<std::size_t>(ball_index)].position;
  const auto reached = [&](const agent::LocalizedFrame& step) {
    const agent::AdaptationStep adapted =
        adapter.observe(step.frame.image, localizer.vision().labels(), *step.objects, step.frame.time_s);
    light_doubt.after_observe(adapted, localizer, rng);
    for (const agent::AdaptationEvent& event : adapted.events) {
      trial.minor_updates += event.kind == agent::AdaptationEventKind::kMinorUpdate;
      trial.switches += event.kind == agent::AdaptationEventKind::kSwitch;
      trial.new_illuminations += event.kind == agent::AdaptationEventKind::kNewIllumination;
    }
    const world::Pose2D body = robot.true_pose();
    return (Eigen::Vector2d(body.x, body.y) - ball).norm() <= options.reach_mm;
  };
  const std::optional<double> taken =
      find_and_walk_to(localizer, ball_index, &adapter.map(), options.find, options.time_limit_s, rng, reached);
  trial.reached = taken.has_value();
  trial.time_s = taken.value_or(options.time_limit_s);
  return trial;
}

}  // namespace

Table3Result run_table3_experiment(const scenario::Scenario& base, const Table3Options& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("table3 experiment: " + error);
  scenario::Scenario scenario = base;
  int ball_index = -1;
  for (std::size_t i = 0; i < scenario.field.objects.size(); ++i)
    if (scenario.field.objects[i].kind == world::ObjectKind::Ball) ball_index = static_cast<int>(i);
  if (ball_index < 0) throw std::invalid_argument("table3 experiment: the scenario has no ball");
  scenario.field.objects[static_cast<std::size_t>(ball_index)].position = options.ball;

  std::mt19937_64 master(options.seed);
  Table3Result result;
  for (const Table3Illuminant& light : options.illuminants) {
    // Learned beforehand: the start light and the one a sudden change leads to (not the dimmed ones).
    const std::vector<agent::KnownIllumination> known = {
        baseline_illumination(scenario, light.start, light.name + ": " + lighting_name(light.start), master()),
        baseline_illumination(scenario, light.sudden, light.name + ": " + lighting_name(light.sudden), master())};
    for (int t = 0; t < options.trials; ++t) {
      const std::uint64_t seed = master();  // the same start and world for every condition
      for (const Table3Condition& condition : options.conditions) {
        result.trials.push_back(run_trial(scenario, ball_index, light, known, condition, options, seed));
        result.trials.back().trial = t;
        result.robot_seconds += result.trials.back().time_s;
      }
    }
  }
  for (const Table3Condition& condition : options.conditions) {
    Table3Row row;
    row.condition = condition;
    std::vector<double> times;
    for (const Table3Trial& trial : result.trials) {
      if (trial.condition.change != condition.change || trial.condition.adapt != condition.adapt) continue;
      ++row.trials;
      row.minor_updates += trial.minor_updates;
      row.switches += trial.switches;
      row.new_illuminations += trial.new_illuminations;
      if (trial.reached)
        times.push_back(trial.time_s);
      else
        ++row.fails;
    }
    row.time_s = mean_sd(times);
    result.rows.push_back(row);
  }
  return result;
}

}  // namespace autocolor::experiments
