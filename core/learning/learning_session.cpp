#include "core/learning/learning_session.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <set>
#include <stdexcept>
#include <variant>

#include "core/learning/internal/view_pool.hpp"
#include "core/learning/review_view.hpp"

namespace autocolor::learning {

std::string SessionOptions::validation_error() const {
  if (scan_pans_rad.empty() || scan_tilts_rad.empty()) return "scan_pans_rad and scan_tilts_rad must not be empty";
  if (frames_per_scan_pan < 1 || frames_per_look < 1) return "frames_per_scan_pan and frames_per_look must be >= 1";
  if (frames_per_localize_pan < 0) return "frames_per_localize_pan must be >= 0";
  if (max_corrective_walks < 0 || !(arrival_tolerance_mm > 0) || !(arrival_tolerance_rad > 0))
    return "max_corrective_walks must be >= 0, the arrival tolerances > 0";
  if (max_settle_frames < 0 || !(settled_head_rad > 0)) return "max_settle_frames must be >= 0, settled_head_rad > 0";
  if (!(max_walk_s > 0)) return "max_walk_s must be > 0";
  if (max_route_legs < 1 || !(max_leg_mm > 0)) return "max_route_legs must be >= 1, max_leg_mm > 0";
  if (std::string error = route.validation_error(); !error.empty()) return "route: " + error;
  if (trusted_scanned_white_samples < 1) return "trusted_scanned_white_samples must be >= 1";
  if (!(turned_position_sd_mm >= 0)) return "turned_position_sd_mm must be >= 0";
  if (line_scan_headings < 0 || max_relooks < 0) return "line_scan_headings and max_relooks must be >= 0";
  if (max_replans < 0) return "max_replans must be >= 0";
  if (max_repositions < 0 || !(reposition_reach_mm >= 0) || !(reposition_step_mm > 0) || reposition_turns_rad.empty() ||
      !(reposition_enough_samples >= static_cast<double>(extraction.min_pixels)))
    return "max_repositions and reposition_reach_mm must be >= 0, reposition_step_mm > 0, reposition_turns_rad not "
           "empty, reposition_enough_samples >= extraction.min_pixels";
  if (std::string error = extraction.validation_error(); !error.empty()) return "extraction: " + error;
  if (std::string error = fit.map.validation_error(); !error.empty()) return "fit.map: " + error;
  if (std::string error = review.validation_error(); !error.empty()) return "review: " + error;
  return {};
}

namespace {

class Session {
 public:
  Session(agent::Robot& robot, const world::FieldStructure& field, PoseTracker& tracker, const SessionOptions& options,
          std::mt19937_64& rng, const StepCallback& on_step, const Replanner& replan)
      : robot_(robot),
        field_(field),
        router_(field, options.route),
        intrinsics_(robot.describe().intrinsics),
        tracker_(tracker),
        options_(options),
        rng_(rng),
        on_step_(on_step),
        replan_(replan),
        result_{LearnedColors(options.fit), {}, {}, {}, 0, 0, {}} {}

  SessionResult run(const SessionStart& start, std::span<const LearningStep> plan) {
    const double started = robot_.now();
    start_ = start;
    tracker_.start_at(start.pose);
    for (FieldColor color : {FieldColor::Green, FieldColor::White}) scan(color);
    run_plan(plan);
    if (options_.review.enabled) review_other_objects();
    robot_.set_head(options_.walking_head);
    result_.robot_seconds = robot_.now() - started;
    result_.believed_pose = tracker_.pose();
    return std::move(result_);
  }

 private:
  agent::CameraFrame frame() {
    std::optional<agent::CameraFrame> frame = tracker_.next_frame(result_.colors.map());
    if (!frame) throw std::runtime_error("learning session: the robot's camera ended mid-session");
    ++result_.frames;
    sample_for_illumination(frame->image);
    return std::move(*frame);
  }

  // A uniform sample of the session's frames (reservoir sampling), so the illumination's statistics cover the
  // walks and every look, not only the first seconds at the start pose: statistics of the start scan alone
  // made the adapter find the same light out of range once the robot saw the field from elsewhere.
  void sample_for_illumination(const color::YccImage& image) {
    std::vector<illumination::RgPdf>& kept = result_.illumination_histograms;
    ++illumination_candidates_;
    std::size_t slot = kept.size();
    if (kept.size() >= options_.max_illumination_histograms) {
      slot = std::uniform_int_distribution<std::size_t>(0, illumination_candidates_ - 1)(rng_);
      if (slot >= kept.size()) return;
    }
    const illumination::RgHistogram histogram = illumination::rg_histogram(image);
    if (histogram.pixel_count() == 0) return;
    if (slot == kept.size()) {
      kept.push_back(histogram.pdf());
    } else {
      kept[slot] = histogram.pdf();
    }
  }

