#pragma once
// Stores what the loop learns (new illuminations, minor revisions) from a thread of its own, so that the loop
// never waits for the disk (the catalog writes through to the store). Each illumination keeps its newest minor
// revision only: a new revision replaces the one before (minor changes must not breed maps).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "server/daemon/illumination_catalog.hpp"

namespace autocolor::daemon {

struct WriteResult {
  std::uint64_t token = 0;  // the write's, as add() returned it
  std::optional<IlluminationId> id;  // the stored entry's; nothing when the store refused it
  std::string name;         // as stored (a taken name gets a suffix)
  std::string error;        // why it was refused
};

class IlluminationWriter {
 public:
  using Done = std::function<void(const WriteResult&)>;

  // Learns the catalog's existing revisions, so the first new revision of an illumination replaces its stored one.
  explicit IlluminationWriter(IlluminationCatalog& catalog);
  ~IlluminationWriter();  // stores what is queued, then stops

  // Queues `entry` as a new illumination; `done` (may be empty) runs on the writer's thread once stored.
  std::uint64_t add(IlluminationEntry entry, Done done = {});
  // Queues `entry` as the newest minor revision of `root` (entry.revision_of is set to it).
  std::uint64_t add_revision(IlluminationId root, IlluminationEntry entry);

  // Results of finished writes, oldest first, each once.
  std::vector<WriteResult> take_results();
  // Writes queued or running: while any is, the catalog may hold what take_results() has not told yet.
  std::size_t in_flight() const;

 private:
  struct Task {
    std::uint64_t token;
    std::optional<IlluminationId> revises;
    IlluminationEntry entry;
    Done done;
  };
  std::uint64_t enqueue(Task task);
  WriteResult write(Task& task);
  void run();

  IlluminationCatalog& catalog_;
  std::map<IlluminationId, std::vector<IlluminationId>> revisions_;  // root -> stored revisions; the writer thread's
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Task> queue_;
  std::vector<WriteResult> results_;
  std::size_t in_flight_ = 0;
  std::uint64_t next_token_ = 1;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace autocolor::daemon
