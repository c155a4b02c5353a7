#include "server/daemon/stream_channels.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "server/daemon/image_encoding.hpp"
#include "core/color/display_palette.hpp"

namespace autocolor::daemon {
namespace {

using Json = nlohmann::json;

// JSON schemas of the Foxglove message types used here (the fields we send).
const char* const kTimeSchema = R"({"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}})";

std::string object_schema(const std::string& title, const std::string& properties) {
  return R"({"title":")" + title + R"(","type":"object","properties":{)" + properties + "}}";
}

std::string pose_schema() {
  return R"({"type":"object","properties":{"position":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}},"orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}}}})";
}

std::vector<ChannelInfo> channel_table() {
  const std::string time = std::string("\"timestamp\":") + kTimeSchema;
  const std::string compressed_image =
      object_schema("foxglove.CompressedImage", time + R"(,"frame_id":{"type":"string"},"data":{"type":"string","contentEncoding":"base64"},"format":{"type":"string"})");
  const std::string point2 = R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"}}})";
  const std::string color = R"({"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},"b":{"type":"number"},"a":{"type":"number"}}})";
  const std::string annotations = object_schema(
      "foxglove.ImageAnnotations",
      R"("circles":{"type":"array"},"points":{"type":"array","items":{"type":"object","properties":{)" + time +
          R"(,"type":{"type":"integer"},"points":{"type":"array","items":)" + point2 + R"(},"outline_color":)" + color +
          R"(,"outline_colors":{"type":"array"},"fill_color":)" + color + R"(,"thickness":{"type":"number"}}}},"texts":{"type":"array","items":{"type":"object","properties":{)" +
          time + R"(,"position":)" + point2 + R"(,"text":{"type":"string"},"font_size":{"type":"number"},"text_color":)" + color +
          R"(,"background_color":)" + color + "}}}");
  const std::string pose_in_frame =
      object_schema("foxglove.PoseInFrame", time + R"(,"frame_id":{"type":"string"},"pose":)" + pose_schema());
  // The estimate adds its covariance: 9 numbers, row-major over (x m, y m, yaw rad); Foxglove tools ignore it.
  const std::string estimate_in_frame = object_schema(
      "foxglove.PoseInFrame", time + R"(,"frame_id":{"type":"string"},"pose":)" + pose_schema() +
                                  R"(,"covariance":{"type":"array","items":{"type":"number"}})");
  const std::string poses_in_frame = object_schema(
      "foxglove.PosesInFrame", time + R"(,"frame_id":{"type":"string"},"poses":{"type":"array","items":)" + pose_schema() + "}");
  const std::string js_distance = object_schema(
      "autocolor.IlluminationTest",
      R"("robot_time_s":{"type":"number"},"current":{"type":"string"},"distances":{"type":"array","items":{"type":"object","properties":{"illumination_id":{"type":"string"},"average_distance":{"type":"number"},"mean":{"type":"number"},"upper_bound":{"type":"number"},"within_range":{"type":"boolean"}}}})");
  const std::string log = object_schema(
      "foxglove.Log", time + R"(,"level":{"type":"integer"},"message":{"type":"string"},"name":{"type":"string"},"file":{"type":"string"},"line":{"type":"integer"})");
  auto channel = [](ChannelId id, const char* topic, const char* schema_name, const std::string& schema) {
    return ChannelInfo{id, topic, "json", schema_name, schema, "jsonschema"};
  };
  return {
      channel(kCameraImage, "/camera/image", "foxglove.CompressedImage", compressed_image),
      channel(kSegmentation, "/camera/segmentation", "foxglove.CompressedImage", compressed_image),
      channel(kDetections, "/vision/detections", "foxglove.ImageAnnotations", annotations),
      channel(kPoseEstimate, "/localization/pose", "foxglove.PoseInFrame", estimate_in_frame),
      channel(kTruePose, "/simulation/true_pose", "foxglove.PoseInFrame", pose_in_frame),
      channel(kParticles, "/localization/particles", "foxglove.PosesInFrame", poses_in_frame),
      channel(kPlannedPath, "/planning/path", "foxglove.PosesInFrame", poses_in_frame),
      channel(kJsDistance, "/illumination/js_distance", "autocolor.IlluminationTest", js_distance),
      channel(kEvents, "/events", "foxglove.Log", log),
  };
}

