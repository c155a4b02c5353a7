// The camera's lens falloff per source kind (docs/store.md).
#include <SQLiteCpp/Statement.h>

#include "db/internal/connection.hpp"

namespace autocolor::db {

void Store::put_lens_calibration(const StoredLensCalibration& stored) {
  with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement upsert(db,
                             "INSERT OR REPLACE INTO lens_calibration (source_kind, corner_gain_r, corner_gain_g, "
                             "corner_gain_b, measured_r, measured_g, measured_b, saved_wall_time_ms) "
                             "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    upsert.bind(1, stored.source_kind);
    for (int c = 0; c < 3; ++c) {
      upsert.bind(2 + c, stored.calibration.vignetting.corner_gain[c]);
      upsert.bind(5 + c, stored.calibration.measured[static_cast<std::size_t>(c)] ? 1 : 0);
    }
    upsert.bind(8, stored.saved_wall_time_ms);
    upsert.exec();
  });
}

std::optional<StoredLensCalibration> Store::lens_calibration(const std::string& source_kind) const {
  return with_database(*this, [&](SQLite::Database& db) -> std::optional<StoredLensCalibration> {
    SQLite::Statement query(db,
                            "SELECT corner_gain_r, corner_gain_g, corner_gain_b, measured_r, measured_g, measured_b, "
                            "saved_wall_time_ms FROM lens_calibration WHERE source_kind = ?");
    query.bind(1, source_kind);
    if (!query.executeStep()) return std::nullopt;
    StoredLensCalibration stored{source_kind, {}, query.getColumn(6).getInt64()};
    for (int c = 0; c < 3; ++c) {
      stored.calibration.vignetting.corner_gain[c] = query.getColumn(c).getDouble();
      stored.calibration.measured[static_cast<std::size_t>(c)] = query.getColumn(3 + c).getInt() == 1;
    }
    return stored;
  });
}

}  // namespace autocolor::db
