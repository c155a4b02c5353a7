// kill -9 at random moments while illuminations are written: the file stays sound and every committed
// illumination is complete.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include "db/store.hpp"
#include "tests/db/store_fixtures.hpp"

namespace autocolor::db {
namespace {

std::size_t histograms_of(std::size_t index) { return 3 + index % 5; }
std::string name_of_index(std::size_t index) { return "light-" + std::to_string(index); }

// The child: appends illuminations (and an event after each) until it is killed.
[[noreturn]] void write_forever(const std::filesystem::path& file) {
  try {
    Store store(file);
    for (std::size_t i = store.list_illuminations().size();; ++i) {
      store.insert_illumination(testing::random_illumination(name_of_index(i), i, histograms_of(i)));
      store.append_event({{0, 0}, "test.stored", name_of_index(i), {}});
    }
  } catch (...) {
    _exit(3);
  }
}

TEST(CrashTest, KillMinusNineLeavesOnlyWholeIlluminations) {
  testing::TempFolder folder;
  const auto file = folder.file("crash.db");
  std::mt19937_64 rng(20240501);
  std::uniform_int_distribution<int> delay_ms(5, 120);
  std::size_t committed_before = 0;
  constexpr int kRounds = 8;
  for (int round = 0; round < kRounds; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) write_forever(file);
    std::this_thread::sleep_for(std::chrono::milliseconds(round == 0 ? 300 : delay_ms(rng)));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself with status " << status;

    Store store(file, OpenMode::MustExist);
    {
      SQLite::Database raw(file, SQLite::OPEN_READONLY);
      EXPECT_EQ(raw.execAndGet("PRAGMA integrity_check").getString(), "ok");
      SQLite::Statement dangling(raw, "PRAGMA foreign_key_check");
      EXPECT_FALSE(dangling.executeStep()) << "a row refers to a missing illumination";
    }
    const auto list = store.list_illuminations();
    EXPECT_GE(list.size(), committed_before) << "a committed illumination disappeared";
    for (std::size_t i = 0; i < list.size(); ++i) {
      ASSERT_EQ(list[i].name, name_of_index(i));
      EXPECT_EQ(list[i].histogram_count, histograms_of(i)) << list[i].name;
      EXPECT_EQ(list[i].colors.size(), 3u) << list[i].name;
    }
    if (!list.empty()) {  // the newest is the one most likely to have been cut off
      const auto newest = store.illumination(list.back().id);
      ASSERT_TRUE(newest.has_value());
      const auto expected = testing::random_illumination(list.back().name, list.size() - 1, histograms_of(list.size() - 1));
      EXPECT_TRUE(std::equal(newest->color_map.table().begin(), newest->color_map.table().end(),
                             expected.color_map.table().begin(), expected.color_map.table().end()));
      EXPECT_NEAR(newest->statistics.pairwise_distances().mean, expected.statistics.pairwise_distances().mean, 1e-12);
    }
    committed_before = list.size();
  }
  RecordProperty("committed_illuminations", std::to_string(committed_before));
  EXPECT_GT(committed_before, 0u) << "the writer never committed: the test saw no write to interrupt";
}

}  // namespace
}  // namespace autocolor::db
