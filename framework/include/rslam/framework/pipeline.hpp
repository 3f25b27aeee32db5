// A pipeline: the YAML graph turned into validated nodes and typed edges. Everything a run needs
// is checked here, before any plugin is configured: the file's structure, every plugin name,
// every parameter against its plugin's schema, every edge's data kind, and that the graph has no
// cycle. All problems are collected and reported together.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rslam/framework/config.hpp"
#include "rslam/framework/registry.hpp"
#include "rslam/message.hpp"
#include "rslam/params.hpp"

namespace rslam {

struct PipelineNode {
  std::string name;
  std::string plugin;
  const PluginDescriptor* descriptor = nullptr;
  Params params;
  SourceLocation loc;
  std::shared_ptr<Plugin> instance;  // created (not configured) during validation
  Node* node = nullptr;              // instance as a graph node
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
};

struct PipelineEdge {
  std::size_t producer = 0;  // index into PipelineSpec::nodes
  std::size_t output = 0;    // index into the producer's outputs
  std::size_t consumer = 0;
  std::size_t input = 0;
  // Declared under 'feedback': delivered like any edge, but left out of the node order (it may
  // close a cycle: a node downstream feeding its estimate back).
  bool feedback = false;
};

// A plugin a pipeline uses (as a node or a component), recorded with the run: which library ran.
struct UsedPlugin {
  std::string name;
  std::string version;
  std::string sdk_version;
  std::string library_path;
  std::string library_fnv1a64;        // content hash of the library file (16 hex digits; empty if unreadable)
  std::vector<std::string> shadowed;  // same-name libraries later in the search path, not used
};

struct PipelineSpec {
  std::string name;
  std::string config_path;
  std::string config_dir;
  std::uint64_t seed = 0;
  ConfigNode resolved;              // after includes and overrides
  std::vector<PipelineNode> nodes;  // in topological order (producers before consumers)
  std::vector<PipelineEdge> edges;
  std::vector<UsedPlugin> plugins;    // every plugin used, sorted by name
  std::vector<std::string> warnings;  // e.g. a used plugin shadows another library of that name
};

// Keys of a pipeline file and their meaning (printed by the config reference).
struct TopLevelKey {
  const char* key;
  const char* description;
};
const std::vector<TopLevelKey>& pipelineKeys();

// Folders of the config's `plugin_paths`, resolved against the config file's folder.
std::vector<std::string> configPluginPaths(const ConfigNode& root, const std::string& config_path);

// Validates `root` (from loadConfigFile + overrides). Throws ConfigError listing every problem.
PipelineSpec buildPipeline(const ConfigNode& root, const std::string& config_path, PluginRegistry& registry);

// Converts a `params:` map against a schema; unknown keys, wrong types and out-of-range values
// are appended to `problems` (prefixed with `where`). Missing keys take their defaults.
// Component parameters are checked against the named plugin (role and its own schema) through
// `registry`.
Params validateParams(const ConfigNode* params, const ParamSchema& schema, const std::string& where,
                      std::vector<std::string>& problems, PluginRegistry& registry);

}  // namespace rslam
