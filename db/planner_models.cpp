// The planner's learned models (MEM, FM), kept as opaque versioned bytes per scenario.
#include <SQLiteCpp/Statement.h>

#include "db/internal/connection.hpp"

namespace autocolor::db {

void Store::put_planner_model(const PlannerModelBlob& model) {
  with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement upsert(db,
                             "INSERT OR REPLACE INTO planner_model "
                             "(kind, scenario_key, format_version, data, saved_wall_time_ms) VALUES (?, ?, ?, ?, ?)");
    upsert.bind(1, name_of(model.kind));
    upsert.bind(2, model.scenario_key);
    upsert.bind(3, model.format_version);
    bind_blob(upsert, 4, model.data);
    upsert.bind(5, model.saved_wall_time_ms);
    upsert.exec();
  });
}

std::optional<PlannerModelBlob> Store::planner_model(PlannerModelKind kind, const std::string& scenario_key) const {
  return with_database(*this, [&](SQLite::Database& db) -> std::optional<PlannerModelBlob> {
    SQLite::Statement query(db,
                            "SELECT format_version, data, saved_wall_time_ms FROM planner_model "
                            "WHERE kind = ? AND scenario_key = ?");
    query.bind(1, name_of(kind));
    query.bind(2, scenario_key);
    if (!query.executeStep()) return std::nullopt;
    return PlannerModelBlob{kind, scenario_key, query.getColumn(0).getInt(), blob_column(query.getColumn(1)),
                            query.getColumn(2).getInt64()};
  });
}

}  // namespace autocolor::db