std::uint64_t to_ns(double seconds) { return static_cast<std::uint64_t>(std::llround(seconds * 1e9)); }

Json time_json(std::uint64_t ns) { return {{"sec", ns / 1'000'000'000}, {"nsec", ns % 1'000'000'000}}; }

// Field poses in metres with a yaw quaternion, as Foxglove's 3D panel expects.
Json pose_json(const world::Pose2D& pose) {
  return {{"position", {{"x", pose.x / 1000.0}, {"y", pose.y / 1000.0}, {"z", 0.0}}},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(pose.theta / 2)}, {"w", std::cos(pose.theta / 2)}}}};
}

Json covariance_json(const Eigen::Matrix3d& millimetre_covariance) {
  const Eigen::Vector3d to_si(1e-3, 1e-3, 1.0);
  Json values = Json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) values.push_back(millimetre_covariance(r, c) * to_si[r] * to_si[c]);
  return values;
}

Json poses_json(std::uint64_t ns, const std::vector<world::Pose2D>& poses) {
  Json array = Json::array();
  for (const auto& pose : poses) array.push_back(pose_json(pose));
  return {{"timestamp", time_json(ns)}, {"frame_id", "field"}, {"poses", array}};
}

Json image_json(std::uint64_t ns, const std::string& format, const std::string& bytes) {
  return {{"timestamp", time_json(ns)}, {"frame_id", "camera"}, {"format", format}, {"data", base64(bytes)}};
}

Json rgba(const cv::Vec3b& bgr) { return {{"r", bgr[2] / 255.0}, {"g", bgr[1] / 255.0}, {"b", bgr[0] / 255.0}, {"a", 1.0}}; }

Json detections_json(std::uint64_t ns, const std::vector<Detection>& detections);

int foxglove_log_level(EventLevel level) {
  switch (level) {
    case EventLevel::Info: return 2;
    case EventLevel::Warning: return 3;
    case EventLevel::Error: return 4;
  }
  return 2;
}

class SnapshotStreamSource final : public StreamSource {
 public:
  SnapshotStreamSource(const SnapshotBox& snapshots, const EventLog& events)
      : snapshots_(snapshots), events_(events), last_event_(events.last_sequence()) {}

  std::vector<ChannelInfo> channels() const override { return channel_table(); }

