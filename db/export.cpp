// Export: stored rows to the versioned JSON document, straight from the stored bytes.
#include <SQLiteCpp/Transaction.h>

#include "db/exchange.hpp"
#include "db/internal/connection.hpp"
#include "db/internal/document.hpp"

namespace autocolor::db {
namespace internal {

nlohmann::json learned_object(const IlluminationRow& row) {
  if (row.imported_origin) return nlohmann::json::parse(*row.imported_origin);
  nlohmann::json learned = {{"how", name_of(row.learned)}};
  if (row.learned == LearnedHow::MinorRevision && row.revision_of_name) learned["revision_of"] = *row.revision_of_name;
  return learned;
}

nlohmann::json color_entry(const ColorRow& color) {
  return {{"label", color.label}, {"kind", color.kind}, {"parameters", color.parameters}};
}

nlohmann::json document_entry(const IlluminationRow& row) {
  nlohmann::json histograms = nlohmann::json::array();
  for (const Bytes& blob : row.histograms) histograms.push_back(base64_encode(blob));
  nlohmann::json colors = nlohmann::json::array();
  for (const ColorRow& color : row.colors) colors.push_back(color_entry(color));
  return {
      {"name", row.name},
      {"created", {{"robot_time_s", row.created.robot_time_s}, {"wall_time_ms", row.created.wall_time_ms}}},
      {"learned", learned_object(row)},
      {"statistics",
       {{"capacity", row.histogram_capacity},
        {"distances", {{"mean", row.distances.mean}, {"sd", row.distances.sd}}},
        {"histograms", histograms}}},
      {"colors", colors},
      {"color_map", {{"format_version", row.color_map_format_version}, {"data", base64_encode(row.color_map)}}},
  };
}

}  // namespace internal

std::string export_illuminations(const Store& store, std::optional<IlluminationId> only) {
  nlohmann::json entries = with_database(store, [&](SQLite::Database& db) {
    SQLite::Transaction read(db, SQLite::TransactionBehavior::DEFERRED);  // one snapshot for the whole document
    nlohmann::json list = nlohmann::json::array();
    for (IlluminationId id : only ? std::vector<IlluminationId>{*only} : internal::illumination_ids(db)) {
      const auto row = internal::read_row(db, id);
      if (!row) throw StoreError(store.file().string() + ": no illumination with id " + std::to_string(id));
      list.push_back(internal::document_entry(*row));
    }
    return list;
  });
  const nlohmann::json document = {{"format", kExportFormat}, {"version", kExportVersion}, {"illuminations", entries}};
  return document.dump(2) + "\n";
}

}  // namespace autocolor::db
