#include "server/daemon/metrics.hpp"

#include <sstream>

namespace autocolor::daemon {

void Metrics::add_stage_time(Stage stage, double seconds) {
  const auto index = static_cast<std::size_t>(stage);
  stage_nanoseconds_[index].fetch_add(static_cast<std::uint64_t>(seconds * 1e9), std::memory_order_relaxed);
  stage_counts_[index].fetch_add(1, std::memory_order_relaxed);
}

void Metrics::count_http_response(int status) {
  const int status_class = status / 100;
  if (status_class >= 1 && status_class <= 5) http_responses_by_class_[status_class].fetch_add(1, std::memory_order_relaxed);
}

std::string Metrics::render(const StreamStats& stream) const {
  std::ostringstream out;
  auto load = [](const std::atomic<std::uint64_t>& value) { return value.load(std::memory_order_relaxed); };

  out << "# HELP autocolor_loop_frames_total Camera frames the loop processed.\n"
      << "# TYPE autocolor_loop_frames_total counter\n"
      << "autocolor_loop_frames_total " << load(frames_) << "\n";
  out << "# HELP autocolor_loop_rate_hz Frames per second of wall time over the last second.\n"
      << "# TYPE autocolor_loop_rate_hz gauge\n"
      << "autocolor_loop_rate_hz " << static_cast<double>(load(loop_rate_millihz_)) / 1000.0 << "\n";
  out << "# HELP autocolor_stage_seconds Time spent in each stage of the per-frame pipeline.\n"
      << "# TYPE autocolor_stage_seconds summary\n";
  for (std::size_t i = 0; i < kStageNames.size(); ++i) {
    out << "autocolor_stage_seconds_sum{stage=\"" << kStageNames[i] << "\"} "
        << static_cast<double>(load(stage_nanoseconds_[i])) * 1e-9 << "\n"
        << "autocolor_stage_seconds_count{stage=\"" << kStageNames[i] << "\"} " << load(stage_counts_[i]) << "\n";
  }
  out << "# HELP autocolor_illumination_decisions_total Outcomes of the every-0.5 s illumination test.\n"
      << "# TYPE autocolor_illumination_decisions_total counter\n";
  for (std::size_t i = 0; i < kDecisionNames.size(); ++i) {
    out << "autocolor_illumination_decisions_total{decision=\"" << kDecisionNames[i] << "\"} " << load(decisions_[i])
        << "\n";
  }
  out << "# HELP autocolor_http_responses_total HTTP responses by status class.\n"
      << "# TYPE autocolor_http_responses_total counter\n";
  for (int c = 1; c <= 5; ++c) {
    out << "autocolor_http_responses_total{class=\"" << c << "xx\"} " << load(http_responses_by_class_[c]) << "\n";
  }
  out << "# HELP autocolor_stream_clients Live-stream clients connected.\n"
      << "# TYPE autocolor_stream_clients gauge\n"
      << "autocolor_stream_clients " << stream.clients << "\n"
      << "# HELP autocolor_stream_messages_sent_total Messages sent on the live stream.\n"
      << "# TYPE autocolor_stream_messages_sent_total counter\n"
      << "autocolor_stream_messages_sent_total " << stream.messages_sent << "\n"
      << "# HELP autocolor_stream_messages_dropped_total Messages not sent to slow clients.\n"
      << "# TYPE autocolor_stream_messages_dropped_total counter\n"
      << "autocolor_stream_messages_dropped_total " << stream.messages_dropped << "\n"
      << "# HELP autocolor_stream_bytes_sent_total Payload bytes sent on the live stream.\n"
      << "# TYPE autocolor_stream_bytes_sent_total counter\n"
      << "autocolor_stream_bytes_sent_total " << stream.bytes_sent << "\n";
  return out.str();
}

}  // namespace autocolor::daemon
