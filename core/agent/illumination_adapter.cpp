#include "core/agent/illumination_adapter.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "core/illumination/model_merge.hpp"
#include "core/illumination/rg_histogram.hpp"

namespace autocolor::agent {

using illumination::IlluminationAction;

namespace {

constexpr std::array<std::pair<AdaptMode, const char*>, 4> kModeNames = {
    {{AdaptMode::None, "none"}, {AdaptMode::Minor, "minor"}, {AdaptMode::Major, "major"}, {AdaptMode::Both, "both"}}};

std::string format(const char* pattern, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}

// Eq. 5 for the mean; the covariance as the options say.
color::GaussianModel merge(const color::GaussianModel& old_model, const color::GaussianModel& new_model,
                           GaussianMergeCovariance covariance) {
  color::GaussianModel merged = illumination::merge_gaussian(old_model, new_model);
  if (covariance == GaussianMergeCovariance::kMomentMatched) {
    const Eigen::Vector3d shift = new_model.mean - old_model.mean;
    merged.covariance = 0.5 * (old_model.covariance + new_model.covariance) + 0.25 * shift * shift.transpose();
  }
  return merged;
}

const KnownIllumination& checked_current(const std::vector<KnownIllumination>& known, std::size_t current) {
  if (current >= known.size())
    throw std::invalid_argument("IlluminationAdapter: the current illumination must index the known ones");
  return known[current];
}

}  // namespace

const char* adapt_mode_name(AdaptMode mode) {
  for (const auto& [value, name] : kModeNames)
    if (value == mode) return name;
  return "?";
}

std::optional<AdaptMode> adapt_mode_from_name(std::string_view name) {
  for (const auto& [value, mode_name] : kModeNames)
    if (name == mode_name) return value;
  return std::nullopt;
}

const char* adaptation_event_name(AdaptationEventKind kind) {
  switch (kind) {
    case AdaptationEventKind::kMinorUpdate: return "minor_update";
    case AdaptationEventKind::kSwitch: return "switch";
    case AdaptationEventKind::kNewIllumination: return "new_illumination";
    case AdaptationEventKind::kLearned: return "learned";
    case AdaptationEventKind::kLearningFailed: return "learning_failed";
    case AdaptationEventKind::kNotConfirmed: return "not_confirmed";
  }
  return "?";
}

std::string IlluminationAdapterOptions::validation_error() const {
  if (!(test_period_s > 0)) return "test_period_s must be > 0";
  if (confirm_tests < 1) return "confirm_tests must be >= 1";
  if (!(histogram_memory_samples > 0)) return "histogram_memory_samples must be > 0";
  if (map_threads < 1) return "map_threads must be >= 1";
  if (const std::string error = minor.validation_error(); !error.empty()) return "minor: " + error;
  return {};
}

IlluminationAdapter::IlluminationAdapter(std::vector<KnownIllumination> known, std::size_t current,
                                         const IlluminationAdapterOptions& options, IlluminationLearner* learner)
    : options_(options),
      learner_(learner),
      known_(std::move(known)),
      current_(current),
      map_(checked_current(known_, current).map),
      detector_(options.minor),
      next_test_s_(0) {
  if (const std::string error = options_.validation_error(); !error.empty())
    throw std::invalid_argument("IlluminationAdapterOptions: " + error);
  events_.reserve(8);
}

AdaptationStep IlluminationAdapter::observe(const color::YccImage& frame, const color::LabelImage& labels,
                                            const vision::FrameObjects& objects, double time_s) {
  events_.clear();
  map_changed_ = false;
  tested_ = false;
  if (adapts_minor(options_.mode)) {
    // Copied: consume() clears the detector's list the span refers to.
    std::array<FieldColor, color::kFieldColorCount> changed{};
    std::size_t count = 0;
    for (FieldColor color : detector_.observe(frame, labels, objects)) changed[count++] = color;
    // With Detect_major on, a frame out of range of the illumination in use is a major change in the making:
    // merging it would pull Ê towards the new light until the 0.5 s test finds it "within range" of Ê.
    const bool major_change_suspected = count > 0 && adapts_major(options_.mode) && !in_range_of_map_in_use(frame);
    for (std::size_t i = 0; i < count && !major_change_suspected; ++i) {
      const ColorChangeState state = detector_.state(changed[i]);
      if (auto event = minor_update(changed[i], detector_.samples(changed[i]), frame, time_s)) {
        event->ratio_share = state.last_ratio_share;
        event->message = format("minor update of %s: %d of %d frames below threshold, %zu pixels merged",
                                std::string(color::name_of(changed[i])).c_str(), state.frames_below,
                                state.frames_in_window, event->samples);
        events_.push_back(std::move(*event));
      }
      detector_.consume(changed[i]);
    }
    if (major_change_suspected)
      for (std::size_t i = 0; i < count; ++i) detector_.consume(changed[i]);
  }
  if (adapts_major(options_.mode) && time_s >= next_test_s_) {
    next_test_s_ = time_s + options_.test_period_s;
    test_illumination(frame, time_s);
  }
  return {events_, tested_ ? &test_ : nullptr, map_changed_};
}

std::optional<AdaptationEvent> IlluminationAdapter::minor_update(FieldColor color, std::span<const cv::Vec3b> samples,
                                                                 const color::YccImage& frame, double time_s) {
  if (samples.size() < 2) throw std::invalid_argument("minor_update: needs at least 2 pixels");
  std::vector<color::LabelledModel> models = map_.models();
  const auto model = std::find_if(models.begin(), models.end(),
                                  [&](const color::LabelledModel& m) { return m.label == color::label_of(color); });
  if (model == models.end()) return std::nullopt;  // a color the map has no model for cannot drift
  std::visit(
      [&](auto& old_model) {
        using Model = std::decay_t<decltype(old_model)>;
        if constexpr (std::is_same_v<Model, color::GaussianModel>) {
          old_model = merge(old_model, color::fit_gaussian(samples), options_.gaussian_covariance);
        } else {
          Model capped = old_model;
          if (capped.sample_count > options_.histogram_memory_samples) {
            const double scale = options_.histogram_memory_samples / capped.sample_count;
            for (double& count : capped.counts) count *= scale;
            capped.sample_count = options_.histogram_memory_samples;
          }
          old_model = illumination::merge_histogram(capped, color::fit_histogram(samples, capped.bins_per_channel));
        }
      },
      model->model);
  color::ColorMapOptions map_options;
  map_options.bits_per_channel = map_.bits_per_channel();
  map_options.likely_mass = map_.likely_mass();
  map_options.threads = options_.map_threads;
  map_ = color::ColorMap::build(map_.label_names(), std::move(models), map_options);
  map_changed_ = true;

  // Line 9: Ê starts as the current illumination's statistics and takes in the frames of each minor update.
  if (!tracked_) tracked_ = known_[current_].statistics;
  const illumination::RgPdf pdf = illumination::rg_histogram(frame).pdf();
  if (!pdf.empty()) tracked_->add(pdf);
  ++minor_updates_;

  AdaptationEvent event;
  event.kind = AdaptationEventKind::kMinorUpdate;
  event.time_s = time_s;
  event.from = event.to = current_;
  event.color = color;
  event.samples = samples.size();
  event.message = format("minor update of %s: %zu pixels merged", std::string(color::name_of(color)).c_str(),
                         samples.size());
  return event;
}

bool IlluminationAdapter::in_range_of_map_in_use(const color::YccImage& frame) const {
  const illumination::RgPdf pdf = illumination::rg_histogram(frame).pdf();
  const illumination::IlluminationModel& in_use = tracked_ ? *tracked_ : known_[current_].statistics;
  return in_use.test(pdf).within_range;
}

void IlluminationAdapter::adopt(std::size_t index) {
  current_ = index;
  map_ = known_[index].map;
  tracked_.reset();
  detector_.reset();
  map_changed_ = true;
}

illumination::IlluminationDecision IlluminationAdapter::decide(const color::YccImage& frame) const {
  const illumination::RgPdf pdf = illumination::rg_histogram(frame).pdf();
  std::vector<illumination::RangeTest> tests;
  tests.reserve(known_.size());
  for (const KnownIllumination& known : known_) tests.push_back(known.statistics.test(pdf));
  std::optional<illumination::RangeTest> tracked_test;
  if (tracked_) tracked_test = tracked_->test(pdf);
  return illumination::decide_illumination(std::move(tests), current_, tracked_test);
}

void IlluminationAdapter::switch_to(std::size_t index, double time_s, const illumination::IlluminationDecision& decision,
                                    const char* after) {
  const std::size_t from = current_;
  adopt(index);
  AdaptationEvent event;
  event.kind = AdaptationEventKind::kSwitch;
  event.time_s = time_s;
  event.from = from;
  event.to = current_;
  event.message = format("switched from '%s' to '%s'%s (dAvg %.4f within its bound %.4f)", known_[from].name.c_str(),
                         known_[current_].name.c_str(), after, decision.known[current_].average_distance,
                         decision.known[current_].upper_bound);
  events_.push_back(std::move(event));
}

bool IlluminationAdapter::look_settles_it(std::span<const CameraFrame> views, double time_s, std::string& seen) {
  for (std::size_t i = 0; i < views.size(); ++i) {
    const illumination::IlluminationDecision look = decide(views[i].image);
    seen += format("%s%.3f", i == 0 ? "; the look's views: dAvg " : ", ", look.known[current_].average_distance);
    if (look.action == IlluminationAction::kSwitch) {
      switch_to(look.illumination, time_s, look, " after a look around");
      return true;
    }
    if (look.action == IlluminationAction::kNewIllumination) continue;
    const illumination::RangeTest& in_range = look.action == IlluminationAction::kStayWithTracked
                                                  ? *look.tracked
                                                  : look.known[current_];
    AdaptationEvent event;
    event.kind = AdaptationEventKind::kNotConfirmed;
    event.time_s = time_s;
    event.from = event.to = current_;
    event.message = format("no new illumination: view %zu of the look around is within range of '%s'%s (dAvg %.4f, "
                           "bound %.4f), so the tests saw a close-up (dAvg %.4f > bound %.4f)",
                           i + 1, known_[current_].name.c_str(),
                           look.action == IlluminationAction::kStayWithTracked ? "'s tracked revision" : "",
                           in_range.average_distance, in_range.upper_bound,
                           test_.decision.known[current_].average_distance, test_.decision.known[current_].upper_bound);
    events_.push_back(std::move(event));
    test_.acted = false;
    return true;
  }
  return false;
}

void IlluminationAdapter::test_illumination(const color::YccImage& frame, double time_s) {
  tested_ = true;
  test_.time_s = time_s;
  test_.current = current_;
  test_.decision = decide(frame);
  test_.acted = false;
  const IlluminationAction action = test_.decision.action;
  if (action == IlluminationAction::kStay || action == IlluminationAction::kStayWithTracked) {
    // Within range of the current light (or Ê): the map in use, minor revisions included, stays.
    pending_count_ = 0;
    switch_candidate_.reset();
    test_.agreeing_tests = 0;
    reported_unlearned_ = false;
    return;
  }
  // Any test away from the current light counts towards confirming a change; what it is decides the last test,
  // except that a known light within range in one of the agreeing tests is preferred to learning a new one
  // (a frame near a bound flips between the two; learning is the expensive mistake).
  ++pending_count_;
  if (action == IlluminationAction::kSwitch) switch_candidate_ = test_.decision.illumination;
  test_.agreeing_tests = pending_count_;
  if (pending_count_ < options_.confirm_tests) return;
  const std::optional<std::size_t> switch_candidate = switch_candidate_;
  pending_count_ = 0;
  switch_candidate_.reset();
  test_.acted = true;

  if (switch_candidate) {
    switch_to(*switch_candidate, time_s, test_.decision, "");
    return;
  }
  if (reported_unlearned_) return;  // already tried since the light last matched
  const std::vector<CameraFrame> look = learner_ ? learner_->confirmation_views(time_s) : std::vector<CameraFrame>{};
  const double decided_s = look.empty() ? time_s : look.back().time_s;  // the robot's time once it has looked
  std::string seen;
  if (look_settles_it(look, decided_s, seen)) return;
  const std::size_t from = current_;
  AdaptationEvent event;
  event.time_s = decided_s;
  event.from = from;
  event.kind = AdaptationEventKind::kNewIllumination;
  event.to = from;
  event.message = format("the light matches no known illumination (dAvg %.4f > bound %.4f of '%s')",
                         test_.decision.known[from].average_distance, test_.decision.known[from].upper_bound,
                         known_[from].name.c_str()) + seen;
  events_.push_back(event);
  std::optional<KnownIllumination> learned =
      learner_ ? learner_->learn_new_illumination(decided_s, known_.size()) : std::nullopt;
  if (!learned) {
    reported_unlearned_ = true;
    event.kind = AdaptationEventKind::kLearningFailed;
    event.message = learner_ ? "learning the new illumination failed; the map in use stays"
                             : "no learner: the new illumination is not learned; the map in use stays";
    events_.push_back(std::move(event));
    return;
  }
  known_.push_back(std::move(*learned));
  adopt(known_.size() - 1);
  event.kind = AdaptationEventKind::kLearned;
  event.to = current_;
  event.message = format("learned illumination '%s' (%zu known)", known_.back().name.c_str(), known_.size());
  events_.push_back(std::move(event));
}

}  // namespace autocolor::agent
