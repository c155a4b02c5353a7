#pragma once
// The daemon's event log: what happened (decisions, jobs, lighting changes, errors), numbered so that
// readers ask for what is new (`GET /api/v1/events?since=N`, the /events channel). Thread-safe, bounded.

#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace autocolor::daemon {

enum class EventLevel { Info, Warning, Error };
const char* name_of(EventLevel level);

struct Event {
  std::uint64_t sequence = 0;  // from 1, increasing
  double unix_time_s = 0;      // wall clock when logged
  double robot_time_s = 0;
  EventLevel level = EventLevel::Info;
  std::string source;  // "loop", "jobs", "api", ...
  std::string message;
};

class EventLog {
 public:
  explicit EventLog(std::size_t capacity = 10000) : capacity_(capacity) {}

  // `on_append` sees every event after it is numbered (the store persists them); may be empty.
  void set_listener(std::function<void(const Event&)> on_append);

  std::uint64_t append(EventLevel level, std::string source, std::string message, double robot_time_s = 0);
  // Events with sequence > since, oldest first, at most `limit`.
  std::vector<Event> since(std::uint64_t since, std::size_t limit = 1000) const;
  std::uint64_t last_sequence() const;

 private:
  mutable std::mutex mutex_;
  std::deque<Event> events_;
  std::size_t capacity_;
  std::uint64_t next_sequence_ = 1;
  std::function<void(const Event&)> on_append_;
};

}  // namespace autocolor::daemon
