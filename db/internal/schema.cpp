#include "db/internal/schema.hpp"

#include <array>
#include <cassert>
#include <string>
#include <string_view>

#include <SQLiteCpp/Transaction.h>

namespace autocolor::db::internal {
namespace {

// Never edit a migration once released: add a new one. docs/store.md describes every table.
constexpr std::array<std::string_view, 5> kMigrations = {
    // 1: illuminations with their (r,g) histograms, color models and color map.
    R"sql(
PRAGMA application_id = 1094929490;
CREATE TABLE illumination (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) BETWEEN 1 AND 200),
  created_robot_time_s REAL NOT NULL,
  created_wall_time_ms INTEGER NOT NULL,
  learned TEXT NOT NULL CHECK (learned IN ('autonomous', 'labelled', 'imported', 'minor_revision')),
  revision_of INTEGER REFERENCES illumination (id) ON DELETE SET NULL,
  imported_origin TEXT CHECK ((learned = 'imported') = (imported_origin IS NOT NULL)),
  imported_wall_time_ms INTEGER,
  histogram_capacity INTEGER NOT NULL CHECK (histogram_capacity > 0),
  distance_mean REAL NOT NULL,
  distance_sd REAL NOT NULL CHECK (distance_sd >= 0)
) STRICT;
CREATE TABLE rg_histogram (
  illumination_id INTEGER NOT NULL REFERENCES illumination (id) ON DELETE CASCADE,
  position INTEGER NOT NULL CHECK (position >= 0),
  weights BLOB NOT NULL,
  PRIMARY KEY (illumination_id, position)
) STRICT, WITHOUT ROWID;
CREATE TABLE color_model (
  illumination_id INTEGER NOT NULL REFERENCES illumination (id) ON DELETE CASCADE,
  label TEXT NOT NULL,
  label_index INTEGER NOT NULL CHECK (label_index BETWEEN 0 AND 254),
  kind TEXT NOT NULL CHECK (kind IN ('gaussian', 'histogram')),
  parameters TEXT NOT NULL CHECK (json_valid(parameters)),
  PRIMARY KEY (illumination_id, label)
) STRICT, WITHOUT ROWID;
CREATE TABLE color_map (
  illumination_id INTEGER PRIMARY KEY REFERENCES illumination (id) ON DELETE CASCADE,
  format_version INTEGER NOT NULL,
  data BLOB NOT NULL
) STRICT;
)sql",
    // 2: the planner's learned models (motion error model, feasibility model) per scenario.
    R"sql(
CREATE TABLE planner_model (
  kind TEXT NOT NULL CHECK (kind IN ('mem', 'fm')),
  scenario_key TEXT NOT NULL,
  format_version INTEGER NOT NULL,
  data BLOB NOT NULL,
  saved_wall_time_ms INTEGER NOT NULL,
  PRIMARY KEY (kind, scenario_key)
) STRICT;
)sql",
    // 3: runs (commands, experiments, the daemon) with the seeds that replay them.
    R"sql(
CREATE TABLE run (
  id INTEGER PRIMARY KEY,
  command TEXT NOT NULL,
  scenario TEXT NOT NULL,
  seed INTEGER NOT NULL,
  started_wall_time_ms INTEGER NOT NULL,
  ended_wall_time_ms INTEGER,
  result TEXT CHECK (result IS NULL OR json_valid(result))
) STRICT;
)sql",
    // 4: the event log, read by `since` cursors.
    R"sql(
CREATE TABLE event (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  robot_time_s REAL NOT NULL,
  wall_time_ms INTEGER NOT NULL,
  kind TEXT NOT NULL,
  message TEXT NOT NULL,
  payload TEXT NOT NULL CHECK (json_valid(payload))
) STRICT;
CREATE INDEX event_by_wall_time ON event (wall_time_ms);
)sql",
    // 5: the camera's lens falloff per source kind, kept across starts (the maps are learned through it).
    R"sql(
CREATE TABLE lens_calibration (
  source_kind TEXT PRIMARY KEY CHECK (length(source_kind) BETWEEN 1 AND 100),
  corner_gain_r REAL NOT NULL CHECK (corner_gain_r > 0 AND corner_gain_r <= 2),
  corner_gain_g REAL NOT NULL CHECK (corner_gain_g > 0 AND corner_gain_g <= 2),
  corner_gain_b REAL NOT NULL CHECK (corner_gain_b > 0 AND corner_gain_b <= 2),
  measured_r INTEGER NOT NULL CHECK (measured_r IN (0, 1)),
  measured_g INTEGER NOT NULL CHECK (measured_g IN (0, 1)),
  measured_b INTEGER NOT NULL CHECK (measured_b IN (0, 1)),
  saved_wall_time_ms INTEGER NOT NULL
) STRICT;
)sql",
};
static_assert(kApplicationId == 1094929490, "migration 1 writes the application id literally");

int user_version(SQLite::Database& db) { return db.execAndGet("PRAGMA user_version").getInt(); }

}  // namespace

int latest_schema_version() { return static_cast<int>(kMigrations.size()); }

void migrate(SQLite::Database& db, int target) {
  assert(target <= latest_schema_version());
  for (int version = user_version(db) + 1; version <= target; ++version) {
    SQLite::Transaction transaction(db, SQLite::TransactionBehavior::EXCLUSIVE);
    // Another process may have migrated while this one waited for the lock.
    if (user_version(db) >= version) continue;
    db.exec(std::string(kMigrations[static_cast<std::size_t>(version - 1)]));
    db.exec("PRAGMA user_version = " + std::to_string(version));
    transaction.commit();
  }
}

}  // namespace autocolor::db::internal
