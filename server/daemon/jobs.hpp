#pragma once
// Long-running work started over REST (learning an illumination's colors): one job at a time on its own
// thread, its progress readable by anyone. A job's function reports progress and returns a result line.

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace autocolor::daemon {

enum class JobState { Queued, Running, Succeeded, Failed };
const char* name_of(JobState state);

struct JobStatus {
  std::uint64_t id = 0;
  std::string kind;         // e.g. "learn"
  std::string description;  // what the job really does, for people
  JobState state = JobState::Queued;
  double progress = 0;      // 0..1
  std::string step;         // what it is doing now
  std::string result;       // when finished: what came of it, or the error
  double created_unix_s = 0, finished_unix_s = 0;
};

class JobRunner {
 public:
  // Reports progress (0..1) and the current step; safe to call from the job's thread.
  using Progress = std::function<void(double progress, const std::string& step)>;
  using Work = std::function<std::string(const Progress& progress)>;

  ~JobRunner();

  // Starts `work` unless a job is running (then returns nothing: the caller answers 409).
  std::optional<JobStatus> start(std::string kind, std::string description, Work work);
  std::optional<JobStatus> find(std::uint64_t id) const;
  std::vector<JobStatus> all() const;  // newest first
  bool busy() const;
  // Waits for the running job (used at shutdown; jobs are short).
  void join();

 private:
  void update(std::uint64_t id, const std::function<void(JobStatus&)>& change);

  mutable std::mutex mutex_;
  std::map<std::uint64_t, JobStatus> jobs_;
  std::uint64_t next_id_ = 1;
  bool running_ = false;
  std::thread thread_;
};

}  // namespace autocolor::daemon
