#pragma once
// A learning session (Algorithm 2 line 9, Algorithm 1 lines 2-3): green and white by scanning in place at the
// start pose (turning in place and scanning again when the scan finds too little white), then each planned
// (pose, color) step through an agent::Robot: walk there from the believed pose, point the head at the color's
// best band, take samples over a few frames, fit the color, rebuild the map; when the look gives too few, look
// again from nearby, and when that fails too, plan the rest again (given a Replanner). Later frames check the colors learned so far on their objects in view, and once the plan is
// done each is looked at on another of its objects, from another side: a view in a light the model misses joins
// it (appearance_review.hpp). A uniform sample of all its frames gives the illumination's (r, g) histograms. Time
// is the robot's.

#include <cstddef>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "core/agent/robot.hpp"
#include "core/illumination/rg_histogram.hpp"
#include "core/learning/appearance_review.hpp"
#include "core/learning/gaze.hpp"
#include "core/learning/learned_colors.hpp"
#include "core/learning/pose_tracker.hpp"
#include "core/learning/sample_extraction.hpp"
#include "core/world/field.hpp"
#include "core/world/route.hpp"

namespace autocolor::learning {

// Where a session begins. Table I's robot stands at the paper's known start pose: no uncertainty, the start scan
// takes the structure as placed. A daemon relearning a light starts wherever its filter believes it stands,
// some centimetres off: with that spread white's scan registers and erodes its regions as a planned look does
// (taken as exact, a white pole's region a few pixels beside the pole taught white the wall behind it).
struct SessionStart {
  SessionStart(const world::Pose2D& known) : pose(known) {}  // NOLINT(google-explicit-constructor): the paper's case
  SessionStart(const world::Pose2D& believed, const PoseUncertainty& spread) : pose(believed), uncertainty(spread) {}
  bool known_exactly() const { return uncertainty.position_mm == 0 && uncertainty.heading_rad == 0; }
  world::Pose2D pose;
  PoseUncertainty uncertainty;  // zero: known exactly
};

// One planned step: go to `target` and learn `color` there.
struct LearningStep {
  world::Pose2D target;
  FieldColor color = FieldColor::Yellow;
};

struct StepOutcome {
  std::size_t index = 0;              // in the session: scans first, then the planned steps
  FieldColor color = FieldColor::Green;
  bool scanned = false;               // learned by scanning in place at the start pose
  std::optional<world::Pose2D> target;  // a planned step's target
  world::Pose2D believed_pose;        // when it looked
  PoseUncertainty uncertainty;        // of the believed pose when it looked
  bool learned = false;
  Rejection rejection = Rejection::None;  // of the last frame rejected (None when every frame gave samples)
  std::string message;                // the last extraction's message, or what went wrong
  std::size_t samples = 0;            // pixels the model was fitted on (before subsampling)
  int frames_looked = 0, frames_accepted = 0;
  bool anchored = false;              // a known band registered the region in an accepted frame
  int replan = 0;                     // 0: of the first plan; k: of the k-th plan made after a failed step
  std::string model;                  // "gaussian" or "histogram" when learned
  double started_s = 0, finished_s = 0;  // robot time
};

// A learned color seen later in a light its model missed, and refitted with those samples (appearance_review.hpp).
struct ColorExtension {
  FieldColor color = FieldColor::Yellow;
  std::string message;  // the surface and the check
  std::size_t samples = 0;
  double at_s = 0;      // robot time
  world::Pose2D believed_pose;
};

// A planned step that ended without its color: the rest of the learning is planned again from where the robot
// then stands (its believed pose after looking around), with the colors learned so far, sending it to none of the
// failed steps' places for their colors. A plan is open loop (Algorithm 2 line 9) and its statistics are the
// training phase's: a bag or a robot standing in front of the one band a cell sees is met only when looking.
struct ReplanRequest {
  world::Pose2D believed;
  std::vector<FieldColor> known;     // learned so far, the scanned colors included
  std::vector<LearningStep> failed;  // every planned step that failed so far, the latest last
};
// The steps that learn the colors still unknown; none when no plan is likely enough to succeed (the session then
// goes on with the steps it had).
using Replanner = std::function<std::vector<LearningStep>(const ReplanRequest&)>;

struct SessionOptions {
  std::vector<double> scan_pans_rad = {-1.2, -0.8, -0.4, 0.0, 0.4, 0.8, 1.2};
  std::vector<double> scan_tilts_rad = {-0.2, -0.6};  // far (poles, lines) and near (wide lines, carpet)
  int frames_per_scan_pan = 2;
  int frames_per_look = 4;
  int max_settle_frames = 30;           // the head reaches its target within this many frames, or looks anyway
  double settled_head_rad = 0.02;
  double max_walk_s = 90;               // a walk not done by then is stopped where it is
  // Walks go around the field's objects by way of the router's waypoints, each leg re-routed from the belief
  // where the last one ended and at most max_leg_mm long; a walk takes at most this many legs before heading
  // straight for its target. A leg is walked open loop from the legs' odometry, and over heldout-10's 5 m leg
  // the gait's drift took the body 320 mm off its line into a robot, which the legs went on measuring as steps:
  // the belief ran 1.2 m ahead of the body.
  world::RouteOptions route;
  double max_leg_mm = 1000;
  int max_route_legs = 12;
  // On arriving, before the look, the robot looks around where it stands so that the tracker corrects what the
  // walk left (a 17° heading error put a pink band's anchor beyond the anchor search): the head at each of these
  // pans, at a tilt that sees the lines and the landmarks, for a few frames each.
  std::vector<double> localize_pans_rad = {-0.9, 0.0, 0.9};
  double localize_tilt_rad = -0.25;
  int frames_per_localize_pan = 3;
  // The gait's slip is open loop: a walk the odometry calls done left the robot 530 mm short of a pink step's
  // target, where no pink band was in view. When the tracker, after looking around, puts the robot farther
  // than this from the target, it walks there again from its corrected belief (at most this many times).
  int max_corrective_walks = 2;
  double arrival_tolerance_mm = 150, arrival_tolerance_rad = 0.17;
  int max_relooks = 1;  // looks again after looking around when a look gave too few samples
  // Still too few: the plan's cell is 600 mm wide and the robot stands where its walk ended, where another
  // robot can hide the band the cell's centre saw past (heldout-10: pink 43-53% behind a defender). It walks to
  // the pose near the target, within this reach on a lattice of this step and these turns, from which the
  // structure predicts the most samples (choose_gaze), up to this many (the one nearest the target of those that
  // predict as many), and looks from there (at most this many times). Without the cap it took heldout-10's pink
  // from 0.35 m, the band filling the view beside a defender, and learned what the map then called pink nowhere.
  double reposition_reach_mm = 400, reposition_step_mm = 200;
  double reposition_enough_samples = 1000;
  std::vector<double> reposition_turns_rad = {-0.3, 0.0, 0.3};
  int max_repositions = 1;
  int max_replans = 2;  // plans again after a failed step at most this many times (when given a Replanner)
  // Each planned pose's frames also add white (lines, poles) to the scanned white samples, and white is refitted
  // on them all, when the extraction needed at most this margin (the pose was known well there).
  int max_pooled_white_margin_px = 4;
  // A start scan with at least this many white samples from the lines is kept as white's model and nothing is
  // pooled (in the challenge configurations, scans of 1649 and 12253 samples gave 99.7-100% white recall on their
  // own and 83-98% after pooled refits; scans of 139 and 412 gave 61-83% alone and 86-98% pooled).
  std::size_t trusted_scanned_white_samples = 1000;
  // A start scan that gives too few white samples on the lines to learn white turns the body in place to the best
  // of this many evenly spaced headings (by the lines the structure predicts the scan sees there) and scans again;
  // 0 or 1: no turn.
  int line_scan_headings = 8;
  // That scan takes the position as the start's, this sure (a turn in place shuffles the feet a few mm), and the
  // tracker's heading with its spread (the view registration takes out the heading error).
  double turned_position_sd_mm = 20;
  world::HeadAngles walking_head{0.0, -0.1};
  std::size_t max_illumination_histograms = 50;  // a uniform sample of all the session's frames
  world::HeadGeometry head_geometry;
  ExtractionOptions extraction;
  FitOptions fit;
  GazeOptions gaze;
  // Every frame looking around or at a later step checks the planned colors learned so far against their objects
  // in view; once the plan is done the robot looks around once more to check them all.
  ReviewOptions review;

  std::string validation_error() const;  // empty when valid
};

struct SessionResult {
  LearnedColors colors;
  std::vector<StepOutcome> steps;
  std::vector<ColorExtension> extensions;
  std::vector<illumination::RgPdf> illumination_histograms;  // Algorithm 1 line 3
  double robot_seconds = 0;   // from the session's start to its end, robot time
  std::size_t frames = 0;
  world::Pose2D believed_pose;  // at the end
};

using StepCallback = std::function<void(const StepOutcome&)>;

// The robot must stand at `start.pose` (the tracker starts there); frames come through the tracker, commands go to
// `robot` (the one the tracker takes its frames from). Without `replan` the plan runs open loop, as the paper's.
// Throws std::runtime_error when the robot's camera ends mid-session, std::invalid_argument for invalid options.
// Randomness only from `rng`.
SessionResult run_learning_session(agent::Robot& robot, const world::FieldStructure& field, const SessionStart& start,
                                   std::span<const LearningStep> plan, PoseTracker& tracker,
                                   const SessionOptions& options, std::mt19937_64& rng,
                                   const StepCallback& on_step = {}, const Replanner& replan = {});

}  // namespace autocolor::learning