  std::vector<StreamMessage> poll(const std::vector<bool>& subscribed) override {
    std::vector<StreamMessage> messages;
    auto wants = [&](ChannelId id) { return id < subscribed.size() && subscribed[id]; };
    const auto snapshot = snapshots_.latest();
    if (snapshot && snapshot->sequence != last_sequence_) {
      last_sequence_ = snapshot->sequence;
      const std::uint64_t ns = to_ns(snapshot->unix_time_s);
      auto add = [&](ChannelId id, const Json& json) { messages.push_back({id, ns, json.dump()}); };
      if (wants(kCameraImage) && !snapshot->frame.empty()) {
        add(kCameraImage, image_json(ns, "jpeg", encode_jpeg(snapshot->frame)));
      }
      if (wants(kSegmentation) && !snapshot->labels.empty() && snapshot->color_map) {
        add(kSegmentation, image_json(ns, "png", encode_label_png(snapshot->labels, snapshot->color_map->label_names())));
      }
      if (wants(kDetections)) add(kDetections, detections_json(ns, snapshot->detections));
      if (wants(kPoseEstimate) && snapshot->pose_estimate) {
        add(kPoseEstimate, {{"timestamp", time_json(ns)},
                            {"frame_id", "field"},
                            {"pose", pose_json(snapshot->pose_estimate->mean)},
                            {"covariance", covariance_json(snapshot->pose_estimate->covariance)}});
      }
      if (wants(kTruePose) && snapshot->true_pose) {
        add(kTruePose, {{"timestamp", time_json(ns)}, {"frame_id", "field"}, {"pose", pose_json(*snapshot->true_pose)}});
      }
      if (wants(kParticles)) {
        std::vector<world::Pose2D> poses;
        poses.reserve(snapshot->particles.size());
        for (const auto& particle : snapshot->particles) poses.push_back(particle.pose);
        add(kParticles, poses_json(ns, poses));
      }
      if (wants(kPlannedPath)) add(kPlannedPath, poses_json(ns, snapshot->planned_path));
      const auto& test = snapshot->illumination_test;
      if (test && test->robot_time_s != last_test_time_) {
        last_test_time_ = test->robot_time_s;
        if (wants(kJsDistance)) add(kJsDistance, illumination_test_json(*test));
      }
    }
    for (const auto& event : events_.since(last_event_)) {
      last_event_ = event.sequence;
      if (!wants(kEvents)) continue;
      const std::uint64_t ns = to_ns(event.unix_time_s);
      messages.push_back({kEvents, ns,
                          Json{{"timestamp", time_json(ns)},
                               {"level", foxglove_log_level(event.level)},
                               {"message", event.message},
                               {"name", event.source},
                               {"file", ""},
                               {"line", 0}}
                              .dump()});
    }
    return messages;
  }

 private:
  static Json illumination_test_json(const IlluminationTest& test) {
    Json distances = Json::array();
    for (const auto& d : test.distances) {
      distances.push_back({{"illumination_id", d.illumination_id},
                           {"average_distance", d.average_distance},
                           {"mean", d.mean},
                           {"upper_bound", d.upper_bound},
                           {"within_range", d.within_range}});
    }
    return {{"robot_time_s", test.robot_time_s}, {"current", test.current_illumination_id}, {"distances", distances}};
  }

  const SnapshotBox& snapshots_;
  const EventLog& events_;
  std::uint64_t last_sequence_ = 0;
  double last_test_time_ = -1;
  std::uint64_t last_event_;
};

Json detections_json(std::uint64_t ns, const std::vector<Detection>& detections) {
  Json points = Json::array(), texts = Json::array();
  for (const auto& detection : detections) {
    const auto& box = detection.box;
    const Json color = rgba(color::display_bgr(detection.color));
    points.push_back({{"timestamp", time_json(ns)},
                      {"type", 2},  // LINE_LOOP
                      {"points", Json::array({{{"x", box.x}, {"y", box.y}},
                                              {{"x", box.x + box.width}, {"y", box.y}},
                                              {{"x", box.x + box.width}, {"y", box.y + box.height}},
                                              {{"x", box.x}, {"y", box.y + box.height}}})},
                      {"outline_color", color},
                      {"outline_colors", Json::array()},
                      {"fill_color", {{"r", 0}, {"g", 0}, {"b", 0}, {"a", 0}}},
                      {"thickness", 1.5}});
    texts.push_back({{"timestamp", time_json(ns)},
                     {"position", {{"x", box.x}, {"y", std::max(0, box.y - 2)}}},
                     {"text", detection.object_id.empty() ? detection.color : detection.object_id},
                     {"font_size", 9},
                     {"text_color", color},
                     {"background_color", {{"r", 0}, {"g", 0}, {"b", 0}, {"a", 0.5}}}});
  }
  return {{"circles", Json::array()}, {"points", points}, {"texts", texts}};
}

}  // namespace

std::unique_ptr<StreamSource> make_snapshot_stream_source(const SnapshotBox& snapshots, const EventLog& events) {
  return std::make_unique<SnapshotStreamSource>(snapshots, events);
}

}  // namespace autocolor::daemon
