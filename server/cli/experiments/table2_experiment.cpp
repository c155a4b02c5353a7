#include "server/cli/experiments/table2_experiment.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/agent/localizing_robot.hpp"
#include "server/cli/experiments/adaptation_setup.hpp"

namespace autocolor::experiments {

std::vector<SlowChange> default_slow_changes() {
  return {{"tungsten 2700 K", {1600, 2700}, {400, 2750}},
          {"halogen 3300 K", {1600, 3300}, {400, 3350}},
          {"fluorescent 4000 K", {1600, 4000}, {400, 4100}}};
}

std::string Table2Options::validation_error() const {
  if (trials < 1) return "trials must be at least 1";
  if (illuminants.empty() || objects.empty() || modes.empty()) return "illuminants, objects and modes must not be empty";
  if (!(hold_s >= 0) || !(ramp_s > 0)) return "hold_s must be >= 0 and ramp_s > 0";
  if (!(standoff_mm > 0)) return "standoff_mm must be > 0";
  if (!(scan.period_s > 0)) return "scan.period_s must be > 0";
  return adapter.validation_error();
}

namespace {

// Where the robot stands to watch `object`: `standoff` towards the field's centre, facing it.
world::Pose2D watching_pose(const world::FieldObject& object, double standoff_mm) {
  const Eigen::Vector2d towards_centre = -object.position.normalized();
  const Eigen::Vector2d position = object.position + standoff_mm * towards_centre;
  return {position.x(), position.y(), std::atan2(-towards_centre.y(), -towards_centre.x())};
}

Table2Trial run_trial(const scenario::Scenario& base, const SlowChange& light, const agent::KnownIllumination& known,
                      const world::FieldObject& object, int object_index, agent::AdaptMode mode,
                      const Table2Options& options, std::uint64_t seed) {
  const scenario::Lighting& end = options.constant_light ? light.from : light.to;
  scenario::Scenario scenario = with_lighting(
      base, scenario::LightingSchedule({{0, light.from, scenario::Transition::Step},
                                        {options.hold_s, light.from, scenario::Transition::Step},
                                        {options.hold_s + options.ramp_s, end, scenario::Transition::Ramp}}));
  const world::Pose2D pose = watching_pose(object, options.standoff_mm);
  scenario.start_poses = {pose};
  sim::SimulatedRobotOptions robot_options;
  robot_options.seed = seed;
  robot_options.initial_head = options.scan.at(0);
  sim::SimulatedRobot robot(std::move(scenario), robot_options);
  std::mt19937_64 rng(seed + 7);
  agent::LocalizingRobot localizer(robot, base.field);
  localizer.start_at(pose, rng);
  agent::IlluminationAdapterOptions adapter_options = options.adapter;
  adapter_options.mode = mode;
  agent::IlluminationAdapter adapter({known}, 0, adapter_options);

  Table2Trial trial;
  trial.mode = mode;
  trial.illuminant = light.name;
  trial.object = object.id;
  double measured_range = 0, true_range = 0, bearing_error = 0, segmentation = 0;
  while (robot.now() < options.hold_s + options.ramp_s) {
    robot.set_head(options.scan.at(robot.now()));
    const agent::LocalizedFrame* step = localizer.step(&adapter.map(), rng);
    if (!step) throw std::logic_error("the simulated robot's camera ended");  // it never does: a bug
    const color::LabelImage& labels = localizer.vision().labels();
    const bool measuring = step->frame.time_s >= options.hold_s;
    if (measuring) {
      ++trial.frames;
      segmentation += segmentation_accuracy(labels, robot.truth().labels);
      for (const vision::Detection& detection : step->objects->detections) {
        if (detection.object_index != object_index) continue;
        const world::RangeBearing truth = world::range_bearing(robot.true_pose(), object.position);
        ++trial.detected_frames;
        measured_range += detection.measurement.range;
        true_range += truth.range;
        bearing_error += world::normalize_angle(detection.measurement.bearing - truth.bearing);
      }
    }
    const agent::AdaptationStep adapted = adapter.observe(step->frame.image, labels, *step->objects, step->frame.time_s);
    for (const agent::AdaptationEvent& event : adapted.events) {
      trial.minor_updates += event.kind == agent::AdaptationEventKind::kMinorUpdate;
      trial.major_detections += event.kind == agent::AdaptationEventKind::kSwitch ||
                                event.kind == agent::AdaptationEventKind::kNewIllumination;
    }
  }
  trial.segmentation = trial.frames ? segmentation / trial.frames : 0;
  if (trial.detected_frames > 0) {
    trial.dist_err_mm = std::abs(measured_range - true_range) / trial.detected_frames;
    trial.ang_err_deg = std::abs(world::rad_to_deg(bearing_error / trial.detected_frames));
  }
  return trial;
}

// Learns a new light the quick way, from the simulator's labels under the light of the moment (the labelled
// baseline), so that a day's run counts the maps the major test would breed without minutes of learning each.
class LabelledLearner final : public agent::IlluminationLearner {
 public:
  LabelledLearner(const scenario::Scenario& scenario, const sim::SimulatedRobot& robot, std::uint64_t seed)
      : scenario_(scenario), robot_(robot), rng_(seed) {}
  std::optional<agent::KnownIllumination> learn_new_illumination(double, std::size_t index) override {
    return baseline_illumination(scenario_, robot_.truth().lighting, "learned #" + std::to_string(index), rng_());
  }

