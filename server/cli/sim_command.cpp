#include "server/cli/sim_command.hpp"

#include "server/cli/number_arguments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/color/display_palette.hpp"
#include "core/color/label.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/camera_stats.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/random_views.hpp"
#include "robot/sources/ycc_png.hpp"

namespace autocolor::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Bad command-line input; main() prints the message and exits non-zero.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct LightingArguments {
  // NaN: not given, the scenario's light at time 0 holds.
  double lux = std::numeric_limits<double>::quiet_NaN(), cct_k = std::numeric_limits<double>::quiet_NaN();
};

scenario::Lighting resolve_lighting(const LightingArguments& arguments, const scenario::Scenario& scenario) {
  scenario::Lighting lighting = scenario.lighting.at(0.0);
  if (!std::isnan(arguments.lux)) {
    if (!(arguments.lux > 0)) throw UsageError("--lux: expected an illuminance > 0, got " + std::to_string(arguments.lux));
    lighting.lux = arguments.lux;
  }
  if (!std::isnan(arguments.cct_k)) {
    if (arguments.cct_k < scenario::kMinCctK || arguments.cct_k > scenario::kMaxCctK)
      throw UsageError("--cct: expected a color temperature in 1500..10000 K, got " + std::to_string(arguments.cct_k));
    lighting.cct_k = arguments.cct_k;
  }
  return lighting;
}

void add_lighting_options(CLI::App& command, LightingArguments& lighting) {
  command.add_option("--lux", lighting.lux, "Illuminance in lux (> 0); default: the scenario's light at time 0");
  command.add_option("--cct", lighting.cct_k, "Color temperature in K (1500..10000); default: the scenario's");
}

// Refuses to write into an existing file; creates the folder (and its parents).
void prepare_output_folder(const fs::path& folder) {
  if (fs::exists(folder) && !fs::is_directory(folder)) throw UsageError("--out: " + folder.string() + " is not a folder");
  fs::create_directories(folder);
}

void write_png(const fs::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error(path.string() + ": cannot write the image");
}

void write_json(const fs::path& path, const json& document) {
  std::ofstream file(path);
  file << document.dump(2) << "\n";
  if (!file) throw std::runtime_error(path.string() + ": cannot write the file");
}

std::vector<std::string> field_color_names() {
  return {color::kFieldColorNames.begin(), color::kFieldColorNames.end()};
}

json pose_json(const world::Pose2D& pose) {
  return {{"x_mm", pose.x}, {"y_mm", pose.y}, {"theta_deg", world::rad_to_deg(pose.theta)}};
}

// What each object id in the frame stands for, with its pixel count and bounding box.
json visible_objects(const scenario::Scenario& scenario, const cv::Mat1b& object_ids) {
  std::vector<std::string> names(256);
  names[sim::kBackgroundId] = "background";
  names[sim::kCarpetId] = "carpet";
  names[sim::kLineId] = "lines";
  std::size_t id = sim::kFirstObjectId;
  for (const world::FieldObject& object : scenario.field.objects) names[id++] = object.id;
  for (const scenario::ClutterBox& clutter : scenario.clutter) names[id++] = clutter.id;
  struct Extent {
    int pixels = 0, left = 1 << 30, top = 1 << 30, right = -1, bottom = -1;
  };
  std::map<int, Extent> extents;
  for (int row = 0; row < object_ids.rows; ++row) {
    for (int col = 0; col < object_ids.cols; ++col) {
      Extent& e = extents[object_ids(row, col)];
      ++e.pixels;
      e.left = std::min(e.left, col), e.right = std::max(e.right, col);
      e.top = std::min(e.top, row), e.bottom = std::max(e.bottom, row);
    }
  }
  json objects = json::array();
  for (const auto& [object_id, e] : extents) {
    objects.push_back({{"id", names[static_cast<std::size_t>(object_id)]},
                       {"object_id", object_id},
                       {"pixels", e.pixels},
                       {"bbox", {{"x", e.left}, {"y", e.top}, {"width", e.right - e.left + 1}, {"height", e.bottom - e.top + 1}}}});
  }
  return objects;
}

