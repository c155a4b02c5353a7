#include "db/store.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>

#include <sqlite3.h>

#include "db/internal/connection.hpp"
#include "db/internal/schema.hpp"

namespace autocolor::db {
namespace {

constexpr int kBusyTimeoutMs = 5000;
constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};

std::string hex(int value) {
  std::ostringstream out;
  out << "0x" << std::hex << value;
  return out.str();
}

// Whether an existing file may be opened for writing: it is ours, or a SQLite file that holds nothing yet.
// Reads it through a read-only connection so that a file that is not ours is never modified.
void check_existing_file(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::error_code error;
  const auto size = std::filesystem::file_size(file, error);
  if (error) throw StoreError(where + ": cannot read: " + error.message());
  if (size == 0) return;  // SQLite treats an empty file as a new database
  std::array<char, 16> header{};
  std::ifstream in(file, std::ios::binary);
  if (!in.read(header.data(), header.size()) || std::string_view(header.data(), header.size()) != kSqliteMagic)
    throw StoreError(where + ": not an autocolor database (not an SQLite file)");
  try {
    SQLite::Database db(file, SQLite::OPEN_READONLY, kBusyTimeoutMs);
    const int application_id = db.execAndGet("PRAGMA application_id").getInt();
    const int version = db.execAndGet("PRAGMA user_version").getInt();
    const int objects = db.execAndGet("SELECT count(*) FROM sqlite_schema").getInt();
    if (application_id != internal::kApplicationId) {
      if (application_id == 0 && version == 0 && objects == 0) return;
      throw StoreError(where + ": not an autocolor database (application_id " + hex(application_id) +
                       ", user_version " + std::to_string(version) + ", " + std::to_string(objects) +
                       " schema objects)");
    }
    if (version > internal::latest_schema_version())
      throw StoreError(where + ": written by a newer autocolor (schema version " + std::to_string(version) +
                       ", this build knows up to " + std::to_string(internal::latest_schema_version()) + ")");
    SQLite::Statement check(db, "PRAGMA quick_check");
    std::string problems;
    while (check.executeStep()) {
      const std::string line = check.getColumn(0).getString();
      if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
    }
    if (!problems.empty()) throw StoreError(where + ": corrupt database: " + problems);
  } catch (const SQLite::Exception& e) {
    const int code = e.getErrorCode();
    if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB)
      throw StoreError(where + ": corrupt database: " + e.what());
    throw StoreError(where + ": cannot read: " + e.what());
  }
}

std::unique_ptr<Store::Connection> open_connection(const std::filesystem::path& file, OpenMode mode) {
  const bool exists = std::filesystem::exists(file);
  if (!exists && mode == OpenMode::MustExist) throw StoreError(file.string() + ": no such database file");
  if (exists) check_existing_file(file);
  try {
    const int flags = SQLite::OPEN_READWRITE | (mode == OpenMode::CreateIfMissing ? SQLite::OPEN_CREATE : 0);
    auto connection = std::make_unique<Store::Connection>(SQLite::Database(file, flags, kBusyTimeoutMs));
    SQLite::Database& db = connection->db;
    if (db.execAndGet("PRAGMA journal_mode = WAL").getString() != "wal")
      throw StoreError(file.string() + ": cannot switch to WAL mode");
    // FULL: a commit survives power loss, not only a killed process; writes are rare enough to afford it.
    db.exec("PRAGMA synchronous = FULL");
    db.exec("PRAGMA foreign_keys = ON");
    internal::migrate(db, internal::latest_schema_version());
    return connection;
  } catch (const SQLite::Exception& e) {
    throw StoreError(file.string() + ": " + e.what());
  }
}

}  // namespace

Store::Connection& connection_of(const Store& store) { return *store.connection_; }

Store::Store(const std::filesystem::path& file, OpenMode mode) : file_(file), connection_(open_connection(file, mode)) {}
Store::~Store() = default;
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;

}  // namespace autocolor::db