 private:
  const scenario::Scenario& scenario_;
  const sim::SimulatedRobot& robot_;
  std::mt19937_64 rng_;
};

}  // namespace

DriftDayResult run_drift_day(const scenario::Scenario& base, const DriftDayOptions& options) {
  const world::FieldObject* object = base.field.find(options.object);
  if (!object) throw std::invalid_argument("drift day: the scenario has no object '" + options.object + "'");
  if (options.curve.size() < 2 || !(options.day_s > 0))
    throw std::invalid_argument("drift day: needs a curve of at least 2 lights and a positive day");
  const int object_index = static_cast<int>(object - base.field.objects.data());
  std::vector<scenario::LightingKeyframe> keyframes;
  const double step_s = options.day_s / static_cast<double>(options.curve.size() - 1);
  for (std::size_t i = 0; i < options.curve.size(); ++i)
    keyframes.push_back({static_cast<double>(i) * step_s, options.curve[i],
                         i == 0 ? scenario::Transition::Step : scenario::Transition::Ramp});
  scenario::Scenario scenario = with_lighting(base, scenario::LightingSchedule(std::move(keyframes)));
  const world::Pose2D pose = watching_pose(*object, options.standoff_mm);
  scenario.start_poses = {pose};
  std::mt19937_64 master(options.seed);
  agent::KnownIllumination known = baseline_illumination(base, options.curve.front(), "dawn", master());
  sim::SimulatedRobotOptions robot_options;
  robot_options.seed = master();
  robot_options.initial_head = options.scan.at(0);
  sim::SimulatedRobot robot(std::move(scenario), robot_options);
  std::mt19937_64 rng(master());
  agent::LocalizingRobot localizer(robot, base.field);
  localizer.start_at(pose, rng);
  agent::IlluminationAdapterOptions adapter_options = options.adapter;
  adapter_options.mode = options.mode;
  LabelledLearner learner(base, robot, master());
  agent::IlluminationAdapter adapter({std::move(known)}, 0, adapter_options, &learner);

  DriftDayResult result;
  std::vector<double> segmentation;
  int detected = 0;
  while (robot.now() < options.day_s) {
    robot.set_head(options.scan.at(robot.now()));
    const agent::LocalizedFrame* step = localizer.step(&adapter.map(), rng);
    if (!step) throw std::logic_error("the simulated robot's camera ended");  // it never does: a bug
    const color::LabelImage& labels = localizer.vision().labels();
    segmentation.push_back(segmentation_accuracy(labels, robot.truth().labels));
    for (const vision::Detection& detection : step->objects->detections) detected += detection.object_index == object_index;
    for (const agent::AdaptationEvent& event :
         adapter.observe(step->frame.image, labels, *step->objects, step->frame.time_s).events) {
      result.minor_updates += event.kind == agent::AdaptationEventKind::kMinorUpdate;
      result.switches += event.kind == agent::AdaptationEventKind::kSwitch;
      result.new_illuminations += event.kind == agent::AdaptationEventKind::kNewIllumination;
    }
  }
  result.stored_illuminations = adapter.known().size();
  result.segmentation = mean_sd(segmentation);
  result.detected_share = static_cast<double>(detected) / static_cast<double>(segmentation.size());
  return result;
}

Table2Result run_table2_experiment(const scenario::Scenario& scenario, const Table2Options& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("table2 experiment: " + error);
  std::vector<std::pair<const world::FieldObject*, int>> objects;
  for (const std::string& id : options.objects) {
    const world::FieldObject* object = scenario.field.find(id);
    if (!object) throw std::invalid_argument("table2 experiment: the scenario has no object '" + id + "'");
    objects.emplace_back(object, static_cast<int>(object - scenario.field.objects.data()));
  }
  std::mt19937_64 master(options.seed);
  Table2Result result;
  result.trials.reserve(options.modes.size() * options.illuminants.size() * objects.size() *
                        static_cast<std::size_t>(options.trials));
  for (const SlowChange& light : options.illuminants) {
    const agent::KnownIllumination known = baseline_illumination(scenario, light.from, light.name, master());
    for (const auto& [object, index] : objects) {
      for (int t = 0; t < options.trials; ++t) {
        const std::uint64_t seed = master();  // the same world for every mode
        for (agent::AdaptMode mode : options.modes) {
          result.trials.push_back(run_trial(scenario, light, known, *object, index, mode, options, seed));
          result.trials.back().trial = t;
          result.frames += static_cast<std::size_t>(result.trials.back().frames);
          result.robot_seconds += options.hold_s + options.ramp_s;
        }
      }
    }
  }
  for (agent::AdaptMode mode : options.modes) {
    Table2Row row;
    row.mode = mode;
    std::vector<double> dist, ang, seg, detected;
    for (const Table2Trial& trial : result.trials) {
      if (trial.mode != mode) continue;
      ++row.trials;
      row.minor_updates += trial.minor_updates;
      row.major_detections += trial.major_detections;
      seg.push_back(trial.segmentation);
      detected.push_back(trial.detected_share());
      if (trial.detected_frames == 0) {
        ++row.undetected_trials;
        continue;
      }
      dist.push_back(trial.dist_err_mm);
      ang.push_back(trial.ang_err_deg);
    }
    row.dist_err_mm = mean_sd(dist);
    row.ang_err_deg = mean_sd(ang);
    row.segmentation = mean_sd(seg);
    row.detected_share = mean_sd(detected);
    result.rows.push_back(row);
  }
  return result;
}

}  // namespace autocolor::experiments