// ----------------------------------------------------------------------------------------------------- render
struct RenderArguments {
  std::string scenario, pose, head = "0,-20", out;
  LightingArguments lighting;
};

void run_render(const RenderArguments& arguments) {
  const scenario::Scenario scenario = scenario::load_scenario(arguments.scenario);
  const std::vector<double> pose = parse_number_list(arguments.pose, 3, "--pose", "X,Y,THETA (mm, mm, degrees)");
  const std::vector<double> head = parse_number_list(arguments.head, 2, "--head", "PAN,TILT (degrees)");
  const scenario::Lighting lighting = resolve_lighting(arguments.lighting, scenario);
  const world::Pose2D body{pose[0], pose[1], world::deg_to_rad(pose[2])};
  const world::HeadAngles angles{world::deg_to_rad(head[0]), world::deg_to_rad(head[1])};

  sim::FrameSimulator simulator(scenario);
  const world::CameraPose camera = world::camera_pose(body, angles);
  std::mt19937_64 rng(scenario.seed);
  sim::SimulatedFrame frame;
  simulator.render(camera, lighting, rng, frame);

  const fs::path out(arguments.out);
  prepare_output_folder(out);
  const std::vector<std::string> names = field_color_names();
  sources::write_ycc_png(out / "frame.png", frame.image);
  write_png(out / "preview.png", color::ycc_image_to_bgr(frame.image));
  write_png(out / "labels.png", frame.labels);
  write_png(out / "labels-preview.png", color::render_labels(frame.labels, names));
  json rotation = json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back({camera.field_from_camera(r, 0), camera.field_from_camera(r, 1), camera.field_from_camera(r, 2)});
  write_json(out / "truth.json",
             {{"scenario", scenario.name},
              {"pose", pose_json(body)},
              {"head", {{"pan_deg", head[0]}, {"tilt_deg", head[1]}}},
              {"camera", {{"position_mm", {camera.position.x(), camera.position.y(), camera.position.z()}},
                          {"field_from_camera", rotation}}},
              {"lighting", {{"lux", lighting.lux}, {"cct_k", lighting.cct_k}}},
              {"seed", scenario.seed},
              {"labels", names},
              {"objects", visible_objects(scenario, frame.object_ids)}});
  std::cout << "wrote frame.png, preview.png, labels.png, labels-preview.png, truth.json to " << out.string() << "\n";
}

// ---------------------------------------------------------------------------------------------------- dataset
struct DatasetArguments {
  std::string scenario, out;
  int frames = 0;
  std::uint64_t seed = 0;
  LightingArguments lighting;
};

void run_dataset(const DatasetArguments& arguments) {
  const scenario::Scenario scenario = scenario::load_scenario(arguments.scenario);
  if (arguments.frames <= 0) throw UsageError("--frames: expected a count > 0, got " + std::to_string(arguments.frames));
  const scenario::Lighting lighting = resolve_lighting(arguments.lighting, scenario);

  sim::FrameSimulator simulator(scenario);
  std::mt19937_64 rng(arguments.seed);
  const fs::path out(arguments.out);
  prepare_output_folder(out);
  fs::create_directories(out / "images");
  fs::create_directories(out / "labels");
  sim::SimulatedFrame frame;
  for (int i = 0; i < arguments.frames; ++i) {
    const sim::RandomView view = sim::draw_random_view(scenario.field, rng);
    simulator.render(world::camera_pose(view.body, view.head), lighting, rng, frame);
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", i);
    sources::write_ycc_png(out / "images" / name, frame.image);
    write_png(out / "labels" / name, frame.labels);
  }
  write_json(out / "labels.json", {{"colorspace", "YCbCr"}, {"unlabelled", color::kUnknownLabel}, {"labels", field_color_names()}});
  write_json(out / "dataset.json", {{"scenario", scenario.name},
                                    {"frames", arguments.frames},
                                    {"seed", arguments.seed},
                                    {"lighting", {{"lux", lighting.lux}, {"cct_k", lighting.cct_k}}}});
  std::cout << "wrote " << arguments.frames << " labelled frames to " << out.string() << "\n";
}