  KnownColors known_colors() const {
    KnownColors known(result_.colors.map());
    for (std::size_t label = 0; label < color::kFieldColorCount; ++label)
      known.fitted_samples[label] = result_.colors.fitted_samples(static_cast<FieldColor>(label));
    return known;
  }

  // Points the head and waits until the joints report it there (or the wait runs out).
  void settle_head(const world::HeadAngles& head) {
    robot_.set_head(head);
    for (int i = 0; i < options_.max_settle_frames; ++i) {
      const agent::CameraFrame seen = frame();
      if (std::abs(seen.head.pan - head.pan) < options_.settled_head_rad &&
          std::abs(seen.head.tilt - head.tilt) < options_.settled_head_rad)
        return;
    }
  }

  // Every frame away from the start scan (at planned poses, looking around, closing looks): the planned colors'
  // review, and the lines and poles seen from there for white's pool. The structure is rendered and the frame
  // classified once for all of them, with the map as it was when the frame came, before any refit.
  void review_frame(const agent::CameraFrame& seen) {
    std::vector<FieldColor> colors = reviewed_colors();
    const bool pooling = result_.colors.knows(FieldColor::White) && pools_white();
    if (pooling) colors.push_back(FieldColor::White);
    if (colors.empty()) return;
    const BelievedView view{tracker_.pose(), seen.head, tracker_.uncertainty(), options_.head_geometry};
    std::vector<std::vector<ExtractionResult>> views =
        extract_each_surface(field_, intrinsics_, view, seen.image, colors, known_colors(), options_.extraction);
    if (pooling) {
      pool_white(views.back());
      views.pop_back();
      colors.pop_back();
    }
    review_learned_colors(colors, views);
  }

  // Only from a well-registered view: a white region misplaced by pose error would teach white the carpet. Lines
  // found by the carpet are the pixels near them that the known carpet and objects are not, whatever the reach.
  void pool_white(std::vector<ExtractionResult>& surfaces) {
    const ExtractionResult* white = most_samples_taken(surfaces);
    if (white && (white->found_by_carpet ||
                  std::max(white->margin_x_px, white->margin_y_px) <= options_.max_pooled_white_margin_px))
      white_pool_.add(white->samples);
  }

  // Samples `color` in one frame into `samples`, keeping the outcome's counts. `standing`: the robot has not
  // moved from the start, so the pose is the start's and as sure as it, whatever the tracker's spread.
  // Returns the frame's extraction of `color` (its samples are added to `samples` when it is accepted).
  ExtractionResult sample_frame(FieldColor color, StepOutcome& outcome, internal::ViewPool& samples,
                                const std::optional<SessionStart>& standing = std::nullopt) {
    const agent::CameraFrame seen = frame();
    if (!outcome.scanned) review_frame(seen);
    const BelievedView view{standing ? standing->pose : tracker_.pose(), seen.head,
                            standing ? standing->uncertainty : tracker_.uncertainty(), options_.head_geometry};
    ExtractionResult extraction =
        extract_color_samples(field_, intrinsics_, view, seen.image, color, known_colors(), options_.extraction);
    ++outcome.frames_looked;
    outcome.message = extraction.message;
    if (!extraction.ok()) {
      outcome.rejection = extraction.rejection;
      return extraction;
    }
    ++outcome.frames_accepted;
    outcome.anchored = outcome.anchored || extraction.anchored;
    if (!outcome.scanned) {
      learned_from_[color::label_of(color)].insert(extraction.surface.object);
      std::vector<double>& sights = sights_[color::label_of(color)];
      if (sights.empty()) sights.push_back(sight_bearing(field_, extraction.surface.object, view.body));
    }
    samples.add(extraction.samples);
    return extraction;
  }

