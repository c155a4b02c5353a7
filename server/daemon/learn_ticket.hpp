#pragma once
// One learning session asked of the loop thread, as a job sees it: the loop reports progress and the outcome on
// it, the job's thread waits for the outcome and passes the progress on. Thread-safe.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

namespace autocolor::daemon {

class LearnTicket {
 public:
  using Progress = std::function<void(double progress, const std::string& step)>;

  struct Outcome {
    bool succeeded = false;
    std::string message;
  };

  void report(double progress, std::string step) {
    {
      std::lock_guard lock(mutex_);
      progress_ = progress;
      step_ = std::move(step);
      reported_ = true;
    }
    changed_.notify_all();
  }
  // The first outcome counts; later ones are ignored.
  void succeed(std::string result) { finish(true, std::move(result)); }
  void fail(std::string reason) { finish(false, std::move(reason)); }

  // Blocks until the outcome, handing each progress report to `progress` (may be empty) on the caller's thread.
  Outcome wait(const Progress& progress) {
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return outcome_.has_value() || reported_; });
      if (reported_) {
        reported_ = false;
        const double fraction = progress_;
        const std::string step = step_;
        lock.unlock();
        if (progress) progress(fraction, step);
        lock.lock();
      }
      if (outcome_) return *outcome_;
    }
  }

 private:
  void finish(bool succeeded, std::string message) {
    {
      std::lock_guard lock(mutex_);
      if (outcome_) return;
      outcome_ = Outcome{succeeded, std::move(message)};
    }
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  double progress_ = 0;
  std::string step_;
  bool reported_ = false;
  std::optional<Outcome> outcome_;
};

}  // namespace autocolor::daemon
