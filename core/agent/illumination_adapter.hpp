#pragma once
// Algorithm 1 of the paper (lines 5–33) over the frames the agent segments: minor changes merge new pixels
// into the colors' models and revise the tracked illumination Ê; every 0.5 s of robot time the frame's (r, g)
// histogram decides whether to stay, switch to another known illumination's map, or learn a new one.
// Pure: time comes with each frame; events are returned for the daemon to stream and store.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/agent/minor_change.hpp"
#include "core/agent/robot.hpp"
#include "core/color/color_map.hpp"
#include "core/illumination/illumination_decision.hpp"
#include "core/illumination/illumination_model.hpp"
#include "core/vision/objects.hpp"

namespace autocolor::agent {

// Which half of Algorithm 1 runs (Adapt_X implies Detect_X): for ablations, `--adapt none|minor|major|both`.
enum class AdaptMode { None, Minor, Major, Both };

const char* adapt_mode_name(AdaptMode mode);
std::optional<AdaptMode> adapt_mode_from_name(std::string_view name);
inline bool adapts_minor(AdaptMode mode) { return mode == AdaptMode::Minor || mode == AdaptMode::Both; }
inline bool adapts_major(AdaptMode mode) { return mode == AdaptMode::Major || mode == AdaptMode::Both; }

// One illumination the robot knows: its color map and its image statistics (Algorithm 1's Require line).
struct KnownIllumination {
  std::string name;
  color::ColorMap map;
  illumination::IlluminationModel statistics;
};

// How eq. 5 is used for the merged Gaussian's covariance.
enum class GaussianMergeCovariance {
  // The paper's Σ = (I − K) Σold: the uncertainty of the mean, which shrinks below both inputs at every merge,
  // so after a few updates the color occupies a sliver of color space (docs/illumination.md).
  kEquation5,
  // The mean from eq. 5, the covariance of the equal mixture of both Gaussians (their pixel spread plus half the
  // mean shift each way): the color keeps its extent while its centre follows the light (the default).
  kMomentMatched,
};

struct IlluminationAdapterOptions {
  AdaptMode mode = AdaptMode::Both;
  double test_period_s = 0.5;  // time_th of Algorithm 1
  // A switch or a new illumination is acted on only after this many consecutive tests find the light out of
  // the current one's range (the paper's "additional time being used to ensure that a change in illumination
  // did occur"); a known light that fitted any of them is switched to rather than a new one learned. A new one
  // is then confirmed by the learner's look (IlluminationLearner::confirmation_views) before it is learned.
  int confirm_tests = 2;
  MinorChangeOptions minor;
  GaussianMergeCovariance gaussian_covariance = GaussianMergeCovariance::kMomentMatched;
  // Before an eq.-6 merge the old histogram's sample count is capped at this, so new light keeps a say after
  // many updates (weights n / (n_old + n_new)).
  double histogram_memory_samples = 4000;
  int map_threads = 1;  // threads rebuilding the map on a minor update