  // The samples of the views that agree (agreeing_views): a view registered onto another surface is dropped.
  // Views of one surface may differ in chroma by as much as one view's set may spread (max_chroma_sd).
  internal::AgreedSamples agreeing(const internal::ViewPool& pool) const {
    return pool.agreeing(options_.extraction.outlier_sds, options_.extraction.max_shading_share,
                         options_.extraction.face_chroma_share, options_.extraction.max_chroma_sd);
  }

  void finish(StepOutcome& outcome, const internal::ViewPool& pool) {
    internal::AgreedSamples agreed = agreeing(pool);
    if (agreed.dropped_views > 0)
      outcome.message += "; " + std::to_string(agreed.dropped_views) + " view(s) unlike the others dropped";
    if (outcome.frames_accepted > 0 && agreed.samples.size() >= options_.extraction.min_pixels) {
      const color::ModelChoice& choice = result_.colors.learn(outcome.color, agreed.samples, rng_);
      outcome.learned = true;
      outcome.samples = agreed.samples.size();
      outcome.model = std::holds_alternative<color::GaussianModel>(choice.model) ? "gaussian" : "histogram";
      if (!outcome.scanned) appearances_[color::label_of(outcome.color)] = {std::move(agreed.samples)};
    }
    outcome.finished_s = robot_.now();
    result_.steps.push_back(outcome);
    if (on_step_) on_step_(outcome);
  }

  StepOutcome begin(FieldColor color) {
    StepOutcome outcome;
    outcome.index = result_.steps.size();
    outcome.color = color;
    outcome.started_s = robot_.now();
    return outcome;
  }

  // Returns how many of the samples came from the lines.
  std::size_t pan_scan(FieldColor color, StepOutcome& outcome, internal::ViewPool& samples,
                       const std::optional<SessionStart>& standing) {
    std::size_t from_lines = 0;
    for (double tilt : options_.scan_tilts_rad)
      for (double pan : options_.scan_pans_rad) {
        settle_head({pan, tilt});
        for (int i = 0; i < options_.frames_per_scan_pan; ++i) {
          const ExtractionResult extraction = sample_frame(color, outcome, samples, standing);
          if (extraction.ok() && extraction.surface.kind == SurfaceKind::Line) from_lines += extraction.samples.size();
        }
      }
    return from_lines;
  }

  // Green from the carpet and white from the lines, panning the head at the start pose. White is placed as surely
  // as the start is known: its lines and poles are a few pixels wide, and a few centimetres put them beside
  // themselves. The carpet fills most of every scan frame, so its start is taken as exact: what a belief misplaces
  // is a fringe the robust fit drops, while the margin a believed start needs (45-63 px from 40-46 mm and 3-4°,
  // nothing known to register by) rejected the carpet or left it a few hundred pixels (daemon, two of five cases).
  // A start that shows no line near enough for white (all of them behind it, or too thin after the margin)
  // turns in place to where the structure puts the most and scans again: the turn keeps the position, and the
  // view registration takes out the heading error the turn leaves. What counts is the white of the lines, most of
  // the field's white: under heldout-14's overhead floodlights a scan that saw only the beacons' poles (lit by the
  // fill alone, a quarter of the light) learned a white that missed the clipped, bluish lines (recall 0.25).
  void scan(FieldColor color) {
    StepOutcome outcome = begin(color);
    outcome.scanned = true;
    internal::ViewPool samples;
    const SessionStart standing = color == FieldColor::Green ? SessionStart(start_.pose) : start_;
    std::size_t from_lines = pan_scan(color, outcome, samples, standing);
    outcome.believed_pose = standing.pose;
    outcome.uncertainty = standing.uncertainty;
    if (color == FieldColor::White && from_lines < options_.extraction.min_pixels) {
      const std::optional<double> heading =
          choose_line_scan_heading(field_, intrinsics_, options_.head_geometry, start_.pose, options_.scan_pans_rad,
                                   options_.scan_tilts_rad, options_.extraction.margin_px, options_.line_scan_headings);
      if (heading) {
        walk_to({start_.pose.x, start_.pose.y, *heading});
        // The turn kept the position; the tracker, with only the carpet to see, spread it as after a walk (72 mm
        // after heldout-6's 187° turn, which moved the body 4 mm): a margin that left no line to sample.
        const SessionStart turned(
            {start_.pose.x, start_.pose.y, tracker_.pose().theta},
            {std::max(start_.uncertainty.position_mm, options_.turned_position_sd_mm), tracker_.uncertainty().heading_rad});
        from_lines += pan_scan(color, outcome, samples, turned);
        outcome.believed_pose = turned.pose;
        outcome.uncertainty = turned.uncertainty;
      }
    }
    if (color == FieldColor::White) {
      white_pool_ = samples;
      scanned_line_white_samples_ = from_lines;
    }
    finish(outcome, samples);
  }

