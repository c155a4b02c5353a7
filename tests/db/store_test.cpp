#include "db/store.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include "tests/db/store_fixtures.hpp"

namespace autocolor::db {
namespace {

using testing::random_illumination;

class StoreTest : public ::testing::Test {
 protected:
  testing::TempFolder folder;
  std::filesystem::path file = folder.file("store.db");
  Store store{file};

  int count(const std::string& sql) {
    SQLite::Database raw(file, SQLite::OPEN_READONLY);
    return raw.execAndGet(sql).getInt();
  }
};

TEST_F(StoreTest, UsesWalModeAndStrictTables) {
  SQLite::Database raw(file, SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("PRAGMA journal_mode").getString(), "wal");
  SQLite::Statement tables(raw, "SELECT name, strict FROM pragma_table_list WHERE schema = 'main' AND name NOT LIKE 'sqlite_%'");
  int table_count = 0;
  while (tables.executeStep()) {
    ++table_count;
    EXPECT_EQ(tables.getColumn(1).getInt(), 1) << tables.getColumn(0).getString() << " is not STRICT";
  }
  EXPECT_EQ(table_count, 8);
}

TEST_F(StoreTest, EnforcesForeignKeys) {
  NewIllumination revision = random_illumination("revision", 1);
  revision.learned = {LearnedHow::MinorRevision, IlluminationId{42}};
  EXPECT_THROW(store.insert_illumination(revision), StoreError);
  EXPECT_EQ(count("SELECT count(*) FROM illumination"), 0);
}

TEST_F(StoreTest, IlluminationRoundTrip) {
  const NewIllumination original = random_illumination("lab bright", 7, 5);
  const IlluminationId id = store.insert_illumination(original);
  EXPECT_EQ(store.find_illumination("lab bright"), id);
  EXPECT_EQ(store.find_illumination("elsewhere"), std::nullopt);

  const auto list = store.list_illuminations();
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].id, id);
  EXPECT_EQ(list[0].name, "lab bright");
  EXPECT_EQ(list[0].created.robot_time_s, original.created.robot_time_s);
  EXPECT_EQ(list[0].created.wall_time_ms, original.created.wall_time_ms);
  EXPECT_EQ(list[0].learned.how, LearnedHow::Autonomous);
  EXPECT_EQ(list[0].histogram_count, 5u);
  EXPECT_EQ(list[0].distances.mean, original.statistics.pairwise_distances().mean);
  EXPECT_EQ(list[0].distances.sd, original.statistics.pairwise_distances().sd);
  ASSERT_EQ(list[0].colors.size(), 3u);
  EXPECT_EQ(list[0].colors[0].label, "green");
  EXPECT_EQ(list[0].colors[1].label, "pink");
  EXPECT_EQ(list[0].colors[2].label, "yellow");
  EXPECT_EQ(list[0].colors[2].kind, "histogram");

  const auto stored = store.illumination(id);
  ASSERT_TRUE(stored.has_value());
  ASSERT_EQ(stored->statistics.histograms().size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto a = original.statistics.histograms()[i].dense(), b = stored->statistics.histograms()[i].dense();
    // Stored masses are renormalised on load: equal up to the rounding of one division.
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(a[k], b[k], 4e-16) << "histogram " << i << " bin " << k;
  }
  EXPECT_NEAR(stored->statistics.pairwise_distances().mean, original.statistics.pairwise_distances().mean, 1e-12);
  EXPECT_EQ(stored->statistics.capacity(), 10u);
  const auto& map = stored->color_map;
  EXPECT_EQ(map.bits_per_channel(), 5);
  EXPECT_EQ(map.label_names(), original.color_map.label_names());
  EXPECT_TRUE(std::equal(map.table().begin(), map.table().end(), original.color_map.table().begin(),
                         original.color_map.table().end()));
  const auto& g = std::get<color::GaussianModel>(map.models()[0].model);
  EXPECT_EQ(g.mean, std::get<color::GaussianModel>(original.color_map.models()[0].model).mean);
  EXPECT_EQ(store.illumination(id + 1), std::nullopt);
}

TEST_F(StoreTest, RejectsDuplicateNamesWithoutWriting) {
  store.insert_illumination(random_illumination("one", 1));
  EXPECT_THROW(
      {
        try {
          store.insert_illumination(random_illumination("one", 2));
        } catch (const StoreError& e) {
          EXPECT_NE(std::string(e.what()).find("named 'one' is already stored"), std::string::npos) << e.what();
          throw;
        }
      },
      StoreError);
  EXPECT_EQ(count("SELECT count(*) FROM rg_histogram"), 4);
  EXPECT_EQ(count("SELECT count(*) FROM color_map"), 1);
}

TEST_F(StoreTest, DeleteCascadesToHistogramsModelsAndMap) {
  const IlluminationId keep = store.insert_illumination(random_illumination("keep", 1));
  const IlluminationId drop = store.insert_illumination(random_illumination("drop", 2, 6));
  EXPECT_EQ(count("SELECT count(*) FROM rg_histogram"), 10);
  EXPECT_TRUE(store.delete_illumination(drop));
  EXPECT_FALSE(store.delete_illumination(drop));
  for (const char* table : {"rg_histogram", "color_model", "color_map"})
    EXPECT_EQ(count(std::string("SELECT count(*) FROM ") + table + " WHERE illumination_id = " + std::to_string(drop)), 0)
        << table;
  EXPECT_EQ(count("SELECT count(*) FROM rg_histogram WHERE illumination_id = " + std::to_string(keep)), 4);
  EXPECT_EQ(count("SELECT count(*) FROM color_model"), 3);
}

