#pragma once
// The store's schema as numbered migrations: migration k takes a database from PRAGMA user_version k-1 to k.

#include <SQLiteCpp/Database.h>

namespace autocolor::db::internal {

// 'ACLR': marks a file as ours (PRAGMA application_id), set by migration 1.
inline constexpr int kApplicationId = 0x41434c52;

int latest_schema_version();

// Applies migrations user_version+1 .. target, each with its version bump in its own transaction.
// Needs user_version <= target <= latest_schema_version().
void migrate(SQLite::Database& db, int target);

}  // namespace autocolor::db::internal
