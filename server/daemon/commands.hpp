#pragma once
// Requests to the loop thread. REST handlers and jobs only enqueue these; the loop applies them between frames.

#include <memory>
#include <mutex>
#include <optional>
#include <queue>
#include <string>
#include <variant>

#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/learn_ticket.hpp"
#include "server/daemon/simulation_access.hpp"

namespace autocolor::daemon {

struct ChangeLighting {
  Lighting target;
  LightingChange change = LightingChange::Step;
  double duration_s = 0;
};

// A stored illumination chosen by hand: the loop's adapter is rebuilt with it in use.
struct UseIllumination {
  std::shared_ptr<const IlluminationEntry> illumination;
  std::string reason;  // for the event log
};

// Run a learning session for the light of the moment (Algorithm 2) and use what it learns; the ticket hears
// its progress and outcome. `name` is the new illumination's (empty: the loop names it).
struct LearnIllumination {
  std::string name;
  std::shared_ptr<LearnTicket> ticket;
};

using Command = std::variant<ChangeLighting, UseIllumination, LearnIllumination>;

// Many producers, one consumer (the loop); bounded so a flood of requests cannot grow memory.
class CommandQueue {
 public:
  explicit CommandQueue(std::size_t capacity = 256) : capacity_(capacity) {}

  // False when full: the caller answers 503 instead of blocking.
  bool push(Command command) {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= capacity_) return false;
    queue_.push(std::move(command));
    return true;
  }
  std::optional<Command> pop() {
    std::lock_guard lock(mutex_);
    if (queue_.empty()) return std::nullopt;
    Command command = std::move(queue_.front());
    queue_.pop();
    return command;
  }

 private:
  std::mutex mutex_;
  std::queue<Command> queue_;
  std::size_t capacity_;
};

}  // namespace autocolor::daemon
