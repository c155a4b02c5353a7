#pragma once
// Builders for the store's tests: temporary database files and seeded illuminations.

#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "db/records.hpp"

namespace autocolor::db::testing {

// A fresh folder per test, removed afterwards.
class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("autocolor-db-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// `count` (r,g) pdfs of random sparse weights.
inline std::vector<illumination::RgPdf> random_pdfs(std::size_t count, std::mt19937_64& rng) {
  std::vector<illumination::RgPdf> pdfs;
  std::uniform_int_distribution<int> bin(0, illumination::kRgBinCount - 1);
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> weights(illumination::kRgBinCount, 0.0);
    for (int k = 0; k < 200; ++k) weights[static_cast<std::size_t>(bin(rng))] += 1.0;
    pdfs.push_back(illumination::RgPdf::from_weights(weights));
  }
  return pdfs;
}

// A small color map (5 bits per channel) over three colors: two Gaussians and one histogram.
inline color::ColorMap random_color_map(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> level(40, 220);
  std::vector<color::LabelledModel> models;
  for (color::Label label : {color::Label{0}, color::Label{3}}) {
    color::GaussianModel g;
    g.mean = {level(rng), level(rng), level(rng)};
    g.covariance = Eigen::Matrix3d::Identity() * (20 + level(rng) / 10);
    g.covariance(0, 1) = g.covariance(1, 0) = 1.5;
    g.sample_count = 1000;
    models.push_back({label, g});
  }
  color::HistogramModel h;
  h.bins_per_channel = 4;
  h.counts.assign(64, 0.0);
  std::uniform_int_distribution<int> bin(0, 63);
  for (int k = 0; k < 300; ++k) h.counts[static_cast<std::size_t>(bin(rng))] += 1;
  h.sample_count = 300;
  models.push_back({color::Label{4}, h});
  color::ColorMapOptions options;
  options.bits_per_channel = 5;
  return color::ColorMap::build({"green", "white", "orange", "pink", "yellow"}, models, options);
}

inline NewIllumination random_illumination(const std::string& name, std::uint64_t seed, std::size_t histograms = 4) {
  std::mt19937_64 rng(seed);
  return NewIllumination{name,
                         {12.5 + static_cast<double>(seed), 1700000000000 + static_cast<std::int64_t>(seed)},
                         {LearnedHow::Autonomous, std::nullopt},
                         illumination::IlluminationModel(random_pdfs(histograms, rng), 10),
                         random_color_map(rng)};
}

}  // namespace autocolor::db::testing
