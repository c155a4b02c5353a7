#pragma once
// The live stream's channels and how a snapshot becomes their messages (JSON encoding, Foxglove schemas).

#include <memory>

#include "server/daemon/event_log.hpp"
#include "server/daemon/live_stream.hpp"
#include "server/daemon/snapshot.hpp"

namespace autocolor::daemon {

enum ChannelId : std::uint32_t {
  kCameraImage = 1,
  kSegmentation,
  kDetections,
  kPoseEstimate,
  kTruePose,
  kParticles,
  kPlannedPath,
  kJsDistance,
  kEvents,
};

// Reads the latest snapshot and the event log; encodes each frame once for all clients.
std::unique_ptr<StreamSource> make_snapshot_stream_source(const SnapshotBox& snapshots, const EventLog& events);

}  // namespace autocolor::daemon
