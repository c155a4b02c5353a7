#include "server/daemon/jobs.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

namespace autocolor::daemon {
namespace {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

const char* name_of(JobState state) {
  switch (state) {
    case JobState::Queued: return "queued";
    case JobState::Running: return "running";
    case JobState::Succeeded: return "succeeded";
    case JobState::Failed: return "failed";
  }
  return "failed";
}

JobRunner::~JobRunner() { join(); }

std::optional<JobStatus> JobRunner::start(std::string kind, std::string description, Work work) {
  std::lock_guard lock(mutex_);
  if (running_) return std::nullopt;
  if (thread_.joinable()) thread_.join();  // the previous job has finished: only its thread is left
  const std::uint64_t id = next_id_++;
  JobStatus status{id, std::move(kind), std::move(description), JobState::Running, 0, "starting", "", unix_now(), 0};
  jobs_[id] = status;
  running_ = true;
  thread_ = std::thread([this, id, work = std::move(work)] {
    auto progress = [this, id](double fraction, const std::string& step) {
      update(id, [&](JobStatus& job) {
        job.progress = std::clamp(fraction, 0.0, 1.0);
        job.step = step;
      });
    };
    JobState state = JobState::Succeeded;
    std::string result;
    try {
      result = work(progress);
    } catch (const std::exception& error) {
      state = JobState::Failed;
      result = error.what();
    }
    std::lock_guard job_lock(mutex_);
    JobStatus& job = jobs_[id];
    job.state = state;
    job.result = result;
    if (state == JobState::Succeeded) job.progress = 1;
    job.step = state == JobState::Succeeded ? "done" : "failed";
    job.finished_unix_s = unix_now();
    running_ = false;
  });
  return status;
}

void JobRunner::update(std::uint64_t id, const std::function<void(JobStatus&)>& change) {
  std::lock_guard lock(mutex_);
  change(jobs_[id]);
}

std::optional<JobStatus> JobRunner::find(std::uint64_t id) const {
  std::lock_guard lock(mutex_);
  auto found = jobs_.find(id);
  if (found == jobs_.end()) return std::nullopt;
  return found->second;
}

std::vector<JobStatus> JobRunner::all() const {
  std::lock_guard lock(mutex_);
  std::vector<JobStatus> out;
  for (auto it = jobs_.rbegin(); it != jobs_.rend(); ++it) out.push_back(it->second);
  return out;
}

bool JobRunner::busy() const {
  std::lock_guard lock(mutex_);
  return running_;
}

void JobRunner::join() {
  std::thread finishing;
  {
    std::lock_guard lock(mutex_);
    finishing = std::move(thread_);
  }
  if (finishing.joinable()) finishing.join();
}

}  // namespace autocolor::daemon
