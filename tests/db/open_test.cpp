// Files that are not ours, corrupt, or newer get a clear error naming the file, and are left untouched.
#include <fstream>

#include <SQLiteCpp/Database.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "db/store.hpp"
#include "tests/db/store_fixtures.hpp"

namespace autocolor::db {
namespace {

using ::testing::HasSubstr;

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// Opening fails with a message naming the file and containing `reason`; the folder is as it was.
void expect_rejected(const std::filesystem::path& file, const std::string& reason) {
  const std::string before = contents(file);
  const auto entries_before = std::distance(std::filesystem::directory_iterator(file.parent_path()), {});
  try {
    Store store(file);
    ADD_FAILURE() << "opened " << file;
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(), HasSubstr(reason));
  }
  EXPECT_EQ(contents(file), before) << "the file was modified";
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(file.parent_path()), {}), entries_before)
      << "files appeared beside it";
}

TEST(OpenTest, RejectsATextFile) {
  testing::TempFolder folder;
  const auto file = folder.file("notes.txt");
  write(file, "these are my notes, not a database\n");
  expect_rejected(file, "not an autocolor database (not an SQLite file)");
}

TEST(OpenTest, RejectsAnotherApplicationsDatabase) {
  testing::TempFolder folder;
  const auto file = folder.file("other.db");
  {
    SQLite::Database other(file, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    other.exec("CREATE TABLE customers (id INTEGER PRIMARY KEY, name TEXT)");
    other.exec("INSERT INTO customers (name) VALUES ('Ada')");
  }
  expect_rejected(file, "not an autocolor database (application_id 0x0, user_version 0, 1 schema objects)");
}

TEST(OpenTest, RejectsADatabaseFromANewerBuild) {
  testing::TempFolder folder;
  const auto file = folder.file("newer.db");
  { Store store(file); }
  {
    SQLite::Database raw(file, SQLite::OPEN_READWRITE);
    raw.exec("PRAGMA journal_mode = DELETE");
    raw.exec("PRAGMA user_version = 99");
  }
  expect_rejected(file, "written by a newer autocolor (schema version 99");
}

TEST(OpenTest, RejectsCorruptFiles) {
  testing::TempFolder folder;
  const auto good = folder.file("good.db");
  {
    Store store(good);
    for (int i = 0; i < 4; ++i) store.insert_illumination(testing::random_illumination("light " + std::to_string(i), i));
  }
  {  // fold the WAL into the file so the damage below hits the only copy
    SQLite::Database raw(good, SQLite::OPEN_READWRITE);
    raw.exec("PRAGMA journal_mode = DELETE");
  }
  const std::string bytes = contents(good);
  ASSERT_GT(bytes.size(), 8192u);

  const auto truncated = folder.file("truncated.db");
  write(truncated, bytes.substr(0, bytes.size() / 2));
  expect_rejected(truncated, "corrupt database");

  const auto scribbled = folder.file("scribbled.db");
  std::string damaged = bytes;
  for (std::size_t i = 4096; i < 4096 * 3; ++i) damaged[i] = static_cast<char>(i * 131 + 7);  // pages 2 and 3
  write(scribbled, damaged);
  expect_rejected(scribbled, "corrupt database");

  const auto header_only = folder.file("header.db");
  write(header_only, bytes.substr(0, 100));
  expect_rejected(header_only, "corrupt database");
}

TEST(OpenTest, MustExistDoesNotCreate) {
  testing::TempFolder folder;
  const auto file = folder.file("missing.db");
  EXPECT_THROW(Store(file, OpenMode::MustExist), StoreError);
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(OpenTest, AcceptsAnEmptyFile) {
  testing::TempFolder folder;
  const auto file = folder.file("empty.db");
  write(file, "");
  Store store(file);
  EXPECT_TRUE(store.list_illuminations().empty());
}

}  // namespace
}  // namespace autocolor::db
