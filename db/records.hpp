#pragma once
// What the store keeps, as plain values. Times come from the caller: the store never reads a clock.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/color/color_map.hpp"
#include "core/color/lens_calibration.hpp"
#include "core/illumination/illumination_model.hpp"

namespace autocolor::db {

using IlluminationId = std::int64_t;
using RunId = std::int64_t;
using EventId = std::int64_t;

// When something happened: robot time (seconds since the robot's clock started, as in Frame::time_s) and
// wall time (milliseconds since the Unix epoch, UTC), both as the caller read them.
struct Timestamp {
  double robot_time_s = 0;
  std::int64_t wall_time_ms = 0;
};

enum class LearnedHow { Autonomous, Labelled, Imported, MinorRevision };
const char* name_of(LearnedHow how);

struct Provenance {
  LearnedHow how = LearnedHow::Autonomous;
  std::optional<IlluminationId> revision_of;  // MinorRevision: the illumination it revised, while stored
};

// An illumination to insert: its image statistics and its color map (which holds the color models).
struct NewIllumination {
  std::string name;  // unique in a store, 1..200 bytes
  Timestamp created;
  Provenance learned;
  illumination::IlluminationModel statistics;
  color::ColorMap color_map;
};

struct ColorSummary {
  std::string label;
  std::string kind;  // "gaussian" | "histogram"
};

// An illumination as listed: everything but the histograms and the table.
struct IlluminationSummary {
  IlluminationId id = 0;
  std::string name;
  Timestamp created;
  Provenance learned;
  std::optional<std::int64_t> imported_wall_time_ms;  // set for LearnedHow::Imported
  std::size_t histogram_count = 0;
  illumination::DistanceGaussian distances;  // the pairwise JS-distance Gaussian as stored when learned
  std::vector<ColorSummary> colors;          // in label order
};

struct StoredIllumination {
  IlluminationSummary summary;
  illumination::IlluminationModel statistics;
  color::ColorMap color_map;
};

// The planner's learned models are opaque to the store: bytes with the planner's own format version.
enum class PlannerModelKind { MotionError, Feasibility };
const char* name_of(PlannerModelKind kind);

struct PlannerModelBlob {
  PlannerModelKind kind = PlannerModelKind::MotionError;
  std::string scenario_key;  // which field / scenario the model was learned for
  int format_version = 0;
  std::vector<std::uint8_t> data;
  std::int64_t saved_wall_time_ms = 0;
};

// The camera's lens falloff as the daemon keeps it, per source kind ("simulated", "camera"): a recording has
// no lens of its own to calibrate.
struct StoredLensCalibration {
  std::string source_kind;
  color::LensCalibration calibration;
  std::int64_t saved_wall_time_ms = 0;
};

struct NewRun {
  std::string command;   // e.g. "experiment plan" or "serve"
  std::string scenario;  // scenario file or name
  std::uint64_t seed = 0;
  std::int64_t started_wall_time_ms = 0;
};

struct Run {
  RunId id = 0;
  NewRun started;
  std::optional<std::int64_t> ended_wall_time_ms;
  std::optional<nlohmann::json> result;
};

struct NewEvent {
  Timestamp time;
  std::string kind;     // e.g. "illumination.switch", "learning.done"
  std::string message;  // one line for people
  nlohmann::json payload = nlohmann::json::object();
};

struct Event {
  EventId id = 0;  // increasing; a reader's cursor for events_since
  NewEvent event;
};

}  // namespace autocolor::db
