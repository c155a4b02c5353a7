// Illuminations: each with its histograms, color models and map, written and deleted as one.
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>
#include <sqlite3.h>

#include "core/color/color_map_serialization.hpp"
#include "db/internal/connection.hpp"
#include "db/internal/illumination_rows.hpp"

namespace autocolor::db {
namespace {

StoredIllumination decode(const internal::IlluminationRow& row, IlluminationSummary summary) {
  std::vector<illumination::RgPdf> histograms;
  for (const auto& blob : row.histograms) histograms.push_back(internal::histogram_from_blob(blob));
  return {std::move(summary), illumination::IlluminationModel(std::move(histograms), row.histogram_capacity),
          color::deserialize_color_map(row.color_map)};
}

IlluminationSummary summary_of(IlluminationId id, const internal::IlluminationRow& row) {
  IlluminationSummary s{id,  row.name, row.created, {row.learned, row.revision_of}, row.imported_wall_time_ms,
                        row.histograms.size(), row.distances, {}};
  for (const auto& c : row.colors) s.colors.push_back({c.label, c.kind});
  return s;
}

}  // namespace

IlluminationId Store::insert_illumination(const NewIllumination& illumination) {
  const internal::IlluminationRow row = internal::row_of(illumination);
  Connection& connection = connection_of(*this);
  std::lock_guard lock(connection.mutex);
  try {
    SQLite::Transaction transaction(connection.db, SQLite::TransactionBehavior::IMMEDIATE);
    const IlluminationId id = internal::insert_row(connection.db, row);
    transaction.commit();
    return id;
  } catch (const SQLite::Exception& e) {
    if (e.getExtendedErrorCode() == SQLITE_CONSTRAINT_UNIQUE)
      throw StoreError(file().string() + ": an illumination named '" + row.name + "' is already stored");
    if (e.getExtendedErrorCode() == SQLITE_CONSTRAINT_FOREIGNKEY)
      throw StoreError(file().string() + ": illumination '" + row.name + "' revises id " +
                       std::to_string(row.revision_of.value_or(0)) + ", which is not stored");
    throw StoreError(file().string() + ": storing illumination '" + row.name + "': " + e.what());
  }
}

std::vector<IlluminationSummary> Store::list_illuminations() const {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Transaction read(db, SQLite::TransactionBehavior::DEFERRED);  // one snapshot for the whole list
    std::vector<IlluminationSummary> summaries;
    for (IlluminationId id : internal::illumination_ids(db)) summaries.push_back(summary_of(id, *internal::read_row(db, id)));
    return summaries;
  });
}

std::optional<StoredIllumination> Store::illumination(IlluminationId id) const {
  const auto row = with_database(*this, [&](SQLite::Database& db) {
    SQLite::Transaction read(db, SQLite::TransactionBehavior::DEFERRED);
    return internal::read_row(db, id);
  });
  if (!row) return std::nullopt;
  try {
    return decode(*row, summary_of(id, *row));
  } catch (const std::exception& e) {  // stored bytes that do not decode: the file was damaged or tampered with
    throw StoreError(file().string() + ": stored illumination " + std::to_string(id) + " is corrupt: " + e.what());
  }
}

std::optional<IlluminationId> Store::find_illumination(const std::string& name) const {
  return with_database(*this, [&](SQLite::Database& db) -> std::optional<IlluminationId> {
    SQLite::Statement query(db, "SELECT id FROM illumination WHERE name = ?");
    query.bind(1, name);
    if (!query.executeStep()) return std::nullopt;
    return query.getColumn(0).getInt64();
  });
}

bool Store::delete_illumination(IlluminationId id) {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement remove(db, "DELETE FROM illumination WHERE id = ?");
    remove.bind(1, id);
    return remove.exec() > 0;
  });
}

}  // namespace autocolor::db
