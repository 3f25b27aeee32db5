#include "rslam/framework/config.hpp"

#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "rslam/framework/text.hpp"

namespace fs = boost::filesystem;

namespace rslam {

const ConfigNode* ConfigNode::find(const std::string& key) const {
  if (type != Type::Map) return nullptr;
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}
ConfigNode* ConfigNode::find(const std::string& key) {
  return const_cast<ConfigNode*>(static_cast<const ConfigNode*>(this)->find(key));
}
ConfigNode& ConfigNode::set(const std::string& key, ConfigNode value) {
  if (type == Type::Null) type = Type::Map;
  for (auto& [k, v] : entries)
    if (k == key) return v = std::move(value);
  entries.emplace_back(key, std::move(value));
  return entries.back().second;
}
std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries) k.push_back(e.first);
  return k;
}
const char* ConfigNode::typeName() const {
  switch (type) {
    case Type::Null:
      return "nothing";
    case Type::Scalar:
      return "a scalar";
    case Type::Sequence:
      return "a list";
    case Type::Map:
      return "a map";
  }
  return "?";
}

namespace {

// What one loadConfigFile (or parseYaml) call may still spend; see kMaxConfig* in config.hpp.
struct LoadBudget {
  std::size_t nodes = 0;  // built so far
  std::size_t bytes = 0;  // read so far
};

std::string sizeText(std::size_t bytes) {
  return bytes % (std::size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

// yaml-cpp keeps an alias as a reference to its anchor's node, so the parse itself stays small;
// the copy into ConfigNode is where nested aliases multiply, hence the count here.
ConfigNode convert(const YAML::Node& y, const std::string& origin, LoadBudget& budget, int depth) {
  if (++budget.nodes > kMaxConfigNodes)
    throw ConfigError(origin + ": the YAML expands to more than " + std::to_string(kMaxConfigNodes) +
                      " values (an alias counts each time it is used; nested anchors and aliases multiply); "
                      "rslam refuses configurations beyond this limit (kMaxConfigNodes). Write the values out "
                      "instead of nesting aliases.");
  if (depth > kMaxConfigDepth) {
    const auto m = y.Mark();
    throw ConfigError(origin + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                      ": lists and maps nested more than " + std::to_string(kMaxConfigDepth) +
                      " deep (kMaxConfigDepth); a pipeline file needs a handful of levels");
  }
  ConfigNode n;
  const auto mark = y.Mark();
  n.loc = {origin, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
  switch (y.Type()) {
    case YAML::NodeType::Scalar:
      n.type = ConfigNode::Type::Scalar;
      n.scalar = y.Scalar();
      n.quoted = y.Tag() == "!";  // yaml-cpp tags quoted (non-plain) scalars with "!"
      break;
    case YAML::NodeType::Sequence:
      n.type = ConfigNode::Type::Sequence;
      for (const auto& item : y) n.items.push_back(convert(item, origin, budget, depth + 1));
      break;
    case YAML::NodeType::Map: {
      n.type = ConfigNode::Type::Map;
      std::set<std::string> seen;
      for (const auto& kv : y) {
        const std::string key = kv.first.Scalar();
        if (!seen.insert(key).second) {
          const auto m = kv.first.Mark();
          throw ConfigError(origin + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": key '" +
                            key + "' appears twice in the same map");
        }
        n.entries.emplace_back(key, convert(kv.second, origin, budget, depth + 1));
      }
      break;
    }
    default:
      n.type = ConfigNode::Type::Null;
  }
  return n;
}

// ${VAR} → its value; an unset variable is an error (a silent empty string would hide a typo).
void expandEnvironment(ConfigNode& n) {
  if (n.type == ConfigNode::Type::Scalar) {
    // A linear scan for ${NAME} (NAME: a letter or '_', then letters, digits, '_'), no std::regex
    // on user input (issue #13).
    std::string out;
    std::string rest = n.scalar;
    bool changed = false;
    for (std::size_t start = rest.find("${"); start != std::string::npos; start = rest.find("${")) {
      const std::size_t close = rest.find('}', start + 2);
      if (close == std::string::npos) break;
      const std::string name = rest.substr(start + 2, close - start - 2);
      const bool valid = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                         std::all_of(name.begin(), name.end(),
                                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
      if (!valid) {  // not a variable reference: keep the text and look further on
        out += rest.substr(0, start + 2);
        rest = rest.substr(start + 2);
        continue;
      }
      const char* value = std::getenv(name.c_str());
      if (!value)
        throw ConfigError(n.loc.str() + ": environment variable '" + name + "' is not set (written as ${" + name +
                          "}); set it or write the value directly");
      out += rest.substr(0, start) + value;
      rest = rest.substr(close + 1);
      changed = true;
    }
    if (changed) n.scalar = out + rest;
  }
  for (auto& i : n.items) expandEnvironment(i);
  for (auto& e : n.entries) expandEnvironment(e.second);
}

std::string nodeName(const ConfigNode& node) {
  const ConfigNode* name = node.find("name");
  return name && name->isScalar() ? name->scalar : "";
}

ConfigNode parseYamlWithBudget(const std::string& text, const std::string& origin, LoadBudget& budget) {
  try {
    return convert(YAML::Load(text), origin, budget, 0);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

// The file's text, read in pieces so that a device or pipe without end (/dev/zero, `yes |`)
// stops at the byte limit instead of filling memory.
std::string readCapped(const fs::path& path, const std::string& where, LoadBudget& budget) {
  std::ifstream in(path.string(), std::ios::binary);
  if (!in) {
    boost::system::error_code ec;
    throw ConfigError("cannot open config file '" + path.string() + "'" + where + ": " +
                      (fs::exists(path, ec) ? "permission denied" : "no such file"));
  }
  const std::size_t before = budget.bytes;
  std::string text;
  char chunk[65536];
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (budget.bytes + got > kMaxConfigBytes) {
      const std::string limit = sizeText(kMaxConfigBytes) +
                                " (the limit for a pipeline file and its includes together, kMaxConfigBytes; an "
                                "include counts each time it is read)";
      throw ConfigError("config file '" + path.string() + "'" + where +
                        (before == 0 ? " is larger than " + limit
                                     : " takes the configuration past " + limit + ": " + std::to_string(before) +
                                           " bytes were read before it") +
                        "; a pipeline file is YAML of a few KiB");
    }
    budget.bytes += got;
    text.append(chunk, got);
  }
  if (in.bad()) throw ConfigError("cannot read config file '" + path.string() + "'" + where);
  return text;
}

ConfigNode loadRecursive(const fs::path& path, std::vector<std::string>& stack, LoadBudget& budget) {
  const std::string where = stack.empty() ? "" : " (included from '" + stack.back() + "')";
  boost::system::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::directory_file)
    throw ConfigError("config file '" + path.string() + "'" + where +
                      " is a directory; give the pipeline YAML file inside it (e.g. '" +
                      (path / "pipeline.yaml").string() + "')");
  // A pipe (/dev/stdin, a FIFO) has no lasting name to canonicalise (/dev/stdin → /proc/self/fd/0
  // → "pipe:[…]"); it is read once, so its path as given serves for the include-cycle check.
  fs::path canonical = status.type() == fs::regular_file ? fs::weakly_canonical(path, ec) : fs::absolute(path);
  if (ec) canonical = fs::absolute(path);
  for (const auto& s : stack)
    if (s == canonical.string())
      throw ConfigError("include cycle: " + joinQuoted(stack, " → ") + " → '" + canonical.string() + "'");
  const std::string text = readCapped(path, where, budget);
  ConfigNode root = parseYamlWithBudget(text, path.string(), budget);
  if (root.isNull())
    throw ConfigError(path.string() + where +
                      (text.empty() ? ": the file is empty" : ": the file holds no YAML value") +
                      " (expected a map with keys rslam, pipeline, nodes, ...)");
  if (!root.isMap())
    throw ConfigError(root.loc.str() + ": a pipeline file must be a map (keys rslam, pipeline, nodes, ...), found " +
                      root.typeName());
  expandEnvironment(root);

  const ConfigNode* inc = root.find("include");
  if (!inc) return root;
  std::vector<const ConfigNode*> files;
  if (inc->isScalar())
    files.push_back(inc);
  else if (inc->isSequence())
    for (const auto& i : inc->items) files.push_back(&i);
  else
    throw ConfigError(inc->loc.str() + ": 'include' must be a file name or a list of file names, found " +
                      inc->typeName());

  stack.push_back(canonical.string());
  ConfigNode merged;
  merged.type = ConfigNode::Type::Map;
  merged.loc = root.loc;
  for (const ConfigNode* f : files) {
    if (!f->isScalar()) throw ConfigError(f->loc.str() + ": 'include' entries must be file names");
    fs::path p(f->scalar);
    if (p.is_relative()) p = path.parent_path() / p;
    if (!fs::exists(p, ec))
      throw ConfigError(f->loc.str() + ": included file '" + f->scalar + "' not found (looked for '" + p.string() +
                        "')");
    mergeInto(merged, loadRecursive(p, stack, budget));
  }
  stack.pop_back();
  ConfigNode own = root;
  own.entries.erase(
      std::remove_if(own.entries.begin(), own.entries.end(), [](const auto& e) { return e.first == "include"; }),
      own.entries.end());
  mergeInto(merged, own);
  return merged;
}

}  // namespace

ConfigNode parseYaml(const std::string& text, const std::string& origin) {
  LoadBudget budget;
  return parseYamlWithBudget(text, origin, budget);
}

ConfigNode loadConfigFile(const std::string& path) {
  std::vector<std::string> stack;
  LoadBudget budget;
  return loadRecursive(fs::path(path), stack, budget);
}

void mergeInto(ConfigNode& base, const ConfigNode& overlay, bool is_nodes_list) {
  if (is_nodes_list && base.isSequence() && overlay.isSequence()) {
    for (const auto& node : overlay.items) {
      const std::string name = nodeName(node);
      auto it = std::find_if(base.items.begin(), base.items.end(),
                             [&](const ConfigNode& b) { return !name.empty() && nodeName(b) == name; });
      if (it != base.items.end())
        mergeInto(*it, node);
      else
        base.items.push_back(node);
    }
    return;
  }
  if (base.isMap() && overlay.isMap()) {
    for (const auto& [key, value] : overlay.entries) {
      ConfigNode* existing = base.find(key);
      if (existing)
        mergeInto(*existing, value, key == "nodes");
      else
        base.entries.emplace_back(key, value);
    }
    return;
  }
  base = overlay;
}

void applyOverride(ConfigNode& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  // Messages quote the override; a 100 000-character one is shown by its start and length.
  const std::string origin =
      "--set " + (assignment.size() <= 120
                      ? assignment
                      : assignment.substr(0, 80) + "... (" + std::to_string(assignment.size()) + " characters)");
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(origin + ": expected path=value, e.g. --set nodes.odom.params.keyframe_distance_m=2.0");
  const std::string path = assignment.substr(0, eq);
  ConfigNode value = parseYaml(assignment.substr(eq + 1), origin);
  if (value.isNull() && assignment.substr(eq + 1).empty()) {
    value.type = ConfigNode::Type::Scalar;
    value.quoted = true;
  }
  // Give the value (and its children) the command line as their location.
  std::function<void(ConfigNode&)> relocate = [&](ConfigNode& n) {
    n.loc = {origin, 0, 0};
    for (auto& i : n.items) relocate(i);
    for (auto& e : n.entries) relocate(e.second);
  };
  relocate(value);

  std::vector<std::string> segments;
  std::stringstream ss(path);
  for (std::string seg; std::getline(ss, seg, '.');) {
    if (seg.empty()) throw ConfigError(origin + ": empty segment in path '" + path + "'");
    segments.push_back(seg);
  }
  ConfigNode* cur = &root;
  std::string walked;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    const bool last = i + 1 == segments.size();
    if (cur->isSequence()) {
      ConfigNode* next = nullptr;
      std::vector<std::string> names;
      for (auto& item : cur->items) {
        names.push_back(nodeName(item));
        if (nodeName(item) == seg) next = &item;
      }
      if (!next) {
        throw ConfigError(origin + ": '" + walked + "' has no node named '" + seg + "';" + didYouMean(seg, names) +
                          " nodes are: " + joinQuoted(names));
      }
      if (last) *next = value;
      cur = next;
    } else {
      if (!cur->isMap() && !cur->isNull())
        throw ConfigError(origin + ": '" + walked + "' is " + cur->typeName() + ", it has no key '" + seg + "'");
      if (last) {
        cur->set(seg, value);
      } else {
        ConfigNode* next = cur->find(seg);
        if (!next) {
          ConfigNode empty;
          empty.loc = {origin, 0, 0};
          next = &cur->set(seg, empty);
        }
        cur = next;
      }
    }
    walked += (walked.empty() ? "" : ".") + seg;
  }
}

namespace {
void emit(YAML::Emitter& out, const ConfigNode& n) {
  switch (n.type) {
    case ConfigNode::Type::Null:
      out << YAML::Null;
      break;
    case ConfigNode::Type::Scalar:
      if (n.quoted)
        out << YAML::DoubleQuoted << n.scalar;
      else
        out << n.scalar;
      break;
    case ConfigNode::Type::Sequence: {
      bool flat = !n.items.empty();
      for (const auto& i : n.items) flat = flat && i.isScalar();
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& i : n.items) emit(out, i);
      out << YAML::EndSeq;
      break;
    }
    case ConfigNode::Type::Map:
      out << YAML::BeginMap;
      for (const auto& [k, v] : n.entries) {
        out << YAML::Key << k << YAML::Value;
        emit(out, v);
      }
      out << YAML::EndMap;
      break;
  }
}
}  // namespace

std::string toYaml(const ConfigNode& node) {
  YAML::Emitter out;
  emit(out, node);
  return std::string(out.c_str()) + "\n";
}

}  // namespace rslam
