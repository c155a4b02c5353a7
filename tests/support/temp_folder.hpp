#pragma once
// A fresh folder under the system temp directory for one test, removed afterwards.

#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace autocolor::testing {

class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device entropy;
    path_ = std::filesystem::temp_directory_path() /
            (std::string("autocolor-") + info->test_suite_name() + "-" + info->name() + "-" + std::to_string(entropy()));
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace autocolor::testing
