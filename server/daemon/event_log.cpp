#include "server/daemon/event_log.hpp"

#include <algorithm>
#include <chrono>

namespace autocolor::daemon {

const char* name_of(EventLevel level) {
  switch (level) {
    case EventLevel::Info: return "info";
    case EventLevel::Warning: return "warning";
    case EventLevel::Error: return "error";
  }
  return "info";
}

void EventLog::set_listener(std::function<void(const Event&)> on_append) {
  std::lock_guard lock(mutex_);
  on_append_ = std::move(on_append);
}

std::uint64_t EventLog::append(EventLevel level, std::string source, std::string message, double robot_time_s) {
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::lock_guard lock(mutex_);
  Event event{next_sequence_++, now, robot_time_s, level, std::move(source), std::move(message)};
  if (on_append_) on_append_(event);
  events_.push_back(std::move(event));
  if (events_.size() > capacity_) events_.pop_front();
  return events_.back().sequence;
}

std::vector<Event> EventLog::since(std::uint64_t since, std::size_t limit) const {
  std::lock_guard lock(mutex_);
  auto first = std::upper_bound(events_.begin(), events_.end(), since,
                                [](std::uint64_t s, const Event& e) { return s < e.sequence; });
  std::vector<Event> out;
  for (; first != events_.end() && out.size() < limit; ++first) out.push_back(*first);
  return out;
}

std::uint64_t EventLog::last_sequence() const {
  std::lock_guard lock(mutex_);
  return next_sequence_ - 1;
}

}  // namespace autocolor::daemon
