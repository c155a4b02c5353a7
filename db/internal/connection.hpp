#pragma once
// The store's connection and the lock that serialises calls on it; the store's own files only.

#include <cstdint>
#include <mutex>
#include <span>

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include "db/store.hpp"

namespace autocolor::db {

struct Store::Connection {
  SQLite::Database db;
  std::mutex mutex;
};

Store::Connection& connection_of(const Store& store);

// Runs `work(db)` under the store's lock, turning SQLite's exceptions into StoreErrors naming the file.
template <typename Work>
auto with_database(const Store& store, Work&& work) {
  Store::Connection& connection = connection_of(store);
  std::lock_guard lock(connection.mutex);
  try {
    return work(connection.db);
  } catch (const SQLite::Exception& e) {
    throw StoreError(store.file().string() + ": " + e.what());
  }
}

// Binds bytes as a BLOB; an empty span stays a zero-length BLOB rather than NULL.
inline void bind_blob(SQLite::Statement& statement, int index, std::span<const std::uint8_t> bytes) {
  static constexpr std::uint8_t kNothing = 0;
  statement.bind(index, bytes.empty() ? &kNothing : bytes.data(), static_cast<int>(bytes.size()));
}

inline std::vector<std::uint8_t> blob_column(const SQLite::Column& column) {
  const auto* data = static_cast<const std::uint8_t*>(column.getBlob());
  return std::vector<std::uint8_t>(data, data + column.getBytes());
}

}  // namespace autocolor::db
