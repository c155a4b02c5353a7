// Runs and their seeds: what was run, on which scenario, with which seed, and what came out.
#include <bit>

#include <SQLiteCpp/Statement.h>

#include "db/internal/connection.hpp"

namespace autocolor::db {
namespace {

// SQLite integers are signed 64-bit: a seed is kept as the same 64 bits.
std::int64_t seed_column(std::uint64_t seed) { return std::bit_cast<std::int64_t>(seed); }
std::uint64_t seed_value(std::int64_t column) { return std::bit_cast<std::uint64_t>(column); }

std::vector<Run> read_runs(SQLite::Statement& query) {
  std::vector<Run> runs;
  while (query.executeStep()) {
    Run r;
    r.id = query.getColumn(0).getInt64();
    r.started.command = query.getColumn(1).getString();
    r.started.scenario = query.getColumn(2).getString();
    r.started.seed = seed_value(query.getColumn(3).getInt64());
    r.started.started_wall_time_ms = query.getColumn(4).getInt64();
    if (!query.getColumn(5).isNull()) r.ended_wall_time_ms = query.getColumn(5).getInt64();
    if (!query.getColumn(6).isNull()) r.result = nlohmann::json::parse(query.getColumn(6).getString());
    runs.push_back(std::move(r));
  }
  return runs;
}

constexpr const char* kSelect =
    "SELECT id, command, scenario, seed, started_wall_time_ms, ended_wall_time_ms, result FROM run ";

}  // namespace

RunId Store::begin_run(const NewRun& run) {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement insert(db, "INSERT INTO run (command, scenario, seed, started_wall_time_ms) VALUES (?, ?, ?, ?)");
    insert.bind(1, run.command);
    insert.bind(2, run.scenario);
    insert.bind(3, seed_column(run.seed));
    insert.bind(4, run.started_wall_time_ms);
    insert.exec();
    return db.getLastInsertRowid();
  });
}

void Store::finish_run(RunId id, std::int64_t ended_wall_time_ms, const nlohmann::json& result) {
  const int changed = with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement update(db, "UPDATE run SET ended_wall_time_ms = ?, result = ? WHERE id = ?");
    update.bind(1, ended_wall_time_ms);
    update.bind(2, result.dump());
    update.bind(3, id);
    return update.exec();
  });
  if (changed == 0) throw StoreError(file().string() + ": no run with id " + std::to_string(id));
}

std::vector<Run> Store::runs() const {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement query(db, std::string(kSelect) + "ORDER BY id");
    return read_runs(query);
  });
}

std::optional<Run> Store::run(RunId id) const {
  auto found = with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement query(db, std::string(kSelect) + "WHERE id = ?");
    query.bind(1, id);
    return read_runs(query);
  });
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

}  // namespace autocolor::db
