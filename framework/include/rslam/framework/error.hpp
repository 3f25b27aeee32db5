// Errors the runtime reports to users. Each carries a complete, single-paragraph message that
// names where (file:line:column, node, key), what was expected and what exists.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace rslam {

// Where a configuration value came from.
struct SourceLocation {
  std::string file;  // a path, or "--set <path>" for command-line overrides
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;

  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

// One or more configuration problems, all found before anything runs.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<std::string> problems)
      : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
  explicit ConfigError(const std::string& problem) : ConfigError(std::vector<std::string>{problem}) {}
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<std::string>& p) {
    std::string s;
    for (const auto& x : p) s += (s.empty() ? "" : "\n") + x;
    return s;
  }
  std::vector<std::string> problems_;
};

// A plugin could not be found or loaded.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A plugin failed while the pipeline ran; the message names the node and plugin.
class RunError : public std::runtime_error {
 public:
  RunError(const std::string& message, std::string node) : std::runtime_error(message), node_(std::move(node)) {}
  const std::string& node() const { return node_; }

 private:
  std::string node_;
};

}  // namespace rslam