  // White seen from one pose covers too few of its looks (near and far lines, poles): when the start scan found
  // little white on the lines, every planned pose adds its white to the pool and white is refitted on all of it. A
  // scan with plenty of it (taken at the exact start pose) is kept: refits on pooled samples then only lost recall.
  bool pools_white() const { return scanned_line_white_samples_ < options_.trusted_scanned_white_samples; }

  void refit_white(std::size_t pooled_before) {
    if (white_pool_.sample_count() > pooled_before && result_.colors.knows(FieldColor::White)) {
      const internal::AgreedSamples agreed = agreeing(white_pool_);
      result_.colors.learn(FieldColor::White, agreed.samples, rng_);
    }
  }

  void walk_to(const world::Pose2D& target) {
    for (int leg = 1; leg < options_.max_route_legs; ++leg) {
      const world::Pose2D next =
          world::shortened_leg(tracker_.pose(), world::next_leg(router_, tracker_.pose(), target), options_.max_leg_mm);
      walk_leg(next);
      if (next.x == target.x && next.y == target.y) return;
    }
    walk_leg(target);
  }

  void walk_leg(const world::Pose2D& target) {
    robot_.set_head(options_.walking_head);
    robot_.walk(agent::WalkCommand::absolute(target, tracker_.pose()));
    tracker_.on_walk_started();
    const double walk_started = robot_.now();
    while (robot_.is_walking()) {
      if (robot_.now() - walk_started > options_.max_walk_s) {
        robot_.stop_walking();
        break;
      }
      frame();
    }
  }

  // Whether the tracker believes the robot is where the step wants it.
  bool arrived_at(const world::Pose2D& target) const {
    const world::Pose2D off = world::between(target, tracker_.pose());
    return std::hypot(off.x, off.y) <= options_.arrival_tolerance_mm &&
           std::abs(off.theta) <= options_.arrival_tolerance_rad;
  }

  void look_around() {
    for (double pan : options_.localize_pans_rad) {
      settle_head({pan, options_.localize_tilt_rad});
      for (int i = 0; i < options_.frames_per_localize_pan; ++i) review_frame(frame());
    }
  }

  // The planned colors whose appearances the review still collects.
  std::vector<FieldColor> reviewed_colors() const {
    std::vector<FieldColor> reviewed;
    if (!options_.review.enabled || !result_.colors.map()) return reviewed;
    for (std::size_t label = 0; label < appearances_.size(); ++label)
      if (!appearances_[label].empty() &&
          appearances_[label].size() < static_cast<std::size_t>(options_.review.max_appearances))
        reviewed.push_back(static_cast<FieldColor>(label));
    return reviewed;
  }

  // A planned color's objects in view in a light its model misses: refit it on all its appearances. `views` holds
  // each reviewed color's surfaces in the frame.
  void review_learned_colors(std::span<const FieldColor> reviewed,
                             const std::vector<std::vector<ExtractionResult>>& views) {
    for (std::size_t i = 0; i < reviewed.size(); ++i) {
      const FieldColor color = reviewed[i];
      std::vector<std::vector<cv::Vec3b>>& appearances = appearances_[color::label_of(color)];
      for (const ExtractionResult& extraction : views[i]) {
        if (appearances.size() >= static_cast<std::size_t>(options_.review.max_appearances)) break;
        if (!extraction.ok()) continue;
        const AppearanceCheck check =
            check_appearance(extraction, color, *result_.colors.map(), appearances.front(), options_.review);
        if (!check.new_appearance) continue;
        appearances.push_back(extraction.samples);
        result_.colors.learn(color, balanced(appearances), rng_);
        result_.extensions.push_back({color, extraction.message + "; " + check.message, extraction.samples.size(),
                                      robot_.now(), tracker_.pose()});
      }
    }
  }

