// The event log: appended by the daemon, read with `since` cursors by the REST API and the stream.
#include <SQLiteCpp/Statement.h>

#include "db/internal/connection.hpp"

namespace autocolor::db {
namespace {

std::vector<Event> read_events(SQLite::Statement& query) {
  std::vector<Event> events;
  while (query.executeStep()) {
    Event e;
    e.id = query.getColumn(0).getInt64();
    e.event.time = {query.getColumn(1).getDouble(), query.getColumn(2).getInt64()};
    e.event.kind = query.getColumn(3).getString();
    e.event.message = query.getColumn(4).getString();
    e.event.payload = nlohmann::json::parse(query.getColumn(5).getString());
    events.push_back(std::move(e));
  }
  return events;
}

constexpr const char* kSelect = "SELECT id, robot_time_s, wall_time_ms, kind, message, payload FROM event ";

std::int64_t as_limit(std::size_t limit) {
  return static_cast<std::int64_t>(std::min<std::size_t>(limit, std::numeric_limits<std::int64_t>::max()));
}

}  // namespace

EventId Store::append_event(const NewEvent& event) {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement insert(db,
                             "INSERT INTO event (robot_time_s, wall_time_ms, kind, message, payload) "
                             "VALUES (?, ?, ?, ?, ?)");
    insert.bind(1, event.time.robot_time_s);
    insert.bind(2, event.time.wall_time_ms);
    insert.bind(3, event.kind);
    insert.bind(4, event.message);
    insert.bind(5, event.payload.dump());
    insert.exec();
    return db.getLastInsertRowid();
  });
}

std::vector<Event> Store::events_since(EventId after, std::size_t limit) const {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement query(db, std::string(kSelect) + "WHERE id > ? ORDER BY id LIMIT ?");
    query.bind(1, after);
    query.bind(2, as_limit(limit));
    return read_events(query);
  });
}

std::vector<Event> Store::events_since_wall_time(std::int64_t wall_time_ms, std::size_t limit) const {
  return with_database(*this, [&](SQLite::Database& db) {
    SQLite::Statement query(db, std::string(kSelect) + "WHERE wall_time_ms >= ? ORDER BY id LIMIT ?");
    query.bind(1, wall_time_ms);
    query.bind(2, as_limit(limit));
    return read_events(query);
  });
}

}  // namespace autocolor::db
