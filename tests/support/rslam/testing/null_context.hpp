// A Context for a plugin tested alone: a fixed seed, no run folder, paths as given, no nested
// plugins, logs and counters dropped.
#pragma once

#include <rslam/sdk.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

namespace rslam::testing {

class NullContext : public rslam::Context {
 public:
  explicit NullContext(std::string name = "test") : name_(std::move(name)) {}
  std::uint64_t seed() const override { return 1; }
  const std::string& nodeName() const override { return name_; }
  void log(rslam::LogLevel, const std::string&) override {}
  std::string resolvePath(const std::string& p) const override { return p; }
  std::string runDirectory() const override { return ""; }
  std::shared_ptr<rslam::Plugin> createPlugin(const std::string&, rslam::Role, const std::string&) override {
    return nullptr;
  }
  void count(const std::string&, double) override {}

 private:
  std::string name_;
};

}  // namespace rslam::testing
