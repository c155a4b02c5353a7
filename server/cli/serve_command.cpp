#include "server/cli/serve_command.hpp"

#include "server/cli/number_arguments.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <pthread.h>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "db/store.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/training/training_phase.hpp"
#include "robot/sources/folder_source.hpp"
#include "robot/sources/video_source.hpp"
#include "server/daemon/baseline.hpp"
#include "server/daemon/daemon.hpp"
#include "server/daemon/learning_planner.hpp"
#include "server/daemon/resource_paths.hpp"
#include "server/daemon/simulated_source.hpp"
#include "server/daemon/store_persistence.hpp"

namespace autocolor::cli {
namespace {

namespace fs = std::filesystem;

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ServeArguments {
  std::string source = "sim";
  std::string scenario;
  std::string camera;
  std::string folder;
  std::string pose;  // a fixed camera's X,Y,THETA
  std::string db = "autocolor-data/autocolor.sqlite";
  std::string listen = "127.0.0.1";
  std::uint16_t http_port = 8080;
  std::uint16_t ws_port = 8765;
  double speed = 1.0;
  std::string token;
  std::string web_root;
  std::uint64_t seed = 1;
  bool baseline = false;
  bool uncorrected_camera = false;
  std::string adapt = "both";
  std::string planner_models;  // PREFIX of `plan train --out`; else the store's
  std::size_t train_planner_moves = 2000;  // simulated source, no models in the store: train them first (0: never)
};

// Algorithm 2 lines 1-5 on the simulated field (robot/training), as `plan train` runs it: the MEM on every move.
daemon::PlannerModels train_planner_models(const scenario::Scenario& scenario, std::size_t moves, std::uint64_t seed) {
  const planning::PoseGrid grid =
      planning::PoseGrid::over_play_area(scenario.field.play_length_mm, scenario.field.play_width_mm);
  planner_training::TrainingPhaseOptions options;
  options.moves = moves;
  std::mt19937_64 rng(seed);
  planner_training::TrainingPhaseResult phase = planner_training::run_training_phase(scenario, grid, options, rng);
  return {planning::MotionErrorModel::train(phase.moves), std::move(phase.counts),
          "training on the simulated field (" + std::to_string(moves) + " moves, seed " + std::to_string(seed) + ")"};
}

// SIGINT and SIGTERM are blocked in every thread and taken by sigwait in the main one, so no handler runs
// inside a thread holding a lock.
sigset_t block_stop_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

// The robot the daemon runs on, and what the loop knows of where it stands.
struct Source {
  std::unique_ptr<agent::Robot> robot;
  daemon::SimulationAccess* simulation = nullptr;
  std::optional<world::Pose2D> start_pose;
  std::string description;  // for the start-up lines and the run record
};

Source open_source(const ServeArguments& arguments, const scenario::Scenario& scenario, const fs::path& scenario_path) {
  Source source;
  if (arguments.source == "sim") {
    if (!arguments.pose.empty()) throw UsageError("--pose is for a fixed camera (--source camera|folder)");
    auto simulated = std::make_unique<daemon::SimulatedSource>(scenario, arguments.seed);
    source.simulation = simulated.get();
    source.robot = std::move(simulated);
    source.start_pose = scenario.start_poses.front();  // where SimulatedSource starts
    source.description = "simulated ERS-7 on " + scenario_path.string();
    return source;
  }
  if (!arguments.pose.empty()) {
    try {
      source.start_pose = parse_pose_argument(arguments.pose, "--pose");
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  }
  try {
    if (arguments.source == "camera") {
      if (arguments.camera.empty()) throw UsageError("--source camera needs --camera DEVICE|URL");
      source.robot = std::make_unique<sources::VideoSource>(arguments.camera, source.start_pose);
      source.description = "camera " + arguments.camera;
    } else {
      if (arguments.folder.empty()) throw UsageError("--source folder needs --folder DIR");
      source.robot = std::make_unique<sources::FolderSource>(arguments.folder, source.start_pose);
      source.description = "recorded folder " + arguments.folder;
    }
  } catch (const sources::SourceError& error) {
    throw UsageError("--" + arguments.source + ": " + error.what());
  }
  source.description += " on the field of " + scenario_path.string() +
                        (source.start_pose ? " (fixed pose " + arguments.pose + ")" : " (pose unknown)");
  return source;
}

void run_serve(const ServeArguments& arguments) {
  if (arguments.source == "sim" && (!arguments.camera.empty() || !arguments.folder.empty())) {
    throw UsageError("--camera and --folder need --source camera or --source folder");
  }
  const fs::path scenario_path = arguments.scenario.empty()
                                     ? daemon::find_in_tree("robot/scenarios/default.json").value_or("robot/scenarios/default.json")
                                     : fs::path(arguments.scenario);
  if (!fs::exists(scenario_path)) throw UsageError("--scenario: " + scenario_path.string() + " does not exist");
  const fs::path web_root =
      arguments.web_root.empty() ? daemon::find_in_tree("web/public/index.html").value_or("web/public/index.html").parent_path().parent_path()
                                 : fs::path(arguments.web_root);
  if (!fs::exists(web_root / "public" / "index.html")) {
    throw UsageError("--web-root: " + web_root.string() + " has no public/index.html (the dashboard)");
  }

  daemon::DaemonOptions options;
  options.listen_address = arguments.listen;
  options.http_port = arguments.http_port;
  options.ws_port = arguments.ws_port;
  options.token = arguments.token;
  options.web_root = web_root;
  options.loop.speed = arguments.speed;
  options.seed = arguments.seed;
  options.baseline = arguments.baseline;
  options.loop.calibrate_camera = !arguments.uncorrected_camera;
  options.loop.adapter.mode = *agent::adapt_mode_from_name(arguments.adapt);  // CLI11 checked the name
  if (const std::string error = daemon::validation_error(options); !error.empty()) throw UsageError(error);
  if (arguments.baseline && arguments.source != "sim") throw UsageError("--baseline needs --source sim");

  const scenario::Scenario scenario = scenario::load_scenario(scenario_path);
  Source source = open_source(arguments, scenario, scenario_path);
  const fs::path db_path = fs::absolute(arguments.db);
  if (db_path.has_parent_path()) fs::create_directories(db_path.parent_path());
  db::Store store(db_path);
  daemon::StorePersistence persistence(store);
  daemon::StoreEventWriter event_writer(store);
  const auto run = store.begin_run(
      {"serve", source.simulation ? scenario_path.string() : source.description, arguments.seed,
       std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count()});

  // The global planner's models: from files when given, else from the store (`plan train --db`).
  std::optional<daemon::PlannerModels> planner_models;
  try {
    planner_models = arguments.planner_models.empty() ? daemon::load_planner_models(store, scenario.name)
                                                      : daemon::load_planner_model_files(arguments.planner_models);
  } catch (const daemon::PlannerModelError& error) {
    throw UsageError(std::string(arguments.planner_models.empty() ? "--db: " : "--planner-models: ") + error.what());
  }
  if (!planner_models && source.simulation && arguments.train_planner_moves > 0) {
    std::cout << "autocolor serve: no planner models for scenario '" << scenario.name << "' in the store: training "
              << "them on the simulated field first (" << arguments.train_planner_moves
              << " moves; once per store, --train-planner 0 skips)\n"
              << std::flush;
    const auto started = std::chrono::steady_clock::now();
    planner_models = train_planner_models(scenario, arguments.train_planner_moves, arguments.seed);
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    daemon::store_planner_models(store, scenario.name, planner_models->motion_error, planner_models->feasibility,
                                 std::chrono::duration_cast<std::chrono::milliseconds>(now).count());
    planner_models->origin += ", stored";
    std::cout << "  trained in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
              << " s\n"
              << std::flush;
  }

  std::cout << "autocolor serve: " << source.description << " (seed " << arguments.seed << ", speed ×"
            << arguments.speed << ", adaptation " << arguments.adapt << ")\n"
            << "  database   " << db_path.string() << "\n"
            << "  learning   "
            << (arguments.baseline ? std::string(daemon::kBaselineOrigin) + " at the start, then autonomous"
                                   : std::string("autonomous"))
            << ", planned by "
            << (planner_models ? "the global planner (models from " + planner_models->origin + ")"
                               : "the structure-derived plan (no planner models for scenario '" + scenario.name +
                                     "' in the store: `autocolor plan train --scenario FILE --db DB` puts them there, "
                                     "as serve does on the simulated field without --train-planner 0)")
            << "\n"
            << std::flush;

  const sigset_t stop_signals = block_stop_signals();
  daemon::DaemonParts parts;
  parts.simulation = source.simulation;
  parts.robot = std::move(source.robot);
  parts.persistence = &persistence;
  parts.lens_persistence = &persistence;
  parts.field = scenario.field;
  parts.start_pose = source.start_pose;
  parts.on_event = [&event_writer](const daemon::Event& event) { event_writer.enqueue(event); };
  parts.planner_models = std::move(planner_models);
  daemon::Daemon server(options, std::move(parts));

  std::cout << "  color map  " << server.starting_map() << "\n"
            << "  dashboard  http://" << arguments.listen << ":" << server.http_port() << "/\n"
            << "  stream     ws://" << arguments.listen << ":" << server.ws_port() << " (foxglove.websocket.v1)\n"
            << (arguments.token.empty() ? "" : "  token      required for POST/DELETE and the stream\n")
            << "Ctrl-C stops.\n"
            << std::flush;

  int received = 0;
  sigwait(&stop_signals, &received);
  std::cout << "autocolor serve: " << (received == SIGINT ? "SIGINT" : "SIGTERM") << ", stopping\n" << std::flush;
  server.stop();
  store.finish_run(run,
                   std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count(),
                   {{"stopped_by", received == SIGINT ? "SIGINT" : "SIGTERM"}});
  std::cout << "autocolor serve: stopped\n" << std::flush;
}

}  // namespace

void add_serve_command(CLI::App& app) {
  auto arguments = std::make_shared<ServeArguments>();
  CLI::App* serve = app.add_subcommand("serve", "Run the robot daemon: REST API and dashboard, live Foxglove stream");
  serve->add_option("--source", arguments->source, "Frame source: sim, camera (--camera) or folder (--folder)")
      ->check(CLI::IsMember({"sim", "camera", "folder"}))
      ->capture_default_str();
  serve->add_option("--scenario", arguments->scenario,
                    "Scenario file: the simulated field, and the field structure for every source (default robot/scenarios/default.json)");
  serve->add_option("--camera", arguments->camera, "Camera device index, video file or stream URL for --source camera");
  serve->add_option("--folder", arguments->folder, "Folder of recorded PNG frames for --source folder");
  serve->add_option("--pose", arguments->pose,
                    "Fixed camera's body pose X,Y,THETA (mm, mm, degrees) on the field; without it the pose is unknown");
  serve->add_option("--db", arguments->db, "SQLite file of the store (created if missing)")->capture_default_str();
  serve->add_option("--listen", arguments->listen, "Address to listen on (not loopback: needs --token)")->capture_default_str();
  serve->add_option("--http-port", arguments->http_port, "Port of the REST API and dashboard (0: any free one)")->capture_default_str();
  serve->add_option("--ws-port", arguments->ws_port, "Port of the live stream (0: any free one)")->capture_default_str();
  serve->add_option("--speed", arguments->speed, "Simulated seconds per wall second")->capture_default_str();
  serve->add_option("--token", arguments->token, "Secret for mutating calls and the stream");
  serve->add_option("--web-root", arguments->web_root, "Folder holding the dashboard (public/ and node_modules/)");
  serve->add_option("--seed", arguments->seed, "Seed of the simulation and learning")->capture_default_str();
  serve->add_flag("--baseline", arguments->baseline,
                  "Simulated source: start from a map trained on simulator labels instead of learning the colors");
  serve->add_flag("--uncorrected-camera", arguments->uncorrected_camera,
                  "Use the camera's raw frames: no vignetting calibration at the start (always so with --baseline)");
  serve->add_option("--adapt", arguments->adapt, "Illumination adaptation (Algorithm 1): none, minor, major or both")
      ->check(CLI::IsMember({"none", "minor", "major", "both"}))
      ->capture_default_str();
  serve->add_option("--planner-models", arguments->planner_models,
                    "PREFIX of `autocolor plan train --out PREFIX` (default: the models in the store, if any)");
  serve->add_option("--train-planner", arguments->train_planner_moves,
                    "Simulated source without planner models in the store: run Algorithm 2's training phase of this "
                    "many moves first and store the MEM and FM (0: plan from the structure instead)")
      ->capture_default_str();
  serve->callback([arguments] {
    try {
      run_serve(*arguments);
    } catch (const UsageError& error) {
      std::cerr << "error: " << error.what() << "\n";
      std::exit(2);
    } catch (const std::exception& error) {
      std::cerr << "error: " << error.what() << "\n";
      std::exit(1);
    }
  });
}

}  // namespace autocolor::cli
