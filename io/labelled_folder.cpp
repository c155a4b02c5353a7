#include "io/labelled_folder.hpp"

#include <algorithm>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace autocolor::io {
namespace {

struct Manifest {
  Colorspace colorspace;
  int unlabelled;
  std::vector<std::string> label_names;
};

Manifest read_manifest(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  const nlohmann::json json = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (json.is_discarded()) throw InputError(path, "not valid JSON");
  if (!json.is_object()) throw InputError(path, "expected a JSON object");
  const auto field = [&](const char* name) -> const nlohmann::json& {
    if (!json.contains(name)) throw InputError(path, std::string("missing field \"") + name + "\"");
    return json.at(name);
  };
  Manifest manifest{};
  const nlohmann::json& colorspace = field("colorspace");
  if (!colorspace.is_string()) throw InputError(path, "\"colorspace\" must be a string");
  try {
    manifest.colorspace = parse_colorspace(colorspace.get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  const nlohmann::json& unlabelled = field("unlabelled");
  if (!unlabelled.is_number_integer() || unlabelled.get<int>() < 0 || unlabelled.get<int>() > 255)
    throw InputError(path, "\"unlabelled\" must be an integer in 0..255");
  manifest.unlabelled = unlabelled.get<int>();
  const nlohmann::json& labels = field("labels");
  if (!labels.is_array()) throw InputError(path, "\"labels\" must be an array of names");
  for (const nlohmann::json& name : labels) {
    if (!name.is_string() || name.get<std::string>().empty())
      throw InputError(path, "\"labels\" must hold non-empty strings");
    if (std::find(manifest.label_names.begin(), manifest.label_names.end(), name.get<std::string>()) !=
        manifest.label_names.end())
      throw InputError(path, "label \"" + name.get<std::string>() + "\" listed twice");
    manifest.label_names.push_back(name.get<std::string>());
  }
  if (manifest.label_names.size() > color::kMaxLabelCount)
    throw InputError(path, "at most 255 labels, got " + std::to_string(manifest.label_names.size()));
  if (manifest.unlabelled < static_cast<int>(manifest.label_names.size()))
    throw InputError(path, "\"unlabelled\" value " + std::to_string(manifest.unlabelled) +
                               " is also the index of label \"" + manifest.label_names[manifest.unlabelled] + "\"");
  return manifest;
}

// Maps the declared unlabelled value to kUnknownLabel and rejects indices beyond the label list.
void normalise_labels(color::LabelImage& labels, const Manifest& manifest, const std::filesystem::path& path) {
  const std::size_t count = manifest.label_names.size();
  for (int row = 0; row < labels.rows; ++row) {
    color::Label* p = labels.ptr<color::Label>(row);
    for (int col = 0; col < labels.cols; ++col) {
      if (p[col] == manifest.unlabelled) {
        p[col] = color::kUnknownLabel;
      } else if (p[col] >= count) {
        throw InputError(path, "pixel (" + std::to_string(col) + ", " + std::to_string(row) + ") has label index " +
                                   std::to_string(p[col]) + ", beyond the " + std::to_string(count) +
                                   " labels of labels.json");
      }
    }
  }
}

}  // namespace

LabelledFolder read_labelled_folder(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) throw InputError(folder, "no such folder");
  const Manifest manifest = read_manifest(folder / "labels.json");
  const std::filesystem::path images = folder / "images", labels = folder / "labels";
  if (!std::filesystem::is_directory(images)) throw InputError(images, "no such folder");

  LabelledFolder result;
  result.colorspace = manifest.colorspace;
  result.label_names = manifest.label_names;
  for (const auto& entry : std::filesystem::directory_iterator(images))
    if (entry.is_regular_file() && entry.path().extension() == ".png")
      result.image_names.push_back(entry.path().stem().string());
  std::sort(result.image_names.begin(), result.image_names.end());
  if (result.image_names.empty()) throw InputError(images, "no .png images");

  for (const std::string& name : result.image_names) {
    const std::filesystem::path image_path = images / (name + ".png"), label_path = labels / (name + ".png");
    if (!std::filesystem::is_regular_file(label_path)) throw InputError(image_path, "has no label image " + label_path.string());
    color::LabelledFrame frame{read_ycc_image(image_path, manifest.colorspace), read_label_image(label_path)};
    if (frame.image.size() != frame.labels.size())
      throw InputError(label_path, "is " + std::to_string(frame.labels.cols) + "x" + std::to_string(frame.labels.rows) +
                                       ", its image " + std::to_string(frame.image.cols) + "x" +
                                       std::to_string(frame.image.rows));
    normalise_labels(frame.labels, manifest, label_path);
    result.frames.push_back(std::move(frame));
  }
  return result;
}

void write_labelled_folder(const std::filesystem::path& folder, const LabelledFolder& contents) {
  std::filesystem::create_directories(folder / "images");
  std::filesystem::create_directories(folder / "labels");
  const nlohmann::json manifest = {{"colorspace", colorspace_name(contents.colorspace)},
                                   {"unlabelled", color::kUnknownLabel},
                                   {"labels", contents.label_names}};
  const std::string text = manifest.dump(2) + "\n";
  write_file_atomically(folder / "labels.json",
                        {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
  for (std::size_t i = 0; i < contents.frames.size(); ++i) {
    const std::string file = contents.image_names.at(i) + ".png";
    write_file_atomically(folder / "images" / file, encode_ycc_png(contents.frames[i].image, contents.colorspace));
    write_file_atomically(folder / "labels" / file, encode_png(contents.frames[i].labels));
  }
}

}  // namespace autocolor::io
