#pragma once
// The robot's SQLite store (docs/store.md): every illumination met with its statistics, color models and
// color map; the planner's learned models; runs and their seeds; an event log. One connection, WAL mode,
// STRICT tables, foreign keys on; each write is one transaction. Thread-safe: calls are serialised.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "db/records.hpp"

namespace autocolor::db {

// A database file that cannot be used (not ours, corrupt, newer than this build, unreadable), or a write
// the data refuses (e.g. a duplicate name). The message names the file.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OpenMode { CreateIfMissing, MustExist };

class Store {
 public:
  // Checks the file before changing anything: an existing file must be an autocolor database (or an empty
  // SQLite file) that passes PRAGMA quick_check; then migrates it to the newest schema. Throws StoreError.
  explicit Store(const std::filesystem::path& file, OpenMode mode = OpenMode::CreateIfMissing);
  ~Store();
  Store(Store&&) noexcept;
  Store& operator=(Store&&) noexcept;

  const std::filesystem::path& file() const { return file_; }

  // Illuminations. insert_illumination writes the illumination, its histograms, color models and map in one
  // transaction; throws StoreError for a name already stored or a revision_of that is not stored.
  IlluminationId insert_illumination(const NewIllumination& illumination);
  std::vector<IlluminationSummary> list_illuminations() const;  // by id
  std::optional<StoredIllumination> illumination(IlluminationId id) const;
  std::optional<IlluminationId> find_illumination(const std::string& name) const;
  // Deletes its histograms, models and map with it; minor revisions of it keep their data, losing the link.
  bool delete_illumination(IlluminationId id);

  // The planner's models: one per (kind, scenario key); put replaces.
  void put_planner_model(const PlannerModelBlob& model);
  std::optional<PlannerModelBlob> planner_model(PlannerModelKind kind, const std::string& scenario_key) const;

  // The lens calibration, one per source kind; put replaces.
  void put_lens_calibration(const StoredLensCalibration& calibration);
  std::optional<StoredLensCalibration> lens_calibration(const std::string& source_kind) const;

  // Runs.
  RunId begin_run(const NewRun& run);
  void finish_run(RunId id, std::int64_t ended_wall_time_ms, const nlohmann::json& result);  // StoreError if unknown
  std::vector<Run> runs() const;  // by id
  std::optional<Run> run(RunId id) const;

  // The event log. events_since returns events with id > after (0: from the start), oldest first, at most limit.
  EventId append_event(const NewEvent& event);
  std::vector<Event> events_since(EventId after, std::size_t limit = 1000) const;
  // Events at or after a wall time, oldest first, at most limit.
  std::vector<Event> events_since_wall_time(std::int64_t wall_time_ms, std::size_t limit = 1000) const;

  struct Connection;  // defined in db/internal/connection.hpp, for the store's own translation units

 private:
  friend Connection& connection_of(const Store& store);
  std::filesystem::path file_;
  std::unique_ptr<Connection> connection_;
};

}  // namespace autocolor::db