  // Once the plan is done: each planned color is looked at on objects it was not learned from, from the sides most
  // unlike those it was seen from (under a low sun the side turned away is another color), walking there unless a
  // turn in place shows it.
  void review_other_objects() {
    const std::size_t pooled_before = white_pool_.sample_count();
    for (std::size_t label = 0; label < appearances_.size(); ++label) {
      if (appearances_[label].empty() || sights_[label].empty()) continue;
      const FieldColor color = static_cast<FieldColor>(label);
      GazeOptions others = options_.gaze;
      others.skipped_objects.assign(learned_from_[label].begin(), learned_from_[label].end());
      for (int look = 0; look < options_.review.closing_looks; ++look) {
        const std::optional<ReviewCandidate> view = review_view(color, others, sights_[label]);
        if (!view) break;
        go_to(view->pose);
        const std::optional<Gaze> gaze = choose_gaze(field_, intrinsics_, options_.head_geometry, tracker_.pose(),
                                                     tracker_.uncertainty(), color, result_.colors,
                                                     options_.extraction, others);
        if (!gaze) break;
        sights_[label].push_back(sight_bearing(field_, gaze->object, tracker_.pose()));
        settle_head(gaze->head);
        for (int i = 0; i < options_.frames_per_look; ++i) review_frame(frame());
      }
    }
    refit_white(pooled_before);
  }

  // Where to look at `color` again on the objects `gaze` does not skip (review_view.hpp), predicted with the
  // tracker's present uncertainty; a pose facing an object looks at that object only.
  std::optional<ReviewCandidate> review_view(FieldColor color, const GazeOptions& gaze, std::span<const double> seen) const {
    const ReviewLookModel model{field_, intrinsics_, options_.head_geometry, tracker_.uncertainty(), color,
                                result_.colors, options_.extraction, gaze};
    const ReviewPrediction predict = [&](const ReviewCandidate& candidate) {
      return predict_review_look(model, candidate, seen, options_.review.min_expected_samples);
    };
    return choose_review_view(
        review_candidates(field_, router_, tracker_.pose(), color, gaze.skipped_objects, seen, options_.review),
        predict, options_.review.sight_tolerance_rad);
  }

  // All appearances of a color, each at most the review's share.
  std::vector<cv::Vec3b> balanced(const std::vector<std::vector<cv::Vec3b>>& appearances) {
    std::vector<cv::Vec3b> samples;
    for (const std::vector<cv::Vec3b>& appearance : appearances)
      std::sample(appearance.begin(), appearance.end(), std::back_inserter(samples),
                  options_.review.samples_per_appearance, rng_);
    return samples;
  }

  // Walks to `target`, looks around, and walks again from the corrected belief while it is not there.
  void go_to(const world::Pose2D& target) {
    walk_to(target);
    look_around();
    for (int walk = 0; walk < options_.max_corrective_walks && !arrived_at(target); ++walk) {
      walk_to(target);
      look_around();
    }
  }

  // Looks for `color` from where the robot stands until it has enough samples: a look whose every frame was
  // rejected was taken from a wrong belief (a known band not where it was predicted), so it looks around once
  // more, so the tracker corrects it, and looks again.
  void look_for(FieldColor color, StepOutcome& outcome, internal::ViewPool& samples) {
    for (int look = 0; look <= options_.max_relooks && samples.sample_count() < options_.extraction.min_pixels; ++look) {
      if (look > 0) look_around();
      const std::optional<Gaze> gaze = choose_gaze(field_, intrinsics_, options_.head_geometry, tracker_.pose(),
                                                   tracker_.uncertainty(), color, result_.colors, options_.extraction,
                                                   options_.gaze);
      if (!gaze) {
        outcome.rejection = Rejection::NotInView;
        outcome.message = std::string("no ") + std::string(color::name_of(color)) + " band can be brought into view";
        return;
      }
      settle_head(gaze->head);
      for (int i = 0; i < options_.frames_per_look; ++i) sample_frame(color, outcome, samples);
    }
  }

