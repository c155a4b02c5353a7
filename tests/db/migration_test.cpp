// Databases left at every earlier schema version migrate to the newest with their data intact.
#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include "db/internal/illumination_rows.hpp"
#include "db/internal/schema.hpp"
#include "db/store.hpp"
#include "tests/db/store_fixtures.hpp"

namespace autocolor::db {
namespace {

// Writes what the tables present at `version` can hold.
void write_rows_of_version(SQLite::Database& db, int version) {
  if (version >= 1) internal::insert_row(db, internal::row_of(testing::random_illumination("old light", 3)));
  if (version >= 2)
    db.exec("INSERT INTO planner_model VALUES ('mem', 'default', 1, x'0102', 77)");
  if (version >= 3)
    db.exec("INSERT INTO run (command, scenario, seed, started_wall_time_ms) VALUES ('serve', 'default', -1, 5)");
  if (version >= 4) db.exec("INSERT INTO event (robot_time_s, wall_time_ms, kind, message, payload) VALUES (1, 2, 'loop', 'old', '{}')");
}

TEST(MigrationTest, EveryEarlierVersionMigratesToTheNewestKeepingItsData) {
  const int latest = internal::latest_schema_version();
  ASSERT_GE(latest, 5);
  for (int version = 0; version < latest; ++version) {
    SCOPED_TRACE("from version " + std::to_string(version));
    testing::TempFolder folder;
    const auto file = folder.file(std::string("v").append(std::to_string(version)).append(".db"));
    {
      SQLite::Database raw(file, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
      raw.exec("PRAGMA foreign_keys = ON");
      internal::migrate(raw, version);
      ASSERT_EQ(raw.execAndGet("PRAGMA user_version").getInt(), version);
      write_rows_of_version(raw, version);
    }
    Store store(file, OpenMode::MustExist);
    {
      SQLite::Database raw(file, SQLite::OPEN_READONLY);
      EXPECT_EQ(raw.execAndGet("PRAGMA user_version").getInt(), latest);
      EXPECT_EQ(raw.execAndGet("PRAGMA application_id").getInt(), internal::kApplicationId);
    }
    const auto illuminations = store.list_illuminations();
    ASSERT_EQ(illuminations.size(), version >= 1 ? 1u : 0u);
    if (version >= 1) {
      EXPECT_EQ(illuminations[0].name, "old light");
      EXPECT_TRUE(store.illumination(illuminations[0].id).has_value());
    }
    const auto mem = store.planner_model(PlannerModelKind::MotionError, "default");
    EXPECT_EQ(mem.has_value(), version >= 2);
    if (mem) {
      EXPECT_EQ(mem->data, (std::vector<std::uint8_t>{1, 2}));
    }
    ASSERT_EQ(store.runs().size(), version >= 3 ? 1u : 0u);
    if (version >= 3) {
      EXPECT_EQ(store.runs()[0].started.seed, 0xFFFFFFFFFFFFFFFFull);
    }
    EXPECT_EQ(store.events_since(0).size(), version >= 4 ? 1u : 0u);
    EXPECT_GT(store.append_event({{0, 0}, "store.migrated", "ok", {}}), 0);
    EXPECT_EQ(store.lens_calibration("simulated"), std::nullopt);
  }
}

TEST(MigrationTest, EachMigrationIsAppliedOnce) {
  testing::TempFolder folder;
  const auto file = folder.file("twice.db");
  { Store store(file); }
  { Store store(file, OpenMode::MustExist); }
  SQLite::Database raw(file, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("PRAGMA user_version").getInt(), internal::latest_schema_version());
  EXPECT_EQ(raw.execAndGet("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = 'event'").getInt(), 1);
}

}  // namespace
}  // namespace autocolor::db
