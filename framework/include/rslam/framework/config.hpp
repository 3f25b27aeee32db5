// The configuration tree: YAML read into a small tree that remembers, for every value, the file,
// line and column it came from, so that every validation error can point at it. Also resolves
// `include:` fragments, `${VAR}` references and `--set path=value` overrides, and writes the
// resolved configuration back as YAML (saved beside every run).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "rslam/framework/error.hpp"

namespace rslam {

struct ConfigNode {
  enum class Type { Null, Scalar, Sequence, Map };
  Type type = Type::Null;
  std::string scalar;  // Scalar only
  bool quoted = false;  // the scalar was written in quotes: always a string
  std::vector<ConfigNode> items;                           // Sequence
  std::vector<std::pair<std::string, ConfigNode>> entries;  // Map, in file order
  SourceLocation loc;

  bool isMap() const { return type == Type::Map; }
  bool isSequence() const { return type == Type::Sequence; }
  bool isScalar() const { return type == Type::Scalar; }
  bool isNull() const { return type == Type::Null; }
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  // Inserts (or replaces) a map entry; the node becomes a map if it was null.
  ConfigNode& set(const std::string& key, ConfigNode value);
  std::vector<std::string> keys() const;
  const char* typeName() const;
};

// Parses YAML text; `origin` names it in errors. Throws ConfigError with line and column.
ConfigNode parseYaml(const std::string& text, const std::string& origin);

// Loads a pipeline file: parses it, expands ${VAR}, resolves `include:` (paths relative to the
// including file; later files and the including file override earlier ones; `nodes` lists merge
// by node name). Throws ConfigError.
ConfigNode loadConfigFile(const std::string& path);

// Applies one `path=value` override. Path segments are map keys; inside `nodes` a segment names a
// node (nodes.odom.params.keyframe_distance_m=2). The value is YAML (scalar, [list] or {map}).
void applyOverride(ConfigNode& root, const std::string& assignment);

// Merges `overlay` into `base` (maps deep, `nodes` by name, everything else replaced).
void mergeInto(ConfigNode& base, const ConfigNode& overlay, bool is_nodes_list = false);

std::string toYaml(const ConfigNode& node);

}  // namespace rslam