TEST_F(StoreTest, MinorRevisionLosesItsLinkWhenTheBaseIsDeleted) {
  const IlluminationId base = store.insert_illumination(random_illumination("base", 1));
  NewIllumination revision = random_illumination("base, revised", 2);
  revision.learned = {LearnedHow::MinorRevision, base};
  const IlluminationId revised = store.insert_illumination(revision);
  EXPECT_EQ(store.list_illuminations()[1].learned.revision_of, base);
  store.delete_illumination(base);
  const auto stored = store.illumination(revised);
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->summary.learned.how, LearnedHow::MinorRevision);
  EXPECT_EQ(stored->summary.learned.revision_of, std::nullopt);
}

TEST_F(StoreTest, EventsSinceACursorOrAWallTime) {
  std::vector<EventId> ids;
  for (int i = 0; i < 5; ++i)
    ids.push_back(store.append_event({{0.5 * i, 1000 + 10 * i}, "illumination.test", "event " + std::to_string(i),
                                      {{"distance", 0.25 * i}, {"index", i}}}));
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  const auto all = store.events_since(0);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[3].event.message, "event 3");
  EXPECT_EQ(all[3].event.payload["distance"], 0.75);
  EXPECT_EQ(all[3].event.time.robot_time_s, 1.5);
  const auto later = store.events_since(ids[2]);
  ASSERT_EQ(later.size(), 2u);
  EXPECT_EQ(later[0].id, ids[3]);
  EXPECT_EQ(store.events_since(ids[0], 2).size(), 2u);
  EXPECT_TRUE(store.events_since(ids[4]).empty());
  const auto by_time = store.events_since_wall_time(1020);
  ASSERT_EQ(by_time.size(), 3u);
  EXPECT_EQ(by_time[0].event.message, "event 2");
}

TEST_F(StoreTest, RunsKeepTheirSeedsAndResults) {
  const RunId id = store.begin_run({"experiment plan", "scenarios/default.json", 0xFFFFFFFFFFFFFFFFull, 5000});
  const RunId other = store.begin_run({"serve", "default", 7, 6000});
  EXPECT_EQ(store.run(id)->ended_wall_time_ms, std::nullopt);
  store.finish_run(id, 9000, {{"success", 0.93}});
  const auto run = store.run(id);
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->started.seed, 0xFFFFFFFFFFFFFFFFull);
  EXPECT_EQ(run->ended_wall_time_ms, 9000);
  EXPECT_EQ((*run->result)["success"], 0.93);
  EXPECT_EQ(store.runs().size(), 2u);
  EXPECT_EQ(store.runs()[1].id, other);
  EXPECT_THROW(store.finish_run(other + 100, 1, {}), StoreError);
  EXPECT_EQ(store.run(other + 100), std::nullopt);
}

TEST_F(StoreTest, PlannerModelsArePutAndReplacedPerScenario) {
  EXPECT_EQ(store.planner_model(PlannerModelKind::MotionError, "default"), std::nullopt);
  store.put_planner_model({PlannerModelKind::MotionError, "default", 1, {1, 2, 3}, 100});
  store.put_planner_model({PlannerModelKind::Feasibility, "default", 2, {}, 100});
  store.put_planner_model({PlannerModelKind::MotionError, "default", 3, {9}, 200});
  const auto mem = store.planner_model(PlannerModelKind::MotionError, "default");
  ASSERT_TRUE(mem.has_value());
  EXPECT_EQ(mem->format_version, 3);
  EXPECT_EQ(mem->data, std::vector<std::uint8_t>{9});
  EXPECT_EQ(mem->saved_wall_time_ms, 200);
  const auto fm = store.planner_model(PlannerModelKind::Feasibility, "default");
  ASSERT_TRUE(fm.has_value());
  EXPECT_TRUE(fm->data.empty());
  EXPECT_EQ(store.planner_model(PlannerModelKind::Feasibility, "other"), std::nullopt);
}

TEST_F(StoreTest, LensCalibrationsArePutAndReplacedPerSourceKind) {
  EXPECT_EQ(store.lens_calibration("simulated"), std::nullopt);
  color::LensCalibration first;
  first.vignetting.corner_gain = Eigen::Array3d(0.43, 0.43, 0.72);
  first.measured = {false, true, true};
  store.put_lens_calibration({"simulated", first, 100});
  color::LensCalibration complete = first;
  complete.vignetting.corner_gain[0] = 0.3;
  complete.measured[0] = true;
  store.put_lens_calibration({"simulated", complete, 200});
  store.put_lens_calibration({"camera", first, 300});
  const auto stored = store.lens_calibration("simulated");
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->calibration, complete);
  EXPECT_EQ(stored->saved_wall_time_ms, 200);
  EXPECT_EQ(store.lens_calibration("camera")->calibration, first);
  EXPECT_EQ(store.lens_calibration("recorded"), std::nullopt);

  // Not a lens's falloff: refused, naming the file, and the stored one stays.
  color::LensCalibration dark = complete;
  dark.vignetting.corner_gain[2] = 0;
  try {
    store.put_lens_calibration({"simulated", dark, 400});
    ADD_FAILURE() << "a zero gain was stored";
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find(store.file().string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("corner_gain_b"), std::string::npos) << error.what();
  }
  EXPECT_EQ(store.lens_calibration("simulated")->calibration, complete);
}

}  // namespace
}  // namespace autocolor::db
