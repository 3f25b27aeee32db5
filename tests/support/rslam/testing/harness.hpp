// Test harness for driving a plugin class directly (without the runtime): a Context that records
// logs and counters, an Emitter that records messages per port, and a plugin's default params.
// The algorithm under test is the real one; only the runtime's services are stood in for.
#pragma once
#include <rslam/sdk.hpp>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rslam::testing {

class TestContext : public Context {
 public:
  explicit TestContext(std::string name = "node") : name_(std::move(name)) {}
  std::uint64_t seed() const override { return 7; }
  const std::string& nodeName() const override { return name_; }
  void log(LogLevel, const std::string& message) override { logs.push_back(message); }
  std::string resolvePath(const std::string& path) const override { return path; }
  std::string runDirectory() const override { return ""; }
  std::shared_ptr<Plugin> createPlugin(const std::string&, Role, const std::string&) override {
    throw std::runtime_error("TestContext: no component plugins");
  }
  void count(const std::string& counter, double increment) override { counters[counter] += increment; }
  double counter(const std::string& c) const {
    auto it = counters.find(c);
    return it == counters.end() ? 0.0 : it->second;
  }

  std::map<std::string, double> counters;
  std::vector<std::string> logs;

 private:
  std::string name_;
};

class RecordingEmitter : public Emitter {
 public:
  void emit(std::size_t port, Message msg) override { by_port[port].push_back(std::move(msg)); }
  std::map<std::size_t, std::vector<Message>> by_port;
};

// Every schema key at its default, then the overrides.
template <typename PluginClass>
Params defaultParams(const std::map<std::string, ParamValue>& overrides = {}) {
  Params p;
  const ParamSchema schema = PluginClass::schema();
  for (const auto& spec : schema.specs()) p.set(spec.key, spec.default_value);
  for (const auto& [k, v] : overrides) p.set(k, v);
  return p;
}

}  // namespace rslam::testing
