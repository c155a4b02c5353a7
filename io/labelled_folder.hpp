#pragma once
// Hand-labelled image folders (DESIGN §3): images/NAME.png (3 channels), labels/NAME.png (8-bit class index,
// the declared "unlabelled" value for unlabelled pixels) and labels.json =
// {"colorspace": "YCbCr" | "RGB", "unlabelled": 255, "labels": [names...]}.

#include <filesystem>
#include <string>
#include <vector>

#include "core/color/training.hpp"
#include "io/image_files.hpp"

namespace autocolor::io {

struct LabelledFolder {
  Colorspace colorspace = Colorspace::YCbCr;
  std::vector<std::string> label_names;
  std::vector<std::string> image_names;      // NAME of images/NAME.png, sorted
  std::vector<color::LabelledFrame> frames;  // YCbCr; unlabelled pixels as color::kUnknownLabel
};

// Reads and checks the whole folder; throws InputError naming the file at fault (a missing folder, an image
// without its label, mismatched sizes, invalid labels.json or missing fields, an unknown colorspace, a label
// index beyond the list).
LabelledFolder read_labelled_folder(const std::filesystem::path& folder);

// Writes a folder that read_labelled_folder reads back (unlabelled = 255); for tools and tests.
void write_labelled_folder(const std::filesystem::path& folder, const LabelledFolder& contents);

}  // namespace autocolor::io
