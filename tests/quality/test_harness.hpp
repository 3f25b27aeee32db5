// Minimal harness for driving component plugins directly: parameters from a schema's defaults
// (with overrides), and a Context that resolves paths against a folder and records logs.
#pragma once
#include <rslam/params.hpp>
#include <rslam/roles.hpp>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rslam::testing {

inline Params paramsFrom(const ParamSchema& schema, const std::map<std::string, ParamValue>& overrides = {}) {
  Params p;
  for (const auto& spec : schema.specs()) p.set(spec.key, spec.default_value);
  for (const auto& [key, value] : overrides) {
    if (!schema.find(key)) throw std::invalid_argument("test: '" + key + "' is not in the schema");
    p.set(key, value);
  }
  return p;
}

class HarnessContext : public Context {
 public:
  explicit HarnessContext(std::string base_dir = ".") : base_dir_(std::move(base_dir)) {}
  std::uint64_t seed() const override { return 1; }
  const std::string& nodeName() const override { return name_; }
  void log(LogLevel level, const std::string& message) override { logs.emplace_back(level, message); }
  std::string resolvePath(const std::string& path) const override {
    const std::filesystem::path p(path);
    return p.is_absolute() ? path : (std::filesystem::path(base_dir_) / p).string();
  }
  std::string runDirectory() const override { return ""; }
  std::shared_ptr<Plugin> createPlugin(const std::string& name, Role, const std::string&) override {
    throw std::runtime_error("HarnessContext cannot create plugin " + name);
  }
  void count(const std::string& counter, double increment) override { counters[counter] += increment; }

  std::vector<std::pair<LogLevel, std::string>> logs;
  std::map<std::string, double> counters;

 private:
  std::string base_dir_;
  std::string name_ = "test";
};

}  // namespace rslam::testing