  // The standable pose near `target` from which the structure predicts the most samples of `color` with the
  // tracker's present uncertainty; nothing when none is predicted to give enough.
  std::optional<world::Pose2D> nearby_view(const world::Pose2D& target, FieldColor color) const {
    std::optional<world::Pose2D> best;
    double best_samples = static_cast<double>(options_.extraction.min_pixels) - 1;
    const int steps = static_cast<int>(std::floor(options_.reposition_reach_mm / options_.reposition_step_mm));
    for (int i = -steps; i <= steps; ++i)
      for (int j = -steps; j <= steps; ++j) {
        const Eigen::Vector2d position(target.x + i * options_.reposition_step_mm, target.y + j * options_.reposition_step_mm);
        if ((position - target.position()).norm() > options_.reposition_reach_mm || !router_.can_stand(position)) continue;
        for (double turn : options_.reposition_turns_rad) {
          const world::Pose2D pose{position.x(), position.y(), world::normalize_angle(target.theta + turn)};
          const std::optional<Gaze> gaze = choose_gaze(field_, intrinsics_, options_.head_geometry, pose,
                                                       tracker_.uncertainty(), color, result_.colors,
                                                       options_.extraction, options_.gaze);
          if (!gaze) continue;
          const double samples = std::min(gaze->expected_samples, options_.reposition_enough_samples);
          const double off = (position - target.position()).norm();
          if (samples > best_samples || (samples == best_samples && best && off < (best->position() - target.position()).norm()))
            best_samples = samples, best = pose;
        }
      }
    return best;
  }

  // The plan's steps in turn; after a failed step, the rest from a new plan when the replanner gives one.
  void run_plan(std::span<const LearningStep> plan) {
    std::vector<LearningStep> pending(plan.begin(), plan.end());
    std::vector<LearningStep> failed;
    int replans = 0;
    for (std::size_t next = 0; next < pending.size();) {
      const LearningStep step = pending[next++];
      if (move_and_learn(step, replans) || !replan_ || replans == options_.max_replans) continue;
      failed.push_back(step);
      std::vector<LearningStep> again = replan_({tracker_.pose(), known_color_list(), failed});
      if (again.empty()) continue;
      ++replans;
      pending = std::move(again);
      next = 0;
    }
  }

  std::vector<FieldColor> known_color_list() const {
    std::vector<FieldColor> known;
    for (std::size_t label = 0; label < color::kFieldColorCount; ++label)
      if (result_.colors.knows(static_cast<FieldColor>(label))) known.push_back(static_cast<FieldColor>(label));
    return known;
  }

  // Returns whether the step learned its color.
  bool move_and_learn(const LearningStep& step, int replan) {
    StepOutcome outcome = begin(step.color);
    outcome.replan = replan;
    outcome.target = step.target;
    const std::size_t pooled_before = white_pool_.sample_count();
    go_to(step.target);
    internal::ViewPool samples;
    look_for(step.color, outcome, samples);
    for (int move = 0; move < options_.max_repositions && samples.sample_count() < options_.extraction.min_pixels; ++move) {
      const std::optional<world::Pose2D> nearby = nearby_view(step.target, step.color);
      if (!nearby) break;
      go_to(*nearby);
      look_for(step.color, outcome, samples);
    }
    outcome.believed_pose = tracker_.pose();
    outcome.uncertainty = tracker_.uncertainty();
    refit_white(pooled_before);
    finish(outcome, samples);
    return result_.steps.back().learned;
  }

  agent::Robot& robot_;
  const world::FieldStructure& field_;
  world::Router router_;
  const world::CameraIntrinsics intrinsics_;
  PoseTracker& tracker_;
  const SessionOptions& options_;
  std::mt19937_64& rng_;
  const StepCallback& on_step_;
  const Replanner& replan_;
  SessionResult result_;
  SessionStart start_{world::Pose2D{}};
  internal::ViewPool white_pool_;
  // Per label, the samples of each appearance of a planned color, its first look's first.
  std::array<std::vector<std::vector<cv::Vec3b>>, color::kFieldColorCount> appearances_;
  std::array<std::set<int>, color::kFieldColorCount> learned_from_;  // per label, the objects its looks sampled
  // Per label, the sight bearings (review_view.hpp) a planned color was seen from: its first look's, then each
  // closing look's.
  std::array<std::vector<double>, color::kFieldColorCount> sights_;
  std::size_t scanned_line_white_samples_ = 0;
  std::size_t illumination_candidates_ = 0;  // frames offered to the illumination's sample so far
};

}  // namespace

SessionResult run_learning_session(agent::Robot& robot, const world::FieldStructure& field, const SessionStart& start,
                                   std::span<const LearningStep> plan, PoseTracker& tracker,
                                   const SessionOptions& options, std::mt19937_64& rng, const StepCallback& on_step,
                                   const Replanner& replan) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("learning session options: " + error);
  return Session(robot, field, tracker, options, rng, on_step, replan).run(start, plan);
}

}  // namespace autocolor::learning
