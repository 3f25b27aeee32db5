// The configuration tree: YAML read into a small tree that remembers, for every value, the file,
// line and column it came from, so that every validation error can point at it. Also resolves
// `include:` fragments, `${VAR}` references and `--set path=value` overrides, and writes the
// resolved configuration back as YAML (saved beside every run).
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "rslam/framework/error.hpp"

namespace rslam {

struct ConfigNode {
  enum class Type { Null, Scalar, Sequence, Map };
  Type type = Type::Null;
  std::string scalar;                                       // Scalar only
  bool quoted = false;                                      // the scalar was written in quotes: always a string
  std::vector<ConfigNode> items;                            // Sequence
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

// Limits on what a configuration may cost to load (issue #13): a pipeline file is a few KiB, so
// these are far beyond any real one and only stop hostile or accidental input (a 561-byte YAML
// "billion laughs" of nested aliases expands to 10^9 nodes; `rslam validate /dev/zero` would
// read forever). Both apply to one loadConfigFile call as a whole, every include counted each
// time it is read, so repeated includes cannot multiply them either.
// Bytes read from the pipeline file and its includes together.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{16} << 20;  // 16 MiB
// Nodes (scalars, lists, maps) built from the YAML, an alias counted each time it is expanded.
inline constexpr std::size_t kMaxConfigNodes = 1000000;
// Nesting depth of lists and maps.
inline constexpr int kMaxConfigDepth = 500;

// Parses YAML text; `origin` names it in errors. Throws ConfigError with line and column, and
// for YAML beyond kMaxConfigNodes or kMaxConfigDepth.
ConfigNode parseYaml(const std::string& text, const std::string& origin);

// Loads a pipeline file: parses it, expands ${VAR}, resolves `include:` (paths relative to the
// including file; later files and the including file override earlier ones; `nodes` lists merge
// by node name). The file may be a pipe (`/dev/stdin`, a FIFO): it is read once, up to the byte
// limit. Throws ConfigError naming the file for a directory, a missing or unreadable file, or
// input beyond the limits above.
ConfigNode loadConfigFile(const std::string& path);

// Applies one `path=value` override. Path segments are map keys; inside `nodes` a segment names a
// node (nodes.odom.params.keyframe_distance_m=2). The value is YAML (scalar, [list] or {map}).
void applyOverride(ConfigNode& root, const std::string& assignment);

// Merges `overlay` into `base` (maps deep, `nodes` by name, everything else replaced).
void mergeInto(ConfigNode& base, const ConfigNode& overlay, bool is_nodes_list = false);

std::string toYaml(const ConfigNode& node);

}  // namespace rslam
