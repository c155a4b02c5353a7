#pragma once
// Counters the loop, the HTTP server and the stream update, rendered in Prometheus' text format at /metrics.

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

#include "server/daemon/live_stream.hpp"

namespace autocolor::daemon {

// The stages of snapshot.hpp's StageTimes.
enum class Stage { Capture, VisionLocalization, Illumination };
inline constexpr std::array<const char*, 3> kStageNames = {"capture", "vision_localization", "illumination"};

// Algorithm 1's outcomes of the every-0.5 s test.
enum class Decision { Stay, Switch, NewIllumination };
inline constexpr std::array<const char*, 3> kDecisionNames = {"stay", "switch", "new"};

class Metrics {
 public:
  void count_frame() { frames_.fetch_add(1, std::memory_order_relaxed); }
  void set_loop_rate(double hz) { loop_rate_millihz_.store(static_cast<std::uint64_t>(hz * 1000), std::memory_order_relaxed); }
  void add_stage_time(Stage stage, double seconds);
  void count_decision(Decision decision) { decisions_[static_cast<int>(decision)].fetch_add(1, std::memory_order_relaxed); }
  void count_http_response(int status);

  // The text exposition format (version 0.0.4); stream figures are read from the stream server.
  std::string render(const StreamStats& stream) const;

 private:
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> loop_rate_millihz_{0};
  std::array<std::atomic<std::uint64_t>, kStageNames.size()> stage_nanoseconds_{};
  std::array<std::atomic<std::uint64_t>, kStageNames.size()> stage_counts_{};
  std::array<std::atomic<std::uint64_t>, kDecisionNames.size()> decisions_{};
  std::array<std::atomic<std::uint64_t>, 6> http_responses_by_class_{};  // index status / 100
};

}  // namespace autocolor::daemon
