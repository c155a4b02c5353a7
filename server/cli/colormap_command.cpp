#include "server/cli/colormap_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/color/display_palette.hpp"
#include "core/color/evaluation.hpp"
#include "core/color/training.hpp"
#include "io/color_map_file.hpp"
#include "io/file_bytes.hpp"
#include "io/image_files.hpp"
#include "io/labelled_folder.hpp"

namespace autocolor::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct TrainArguments {
  fs::path images, out;
  std::uint64_t seed = 1;
  color::TrainingOptions training;
};

void run_train(const TrainArguments& args) {
  const io::LabelledFolder folder = io::read_labelled_folder(args.images);
  std::mt19937_64 rng(args.seed);
  const color::TrainingResult result = color::train_color_map(folder.frames, folder.label_names, args.training, rng);
  io::write_color_map_file(args.out, result.map);
  for (std::size_t l = 0; l < folder.label_names.size(); ++l) {
    const color::LabelTrainingReport& report = result.labels[l];
    std::cout << folder.label_names[l] << ": ";
    if (!report.choice) {
      std::cout << "no model (" << report.labelled_pixels << " labelled pixels)\n";
      continue;
    }
    const bool gaussian = std::holds_alternative<color::GaussianModel>(report.choice->model);
    std::cout << (gaussian ? "gaussian" : "histogram") << " from " << report.samples << " of "
              << report.labelled_pixels << " pixels (histogram better in " << report.choice->histogram_wins << "/"
              << report.choice->resamples << " bootstrap resamples)\n";
  }
  std::cout << "wrote " << args.out.string() << "\n";
}

struct EvalArguments {
  fs::path map, images;
  bool json_output = false;
};

json number_or_null(double value) { return std::isnan(value) ? json(nullptr) : json(value); }

void run_eval(const EvalArguments& args) {
  const color::ColorMap map = io::read_color_map_file(args.map);
  const io::LabelledFolder folder = io::read_labelled_folder(args.images);
  const color::SegmentationScore score = color::evaluate_segmentation(map, folder.frames, folder.label_names);
  json per_label = json::object();
  for (const color::LabelScore& label : score.per_label)
    per_label[label.name] = {{"precision", number_or_null(label.precision())},
                             {"recall", number_or_null(label.recall())},
                             {"support", label.support}};
  if (args.json_output) {
    std::cout << json{{"accuracy", number_or_null(score.accuracy())}, {"pixels", score.pixels}, {"per_label", per_label}}
                     .dump(2)
              << "\n";
    return;
  }
  std::printf("accuracy %.4f over %zu labelled pixels\n", score.accuracy(), score.pixels);
  for (const color::LabelScore& label : score.per_label)
    std::printf("  %-12s precision %.4f  recall %.4f  support %zu\n", label.name.c_str(), label.precision(),
                label.recall(), label.support);
}

struct SegmentArguments {
  fs::path map, image, out;
  std::string colorspace = "YCbCr";
};

void run_segment(const SegmentArguments& args) {
  const color::ColorMap map = io::read_color_map_file(args.map);
  const color::YccImage frame = io::read_ycc_image(args.image, io::parse_colorspace(args.colorspace));
  const cv::Mat3b picture = color::render_labels(map.apply(frame), map.label_names());
  io::write_file_atomically(args.out, io::encode_png(picture));
}

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace

void add_colormap_command(CLI::App& app) {
  CLI::App* colormap = app.add_subcommand("colormap", "Train a color map from labelled images, evaluate or apply one");
  colormap->require_subcommand(1);

  auto train = std::make_shared<TrainArguments>();
  train->training.map.threads = default_threads();
  CLI::App* train_cmd = colormap->add_subcommand("train", "Fit each label's model (bootstrap choice) and write a map");
  train_cmd->add_option("--images", train->images, "Labelled folder: images/, labels/, labels.json")->required();
  train_cmd->add_option("--out", train->out, "Color map file to write")->required();
  train_cmd->add_option("--seed", train->seed, "Seed of the subsampling and the bootstrap")->capture_default_str();
  train_cmd->add_option("--samples-per-label", train->training.samples_per_label, "Pixels each model is fitted on")
      ->check(CLI::Range(std::size_t{2}, std::size_t{10'000'000}))
      ->capture_default_str();
  train_cmd->add_option("--bits", train->training.map.bits_per_channel, "Table bits per channel")
      ->check(CLI::Range(color::kMinBitsPerChannel, color::kMaxBitsPerChannel))
      ->capture_default_str();
  train_cmd->add_option("--likely-mass", train->training.map.likely_mass,
                        "A cell outside every model's region of this mass is unknown")
      ->check(CLI::Range(1e-6, 1 - 1e-9))
      ->capture_default_str();
  train_cmd->add_option("--histogram-bins", train->training.model_choice.histogram_bins, "Histogram bins per channel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  train_cmd->add_option("--resamples", train->training.model_choice.resamples, "Bootstrap resamples")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  train_cmd->add_option("--threads", train->training.map.threads, "Threads building the table")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  train_cmd->callback([train] { run_train(*train); });

  auto eval = std::make_shared<EvalArguments>();
  CLI::App* eval_cmd = colormap->add_subcommand("eval", "Score a map against a labelled folder");
  eval_cmd->add_option("--map", eval->map, "Color map file")->required();
  eval_cmd->add_option("--images", eval->images, "Labelled folder: images/, labels/, labels.json")->required();
  eval_cmd->add_flag("--json", eval->json_output, "Print {accuracy, pixels, per_label} as JSON");
  eval_cmd->callback([eval] { run_eval(*eval); });

  auto segment = std::make_shared<SegmentArguments>();
  CLI::App* segment_cmd = colormap->add_subcommand("segment", "Label an image and draw it in the labels' colors");
  segment_cmd->add_option("--map", segment->map, "Color map file")->required();
  segment_cmd->add_option("--image", segment->image, "Input image")->required();
  segment_cmd->add_option("--out", segment->out, "PNG to write (unknown is black)")->required();
  segment_cmd->add_option("--colorspace", segment->colorspace, "What the input's channels hold: YCbCr or RGB")
      ->check(CLI::IsMember({"YCbCr", "RGB"}))
      ->capture_default_str();
  segment_cmd->callback([segment] { run_segment(*segment); });
}

}  // namespace autocolor::cli