// ----------------------------------------------------------------------------------------------- camera-stats
void run_camera_stats(const std::string& folder, bool as_json) {
  if (!fs::is_directory(folder)) throw UsageError("--images: " + folder + " is not a folder");
  std::vector<fs::path> paths;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".png") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) throw UsageError("--images: no .png files in " + folder);
  std::vector<color::YccImage> frames;
  for (const fs::path& path : paths) frames.push_back(sources::read_ycc_png(path));
  const sim::CameraStats stats = sim::measure_camera_stats(frames);
  const auto triple = [](const std::array<double, 3>& v) { return json{v[0], v[1], v[2]}; };
  const json document = {{"frames", stats.frames},
                         {"noise_sd_p10_ycbcr", triple(stats.noise_sd_p10)},
                         {"noise_sd_median_ycbcr", triple(stats.noise_sd_median)},
                         {"corner_to_centre_y", stats.corner_to_centre_y},
                         {"corner_cb_shift", stats.corner_cb_shift},
                         {"corner_cr_shift", stats.corner_cr_shift}};
  if (as_json) {
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::printf("frames                      %d\n", stats.frames);
  std::printf("noise sd, flat (p10) Y Cb Cr  %.2f %.2f %.2f\n", stats.noise_sd_p10[0], stats.noise_sd_p10[1], stats.noise_sd_p10[2]);
  std::printf("noise sd, median     Y Cb Cr  %.2f %.2f %.2f\n", stats.noise_sd_median[0], stats.noise_sd_median[1],
              stats.noise_sd_median[2]);
  std::printf("corner / centre Y           %.3f\n", stats.corner_to_centre_y);
  std::printf("corner - centre Cb, Cr      %+.1f %+.1f\n", stats.corner_cb_shift, stats.corner_cr_shift);
}

}  // namespace

void add_sim_command(CLI::App& app) {
  CLI::App* sim = app.add_subcommand("sim", "The simulated ERS-7: render frames, write labelled data sets, camera statistics");
  sim->require_subcommand(1);

  auto render = std::make_shared<RenderArguments>();
  CLI::App* render_command = sim->add_subcommand("render", "Render one frame with its ground truth");
  render_command->add_option("--scenario", render->scenario, "Scenario file (JSON)")->required();
  render_command->add_option("--pose", render->pose, "Body pose X,Y,THETA (mm, mm, degrees)")->required();
  render_command->add_option("--head", render->head, "Head PAN,TILT in degrees (default 0,-20)");
  add_lighting_options(*render_command, render->lighting);
  render_command->add_option("--out", render->out, "Output folder")->required();
  render_command->callback([render] { run_render(*render); });

  auto dataset = std::make_shared<DatasetArguments>();
  CLI::App* dataset_command = sim->add_subcommand("dataset", "Write a labelled folder (images/, labels/, labels.json) from random poses");
  dataset_command->add_option("--scenario", dataset->scenario, "Scenario file (JSON)")->required();
  dataset_command->add_option("--frames", dataset->frames, "Number of frames")->required();
  dataset_command->add_option("--seed", dataset->seed, "Seed of the poses and the noise")->required();
  add_lighting_options(*dataset_command, dataset->lighting);
  dataset_command->add_option("--out", dataset->out, "Output folder")->required();
  dataset_command->callback([dataset] { run_dataset(*dataset); });

  auto stats_folder = std::make_shared<std::string>();
  auto stats_json = std::make_shared<bool>(false);
  CLI::App* stats_command = sim->add_subcommand("camera-stats", "Noise and vignetting of a folder of YCbCr PNG frames");
  stats_command->add_option("--images", *stats_folder, "Folder of PNGs whose channels hold Y, Cb, Cr")->required();
  stats_command->add_flag("--json", *stats_json, "Print JSON");
  stats_command->callback([stats_folder, stats_json] { run_camera_stats(*stats_folder, *stats_json); });
}

}  // namespace autocolor::cli