  std::string validation_error() const;  // empty when valid
};

enum class AdaptationEventKind {
  kMinorUpdate,        // a color's model merged with new pixels, map rebuilt, Ê revised
  kSwitch,             // another known illumination's map is in use
  kNewIllumination,    // confirmed: the light matches no known illumination
  kLearned,            // a new illumination was learned and is in use
  kLearningFailed,     // the learner could not learn it (or there is none); the map in use stays
  kNotConfirmed,       // the tests asked for a new illumination, a view of the look was within the current range
};

const char* adaptation_event_name(AdaptationEventKind kind);

struct AdaptationEvent {
  AdaptationEventKind kind = AdaptationEventKind::kMinorUpdate;
  double time_s = 0;
  std::size_t from = 0, to = 0;      // illumination indices (the current one before and after)
  FieldColor color = FieldColor::Green;  // kMinorUpdate: the color
  double ratio_share = 0;            // kMinorUpdate: its last eq.-4 ratio over the reference
  std::size_t samples = 0;           // kMinorUpdate: pixels merged
  std::string message;               // one line for people
};

// One 0.5 s test, for the daemon's trace: dAvg and bound against every known illumination and Ê.
struct IlluminationTestRecord {
  double time_s = 0;
  std::size_t current = 0;  // before the decision
  illumination::IlluminationDecision decision;
  int agreeing_tests = 0;   // consecutive tests out of the current light's range, this one included (0: a stay)
  bool acted = false;       // the change was confirmed and carried out
};

// What one frame did. Refers to the adapter's buffers, valid until its next observe().
struct AdaptationStep {
  std::span<const AdaptationEvent> events;
  const IlluminationTestRecord* test = nullptr;  // when this frame was tested
  bool map_changed = false;                      // map() is another table than before this frame
};

// Learns the colors and the statistics of a new illumination (Algorithm 1 lines 26–27): the planned
// learning session drives the robot and returns what it learned. Called from observe(), on the robot's time.
class IlluminationLearner {
 public:
  virtual ~IlluminationLearner() = default;
  // nullopt when learning failed; `index` is the number the new illumination will get.
  virtual std::optional<KnownIllumination> learn_new_illumination(double time_s, std::size_t index) = 0;
  // Called when the tests confirmed a new illumination, before learning it: frames of other views from where
  // the robot stands (confirmation_look()), each tested as the 0.5 s tests are; the events then carry the
  // last view's time. A view within range of the light in use (or Ê) means the tests saw a close-up of a
  // landmark, not another lamp: nothing is learned (kNotConfirmed). A view within another known light's range
  // switches to it. Empty (the default): the tests decide alone.
  virtual std::vector<CameraFrame> confirmation_views(double /*time_s*/) { return {}; }
};

// Not thread-safe. The map() reference stays valid (same object) for the adapter's life; its contents change
// only inside observe() (so a pointer to it can be handed to a loop that segments with it).
class IlluminationAdapter {
 public:
  // `current` indexes `known`; `learner` may be null (a new light is then reported, not learned) and must
  // outlive the adapter. Throws std::invalid_argument for invalid options, an empty `known`, a bad index.
  IlluminationAdapter(std::vector<KnownIllumination> known, std::size_t current,
                      const IlluminationAdapterOptions& options = {}, IlluminationLearner* learner = nullptr);

  // After the frame at `time_s` was segmented with map() into `labels` and its objects recognised.
  AdaptationStep observe(const color::YccImage& frame, const color::LabelImage& labels,
                         const vision::FrameObjects& objects, double time_s);

  // minorUpdate() of Algorithm 1 line 8 on given pixels: merges a model of `samples` (>= 2) into `color`'s
  // model (eq. 5 / eq. 6), rebuilds the map and revises Ê with `frame`. observe() calls it with the
  // detector's pixels; a color the map has no model for is left alone (nullopt).
  std::optional<AdaptationEvent> minor_update(FieldColor color, std::span<const cv::Vec3b> samples,
                                              const color::YccImage& frame, double time_s);

  const color::ColorMap& map() const { return map_; }
  std::span<const KnownIllumination> known() const { return known_; }
  std::size_t current() const { return current_; }
  // Ê: present after a minor update, until another illumination is adopted.
  const illumination::IlluminationModel* tracked() const { return tracked_ ? &*tracked_ : nullptr; }
  const MinorChangeDetector& minor_detector() const { return detector_; }
  const IlluminationAdapterOptions& options() const { return options_; }
  std::size_t minor_updates() const { return minor_updates_; }

 private:
  illumination::IlluminationDecision decide(const color::YccImage& frame) const;
  void test_illumination(const color::YccImage& frame, double time_s);
  // The learner's look before a new illumination is learned; true when it settled the change (events added).
  // `seen` gets the views' dAvg against the current light, for the new illumination's message.
  bool look_settles_it(std::span<const CameraFrame> views, double time_s, std::string& seen);
  void switch_to(std::size_t index, double time_s, const illumination::IlluminationDecision& decision,
                 const char* after);
  void adopt(std::size_t index);
  bool in_range_of_map_in_use(const color::YccImage& frame) const;

  IlluminationAdapterOptions options_;
  IlluminationLearner* learner_;
  std::vector<KnownIllumination> known_;
  std::size_t current_;
  color::ColorMap map_;
  std::optional<illumination::IlluminationModel> tracked_;
  MinorChangeDetector detector_;
  double next_test_s_;
  bool tested_ = false;
  IlluminationTestRecord test_;
  // Consecutive tests out of the current light's range, and the latest known light one of them fitted.
  int pending_count_ = 0;
  std::optional<std::size_t> switch_candidate_;
  bool reported_unlearned_ = false;  // a failed learning is reported once until the light matches again
  std::vector<AdaptationEvent> events_;
  bool map_changed_ = false;
  std::size_t minor_updates_ = 0;
};

}  // namespace autocolor::agent
