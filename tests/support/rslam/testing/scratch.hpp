// A fresh, empty folder per test (removed and re-created on each call): <TempDir>/<prefix>_<suite>_<test>.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace rslam::testing {

inline std::filesystem::path scratchDir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   (prefix + "_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rslam::testing
