#include "rslam/framework/pipeline.hpp"

#include <boost/filesystem.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "rslam/framework/error.hpp"
#include "rslam/framework/text.hpp"

namespace fs = boost::filesystem;

namespace rslam {

const std::vector<TopLevelKey>& pipelineKeys() {
  static const std::vector<TopLevelKey> keys = {
      {"rslam", "format version of the pipeline file; must be 1"},
      {"pipeline", "name of the pipeline (used in run folders and benchmark tables)"},
      {"description", "free text"},
      {"seed", "run seed (non-negative integer); every node derives its random stream from it and its name"},
      {"plugin_paths", "extra folders to search for plugin libraries, relative to this file"},
      {"include", "fragment files merged before this file (relative to this file)"},
      {"nodes", "the list of nodes: {name, plugin, params, inputs}"},
  };
  return keys;
}

namespace {

std::string where(const ConfigNode& n) { return n.loc.str(); }

std::vector<std::string> topKeyNames() {
  std::vector<std::string> k;
  for (const auto& e : pipelineKeys()) k.push_back(e.key);
  return k;
}

// Numbers and names from user input are checked by linear scanners, never std::regex: libstdc++'s
// regex recurses per character and a 100 000-digit number or a 50 000-character name overflowed
// the stack (issue #13).
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

bool parseInt(const std::string& s, std::int64_t& out) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (i == s.size() || !std::all_of(s.begin() + static_cast<std::ptrdiff_t>(i), s.end(), isDigit)) return false;
  errno = 0;
  out = std::strtoll(s.c_str(), nullptr, 10);
  return errno == 0;
}
// YAML 1.2 floats: [sign] (digits [. digits] | . digits) [e|E [sign] digits], and .inf / .Inf /
// .INF with an optional sign, and .nan / .NaN / .NAN. They parse (so that the caller can say
// "expected a finite number" rather than "not a number"); a literal too large for a double reads
// as infinite, so it is refused by the same check rather than silently made infinite.
bool parseDouble(const std::string& s, double& out) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  const std::string body = s.substr(i);
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    out = (s[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    return true;
  }
  if (i == 0 && (body == ".nan" || body == ".NaN" || body == ".NAN")) {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  std::size_t digits = 0;
  while (i < s.size() && isDigit(s[i])) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && isDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  if (i != s.size()) return false;
  out = std::strtod(s.c_str(), nullptr);
  // Overflow gives ±HUGE_VAL (infinite): the caller's finiteness check names it. Underflow gives
  // the nearest representable value (0 or a denormal), which is what the literal means.
  return true;
}
bool parseBool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return out = false, true;
  return false;
}

std::string describeRange(const ParamSpec& spec) {
  std::string r;
  if (spec.min && spec.max) r = "[" + formatParamValue(*spec.min) + ", " + formatParamValue(*spec.max) + "]";
  else if (spec.min) r = ">= " + formatParamValue(*spec.min);
  else if (spec.max) r = "<= " + formatParamValue(*spec.max);
  return r;
}

bool checkRange(double v, const ParamSpec& spec) {
  return (!spec.min || v >= *spec.min) && (!spec.max || v <= *spec.max);
}

std::string convertComponent(const ConfigNode& n, const ParamSpec& spec, const std::string& where_prefix,
                             std::vector<std::string>& problems, PluginRegistry& registry, ComponentRef& out);

ConfigNode scalarNode(std::string text, bool quoted = false) {
  ConfigNode n;
  n.type = ConfigNode::Type::Scalar;
  n.scalar = std::move(text);
  n.quoted = quoted;
  return n;
}

// A validated value back as configuration (what a component receives: paths already resolved).
ConfigNode toConfigNode(const ParamValue& v) {
  std::ostringstream os;
  os.precision(17);
  if (auto b = std::get_if<bool>(&v)) return scalarNode(*b ? "true" : "false");
  if (auto i = std::get_if<std::int64_t>(&v)) return scalarNode(std::to_string(*i));
  if (auto d = std::get_if<double>(&v)) {
    os << *d;
    return scalarNode(os.str());
  }
  if (auto s = std::get_if<std::string>(&v)) return scalarNode(*s, true);
  ConfigNode seq;
  seq.type = ConfigNode::Type::Sequence;
  if (auto dl = std::get_if<std::vector<double>>(&v))
    for (double d : *dl) seq.items.push_back(toConfigNode(ParamValue(d)));
  if (auto sl = std::get_if<std::vector<std::string>>(&v))
    for (const auto& x : *sl) seq.items.push_back(scalarNode(x, true));
  auto component = [](const ComponentRef& c) {
    ConfigNode m;
    m.type = ConfigNode::Type::Map;
    m.set("plugin", scalarNode(c.plugin, true));
    if (!c.params_yaml.empty()) m.set("params", parseYaml(c.params_yaml, "component"));
    return m;
  };
  if (auto c = std::get_if<ComponentRef>(&v)) return component(*c);
  if (auto cl = std::get_if<std::vector<ComponentRef>>(&v))
    for (const auto& c : *cl) seq.items.push_back(component(c));
  return seq;
}

// Converts one value; returns an error text or "".
std::string convertValue(const ConfigNode& n, const ParamSpec& spec, ParamValue& out, const std::string& where_prefix,
                         std::vector<std::string>& problems, PluginRegistry& registry) {
  const std::string expected = std::string("expected ") + toString(spec.type);
  // A value quoted back in full could be 100 000 characters: show its start and its length.
  auto shown = [](const std::string& v) {
    return v.size() <= 80 ? v : v.substr(0, 60) + "...' (" + std::to_string(v.size()) + " characters)";
  };
  auto scalarOnly = [&](const char* what) -> std::string {
    const std::string v = n.isScalar() ? shown(n.scalar) : "";
    return expected + ", found " + n.typeName() + (n.isScalar() ? " '" + v + (n.scalar.size() <= 80 ? "'" : "") : "") +
           what;
  };
  switch (spec.type) {
    case ParamType::Bool: {
      bool b;
      if (!n.isScalar() || n.quoted || !parseBool(n.scalar, b)) return scalarOnly(" (write true or false)");
      out = b;
      return "";
    }
    case ParamType::Int: {
      std::int64_t i;
      if (!n.isScalar() || n.quoted || !parseInt(n.scalar, i)) return scalarOnly("");
      if (!checkRange(static_cast<double>(i), spec))
        return "value " + n.scalar + " is out of range " + describeRange(spec);
      out = i;
      return "";
    }
    case ParamType::Double: {
      double d;
      if (!n.isScalar() || n.quoted || !parseDouble(n.scalar, d)) return scalarOnly("");
      // Every parameter is a finite quantity: YAML's .inf parses, and is refused here by name.
      if (!std::isfinite(d))
        return "expected a finite number, found " + n.scalar + (std::isinf(d) && n.scalar[0] != '.' && n.scalar[1] != '.'
                                                                   ? " (too large for a double)"
                                                                   : "");
      if (!checkRange(d, spec)) return "value " + n.scalar + " is out of range " + describeRange(spec);
      out = d;
      return "";
    }
    case ParamType::String: {
      if (!n.isScalar()) return scalarOnly("");
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), n.scalar) == spec.choices.end())
        return "value '" + n.scalar + "' is not one of " + joinQuoted(spec.choices) + ";" +
               didYouMean(n.scalar, spec.choices);
      out = n.scalar;
      return "";
    }
    case ParamType::DoubleList: {
      if (!n.isSequence()) return scalarOnly(" (write a list such as [1.0, 2.0])");
      std::vector<double> v;
      for (const auto& item : n.items) {
        double d;
        if (!item.isScalar() || item.quoted || !parseDouble(item.scalar, d))
          return expected + ", entry " + std::to_string(v.size()) + " is not a number";
        if (!std::isfinite(d)) return expected + ", entry " + std::to_string(v.size()) + " is " + item.scalar;
        if (!checkRange(d, spec))
          return "entry " + std::to_string(v.size()) + " = " + item.scalar + " is out of range " + describeRange(spec);
        v.push_back(d);
      }
      out = v;
      return "";
    }
    case ParamType::StringList: {
      if (!n.isSequence()) return scalarOnly(" (write a list such as [a, b])");
      std::vector<std::string> v;
      for (const auto& item : n.items) {
        if (!item.isScalar()) return expected + ", entry " + std::to_string(v.size()) + " is not a scalar";
        v.push_back(item.scalar);
      }
      out = v;
      return "";
    }
    case ParamType::Component: {
      ComponentRef ref;
      const std::string err = convertComponent(n, spec, where_prefix, problems, registry, ref);
      if (err.empty()) out = ref;
      return err;
    }
    case ParamType::ComponentList: {
      if (!n.isSequence()) return expected + ", found " + n.typeName() + " (write a list such as [quality.cfear])";
      std::vector<ComponentRef> refs;
      for (const auto& item : n.items) {
        ComponentRef ref;
        const std::string err = convertComponent(item, spec, where_prefix, problems, registry, ref);
        if (!err.empty()) return "entry " + std::to_string(refs.size()) + ": " + err;
        refs.push_back(ref);
      }
      out = refs;
      return "";
    }
  }
  return "unsupported parameter type";
}

// A component is written as its plugin name or as {plugin: name, params: {...}}.
std::string convertComponent(const ConfigNode& n, const ParamSpec& spec, const std::string& where_prefix,
                             std::vector<std::string>& problems, PluginRegistry& registry, ComponentRef& out) {
  const ConfigNode* params = nullptr;
  if (n.isScalar()) {
    out.plugin = n.scalar == "none" ? "" : n.scalar;
  } else if (n.isMap()) {
    for (const auto& [k, v] : n.entries)
      if (k != "plugin" && k != "params")
        return "unknown key '" + k + "' in a component (valid: 'plugin', 'params')";
    const ConfigNode* plugin = n.find("plugin");
    if (!plugin || !plugin->isScalar()) return "a component map needs 'plugin: <name>'";
    out.plugin = plugin->scalar;
    params = n.find("params");
  } else {
    return std::string("expected a plugin name or {plugin: name, params: {...}}, found ") + n.typeName();
  }
  if (out.plugin.empty()) return "";
  const PluginDescriptor* d = nullptr;
  try {
    d = &registry.find(out.plugin);
  } catch (const std::exception& e) {
    return e.what();
  }
  if (d->role != spec.component_role)
    return "plugin '" + out.plugin + "' " + d->version + " is a " + toString(d->role) + " plugin, expected one of role '" +
           toString(spec.component_role) + "'";
  const Params validated = validateParams(params, d->schema, where_prefix + ": parameter '" + spec.key + "' (" +
                                                                out.plugin + ")",
                                          problems, registry);
  out.params_yaml.clear();
  if (params) {
    // Only the keys the config set (the component fills in its own defaults), as validated.
    ConfigNode resolved;
    resolved.type = ConfigNode::Type::Map;
    for (const auto& [k, v] : params->entries)
      if (validated.has(k)) resolved.set(k, toConfigNode(validated.values().at(k)));
    out.params_yaml = toYaml(resolved);
  }
  return "";
}

std::pair<std::string, std::string> splitRef(const std::string& ref) {
  const auto dot = ref.find('.');
  if (dot == std::string::npos) return {ref, ""};
  return {ref.substr(0, dot), ref.substr(dot + 1)};
}

std::string portList(const std::vector<PortSpec>& ports) {
  std::vector<std::string> s;
  for (const auto& p : ports) s.push_back(p.name + " (" + toString(p.kind) + ")");
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out.empty() ? "(none)" : out;
}

}  // namespace

Params validateParams(const ConfigNode* params, const ParamSchema& schema, const std::string& where_prefix,
                      std::vector<std::string>& problems, PluginRegistry& registry) {
  std::map<std::string, ParamValue> values;
  for (const auto& spec : schema.specs()) values[spec.key] = spec.default_value;
  // Default components must exist in this build: a default that names a missing plugin is
  // reported here, not when the run reaches it.
  for (const auto& spec : schema.specs()) {
    if (params && params->find(spec.key)) continue;
    std::vector<ComponentRef> defaults;
    if (auto* c = std::get_if<ComponentRef>(&spec.default_value)) defaults.push_back(*c);
    if (auto* cl = std::get_if<std::vector<ComponentRef>>(&spec.default_value)) defaults = *cl;
    for (const auto& c : defaults) {
      if (c.plugin.empty()) continue;
      try {
        registry.find(c.plugin);
      } catch (const std::exception& e) {
        problems.push_back((params ? where(*params) + ": " : "") + where_prefix + ": parameter '" + spec.key +
                           "' defaults to '" + c.plugin + "', which is not available: " + e.what());
      }
    }
  }
  if (!params || params->isNull()) return Params(values);
  if (!params->isMap()) {
    problems.push_back(where(*params) + ": " + where_prefix + ": 'params' must be a map, found " + params->typeName());
    return Params(values);
  }
  std::vector<std::string> keys;
  for (const auto& spec : schema.specs()) keys.push_back(spec.key);
  for (const auto& [key, value] : params->entries) {
    const ParamSpec* spec = schema.find(key);
    if (!spec) {
      problems.push_back(where(value) + ": " + where_prefix + ": unknown parameter '" + key + "';" +
                         didYouMean(key, keys) + " valid parameters: " + joinQuoted(keys));
      continue;
    }
    ParamValue v;
    const std::string err = convertValue(value, *spec, v, where_prefix, problems, registry);
    if (!err.empty()) {
      problems.push_back(where(value) + ": " + where_prefix + ": parameter '" + key + "': " + err +
                         (spec->unit.empty() ? "" : " (unit: " + spec->unit + ")"));
      continue;
    }
    // Paths are relative to the file that wrote them (a fragment's model path stays right when
    // another file includes it); a path given with --set is relative to the working folder.
    if (spec->unit == "path") {
      auto* text = std::get_if<std::string>(&v);
      if (text && !text->empty() && fs::path(*text).is_relative()) {
        const bool from_file = value.loc.file.rfind("--set ", 0) != 0 && fs::exists(value.loc.file);
        const fs::path base = from_file ? fs::absolute(fs::path(value.loc.file).parent_path()) : fs::current_path();
        *text = (base / *text).lexically_normal().string();
      }
    }
    values[key] = v;
  }
  return Params(values);
}

std::vector<std::string> configPluginPaths(const ConfigNode& root, const std::string& config_path) {
  std::vector<std::string> out;
  const ConfigNode* pp = root.find("plugin_paths");
  if (!pp) return out;
  const fs::path base = fs::path(config_path).parent_path();
  auto add = [&](const ConfigNode& n) {
    if (!n.isScalar()) return;
    fs::path p(n.scalar);
    out.push_back((p.is_relative() ? base / p : p).lexically_normal().string());
  };
  if (pp->isScalar()) add(*pp);
  for (const auto& i : pp->items) add(i);
  return out;
}

namespace {

// FNV-1a over the file's bytes: enough to tell two builds of a library apart in a run record.
std::string fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 1469598103934665603ULL;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ULL;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// A node's `params` as the run record keeps them: the keys the config set, with every path made
// absolute and every component's parameters as validated (its paths absolute too), so that
// `rslam run RUN/config.resolved.yaml` reads the same files from any working folder.
ConfigNode recordedParams(const ConfigNode& raw, const Params& validated, const ParamSchema& schema) {
  ConfigNode out;
  out.type = ConfigNode::Type::Map;
  const auto component = [](const ComponentRef& c) {
    ConfigNode n;
    n.type = ConfigNode::Type::Map;
    n.set("plugin", scalarNode(c.plugin, true));
    if (!c.params_yaml.empty()) n.set("params", parseYaml(c.params_yaml, "component parameters"));
    return n;
  };
  for (const auto& [key, node] : raw.entries) {
    const ParamSpec* spec = schema.find(key);
    if (!spec || !validated.has(key)) {
      out.set(key, node);
      continue;
    }
    const ParamValue& v = validated.values().at(key);
    if (const auto* c = std::get_if<ComponentRef>(&v)) {
      out.set(key, c->plugin.empty() ? node : component(*c));
    } else if (const auto* cs = std::get_if<std::vector<ComponentRef>>(&v)) {
      ConfigNode seq;
      seq.type = ConfigNode::Type::Sequence;
      for (const auto& x : *cs) seq.items.push_back(component(x));
      out.set(key, seq);
    } else if (spec->unit == "path") {
      out.set(key, toConfigNode(v));
    } else {
      out.set(key, node);  // as written (keeps the config's own spelling of numbers)
    }
  }
  return out;
}

void recordResolvedParams(PipelineSpec& spec) {
  ConfigNode* nodes = spec.resolved.find("nodes");
  if (!nodes || !nodes->isSequence()) return;
  for (ConfigNode& item : nodes->items) {
    const ConfigNode* name = item.find("name");
    ConfigNode* params = item.find("params");
    if (!name || !name->isScalar() || !params || !params->isMap()) continue;
    for (const PipelineNode& pn : spec.nodes)
      if (pn.name == name->scalar && pn.descriptor) *params = recordedParams(*params, pn.params, pn.descriptor->schema);
  }
  if (ConfigNode* pp = spec.resolved.find("plugin_paths")) {
    std::vector<ConfigNode> abs;
    for (const auto& dir : configPluginPaths(spec.resolved, spec.config_path)) abs.push_back(scalarNode(
        fs::absolute(dir).lexically_normal().string(), true));
    pp->type = ConfigNode::Type::Sequence;
    pp->items = std::move(abs);
    pp->scalar.clear();
  }
}

// Which libraries the validated pipeline uses, and a warning for each that shadows another.
void recordPlugins(PipelineSpec& spec, PluginRegistry& registry) {
  for (const PluginDescriptor& d : registry.used()) {
    spec.plugins.push_back({d.name, d.version, d.sdk_version, d.library_path, fileHash(d.library_path), d.shadowed});
    for (const auto& other : d.shadowed)
      spec.warnings.push_back("plugin '" + d.name + "' " + d.version + " is loaded from '" + d.library_path +
                              "'; another library with that plugin name, '" + other +
                              "', comes later in the search path and is not used");
  }
}

}  // namespace

PipelineSpec buildPipeline(const ConfigNode& root, const std::string& config_path, PluginRegistry& registry) {
  std::vector<std::string> problems;
  PipelineSpec spec;
  spec.config_path = config_path;
  spec.config_dir = fs::path(config_path).parent_path().string();
  spec.resolved = root;
  const std::string file = config_path;

  if (!root.isMap()) throw ConfigError(file + ": a pipeline file must be a map");
  for (const auto& [key, value] : root.entries) {
    const auto names = topKeyNames();
    if (std::find(names.begin(), names.end(), key) == names.end())
      problems.push_back(where(value) + ": unknown top-level key '" + key + "';" + didYouMean(key, names) +
                         " valid keys: " + joinQuoted(names));
  }
  const ConfigNode* version = root.find("rslam");
  if (!version) problems.push_back(file + ": missing key 'rslam' (the file format version): add 'rslam: 1'");
  else if (!version->isScalar() || version->scalar != "1")
    problems.push_back(where(*version) + ": 'rslam' must be 1 (this runtime reads format 1), found '" +
                       version->scalar + "'");
  if (const ConfigNode* name = root.find("pipeline"); name && name->isScalar()) spec.name = name->scalar;
  else spec.name = fs::path(config_path).stem().string();
  if (const ConfigNode* seed = root.find("seed")) {
    std::int64_t s = 0;
    if (!seed->isScalar() || !parseInt(seed->scalar, s) || s < 0)
      problems.push_back(where(*seed) + ": 'seed' must be a non-negative integer, found '" + seed->scalar + "'");
    else spec.seed = static_cast<std::uint64_t>(s);
  }

  const ConfigNode* nodes = root.find("nodes");
  if (!nodes) {
    problems.push_back(file + ": missing key 'nodes' (the list of pipeline nodes)");
    throw ConfigError(problems);
  }
  if (!nodes->isSequence()) {
    problems.push_back(where(*nodes) + ": 'nodes' must be a list of nodes, found " + nodes->typeName());
    throw ConfigError(problems);
  }
  if (nodes->items.empty()) {
    problems.push_back(where(*nodes) + ": the pipeline is empty: 'nodes' has no entries");
    throw ConfigError(problems);
  }

  // Pass 1: nodes, plugins, parameters, ports.
  static const std::vector<std::string> node_keys = {"name", "plugin", "params", "inputs"};
  std::map<std::string, std::size_t> by_name;
  std::set<std::string> invalid_names;  // nodes already reported: edges to them are not reported again
  std::vector<const ConfigNode*> input_nodes;
  for (const auto& n : nodes->items) {
    if (!n.isMap()) {
      problems.push_back(where(n) + ": each node must be a map {name, plugin, params, inputs}, found " + n.typeName());
      continue;
    }
    PipelineNode pn;
    pn.loc = n.loc;
    const ConfigNode* name = n.find("name");
    if (!name || !name->isScalar() || name->scalar.empty()) {
      problems.push_back(where(n) + ": node without a 'name'");
      continue;
    }
    pn.name = name->scalar;
    invalid_names.insert(pn.name);  // until it passes every check below
    const std::string ctx = "node '" + pn.name + "'";
    // Names become file names, CSV columns and log prefixes: a generous cap, said in the error.
    constexpr std::size_t kMaxNodeName = 128;
    if (pn.name.size() > kMaxNodeName) {
      problems.push_back(where(*name) + ": node '" + pn.name.substr(0, 32) + "...': expected a name of at most " +
                         std::to_string(kMaxNodeName) + " characters, found " + std::to_string(pn.name.size()));
      continue;
    }
    if (!isIdentifier(pn.name))
      problems.push_back(where(*name) + ": " + ctx + ": names may use letters, digits and '_' only");
    if (by_name.count(pn.name)) {
      problems.push_back(where(*name) + ": two nodes are named '" + pn.name + "' (the first is at " +
                         spec.nodes[by_name[pn.name]].loc.str() + ")");
      continue;
    }
    for (const auto& [key, value] : n.entries)
      if (std::find(node_keys.begin(), node_keys.end(), key) == node_keys.end())
        problems.push_back(where(value) + ": " + ctx + ": unknown key '" + key + "';" + didYouMean(key, node_keys) +
                           " valid keys: " + joinQuoted(node_keys));
    const ConfigNode* plugin = n.find("plugin");
    if (!plugin || !plugin->isScalar()) {
      problems.push_back(where(n) + ": " + ctx + ": missing 'plugin' (the plugin name, see `rslam plugins list`)");
      continue;
    }
    pn.plugin = plugin->scalar;
    try {
      pn.descriptor = &registry.find(pn.plugin);
    } catch (const PluginError& e) {
      problems.push_back(where(*plugin) + ": " + ctx + ": " + e.what());
      continue;
    }
    const std::string pctx = ctx + " (" + pn.plugin + ")";
    if (!isStreamingRole(pn.descriptor->role)) {
      problems.push_back(where(*plugin) + ": " + pctx + ": a " + toString(pn.descriptor->role) +
                         " plugin is a component, not a graph node; name it in the parameters of the node that "
                         "uses it");
      continue;
    }
    pn.params = validateParams(n.find("params"), pn.descriptor->schema, pctx, problems, registry);
    try {
      pn.instance = registry.create(pn.plugin);
    } catch (const PluginError& e) {
      problems.push_back(where(*plugin) + ": " + pctx + ": " + e.what());
      continue;
    }
    pn.node = dynamic_cast<Node*>(pn.instance.get());
    if (!pn.node) {
      problems.push_back(where(*plugin) + ": " + pctx + ": declares role " + toString(pn.descriptor->role) +
                         " but does not implement rslam::Node");
      continue;
    }
    try {
      pn.inputs = pn.node->inputs();
      pn.outputs = pn.node->outputs();
    } catch (const std::exception& e) {
      problems.push_back(where(*plugin) + ": " + pctx + ": failed to declare its ports: " + e.what());
      continue;
    }
    invalid_names.erase(pn.name);
    by_name[pn.name] = spec.nodes.size();
    spec.nodes.push_back(std::move(pn));
    input_nodes.push_back(n.find("inputs"));
  }

  // Pass 2: edges.
  std::vector<std::string> all_names;
  for (const auto& pn : spec.nodes) all_names.push_back(pn.name);
  for (std::size_t c = 0; c < spec.nodes.size(); ++c) {
    PipelineNode& consumer = spec.nodes[c];
    const std::string ctx = "node '" + consumer.name + "' (" + consumer.plugin + ")";
    std::vector<bool> bound(consumer.inputs.size(), false);
    bool depends_on_invalid = false;
    // (reference text, target port name or "" to bind by kind, location)
    std::vector<std::tuple<std::string, std::string, const ConfigNode*>> refs;
    if (const ConfigNode* in = input_nodes[c]) {
      if (in->isSequence()) {
        for (const auto& r : in->items)
          if (r.isScalar()) refs.emplace_back(r.scalar, "", &r);
          else problems.push_back(where(r) + ": " + ctx + ": each input is 'node.port', found " + r.typeName());
      } else if (in->isMap()) {
        for (const auto& [port, r] : in->entries)
          if (r.isScalar()) refs.emplace_back(r.scalar, port, &r);
          else problems.push_back(where(r) + ": " + ctx + ": input '" + port + "' must be 'node.port'");
      } else if (in->isScalar()) {
        refs.emplace_back(in->scalar, "", in);
      } else {
        problems.push_back(where(*in) + ": " + ctx + ": 'inputs' must be a list of 'node.port'");
      }
    }
    for (const auto& [ref, target, loc] : refs) {
      const auto [pname, port] = splitRef(ref);
      auto pit = by_name.find(pname);
      if (pit == by_name.end() && invalid_names.count(pname)) {
        depends_on_invalid = true;  // its own problem is already reported
        continue;
      }
      if (pit == by_name.end()) {
        problems.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "': no node named '" + pname + "';" +
                           didYouMean(pname, all_names) + " nodes are: " + joinQuoted(all_names));
        continue;
      }
      const PipelineNode& producer = spec.nodes[pit->second];
      std::size_t out_index = producer.outputs.size();
      if (port.empty()) {
        if (producer.outputs.size() == 1) out_index = 0;
        else {
          problems.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "': node '" + pname + "' has " +
                             std::to_string(producer.outputs.size()) +
                             " outputs, name one as '" + pname + ".<port>': " + portList(producer.outputs));
          continue;
        }
      } else {
        for (std::size_t o = 0; o < producer.outputs.size(); ++o)
          if (producer.outputs[o].name == port) out_index = o;
        if (out_index == producer.outputs.size()) {
          std::vector<std::string> names;
          for (const auto& o : producer.outputs) names.push_back(o.name);
          problems.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "': node '" + pname + "' (" +
                             producer.plugin + ") has no output '" + port + "';" + didYouMean(port, names) +
                             " its outputs are: " + portList(producer.outputs));
          continue;
        }
      }
      const PortSpec& out = producer.outputs[out_index];
      std::size_t in_index = consumer.inputs.size();
      if (!target.empty()) {
        for (std::size_t i = 0; i < consumer.inputs.size(); ++i)
          if (consumer.inputs[i].name == target) in_index = i;
        if (in_index == consumer.inputs.size()) {
          std::vector<std::string> names;
          for (const auto& i : consumer.inputs) names.push_back(i.name);
          problems.push_back(where(*loc) + ": " + ctx + ": has no input '" + target + "';" +
                             didYouMean(target, names) + " its inputs are: " + portList(consumer.inputs));
          continue;
        }
        if (consumer.inputs[in_index].kind != out.kind) {
          problems.push_back(where(*loc) + ": " + ctx + ": input '" + target + "' expects " +
                             toString(consumer.inputs[in_index].kind) + ", but '" + ref + "' produces " +
                             toString(out.kind));
          continue;
        }
      } else {
        for (std::size_t i = 0; i < consumer.inputs.size() && in_index == consumer.inputs.size(); ++i)
          if (!bound[i] && consumer.inputs[i].kind == out.kind) in_index = i;
        // Every input of the kind is taken: a fan-in input takes another producer.
        for (std::size_t i = 0; i < consumer.inputs.size() && in_index == consumer.inputs.size(); ++i)
          if (consumer.inputs[i].many && consumer.inputs[i].kind == out.kind) in_index = i;
        if (in_index == consumer.inputs.size()) {
          bool any_kind = std::any_of(consumer.inputs.begin(), consumer.inputs.end(),
                                      [&](const PortSpec& p) { return p.kind == out.kind; });
          problems.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "' produces " + toString(out.kind) +
                             (any_kind ? ", but every input of that kind is already connected"
                                       : ", which this node does not accept") +
                             "; its inputs are: " + portList(consumer.inputs));
          continue;
        }
      }
      if (bound[in_index] && !consumer.inputs[in_index].many) {
        problems.push_back(where(*loc) + ": " + ctx + ": input '" + consumer.inputs[in_index].name +
                           "' is connected twice");
        continue;
      }
      bound[in_index] = true;
      spec.edges.push_back({pit->second, out_index, c, in_index});
    }
    for (std::size_t i = 0; i < consumer.inputs.size() && !depends_on_invalid; ++i) {
      if (bound[i] || consumer.inputs[i].optional) continue;
      std::vector<std::string> producers;
      for (const auto& p : spec.nodes)
        for (const auto& o : p.outputs)
          if (o.kind == consumer.inputs[i].kind && p.name != consumer.name) producers.push_back(p.name + "." + o.name);
      problems.push_back(consumer.loc.str() + ": " + ctx + ": input '" + consumer.inputs[i].name + "' (" +
                         toString(consumer.inputs[i].kind) + ") has no producer; outputs of that kind: " +
                         joinQuoted(producers));
    }
  }

  // Pass 3: order (Kahn); leftover nodes are on or behind a cycle.
  if (problems.empty()) {
    const std::size_t n = spec.nodes.size();
    std::vector<std::size_t> indegree(n, 0);
    for (const auto& e : spec.edges) ++indegree[e.consumer];
    std::vector<std::size_t> order;
    std::vector<bool> done(n, false);
    while (order.size() < n) {
      std::size_t pick = n;
      for (std::size_t i = 0; i < n && pick == n; ++i)  // lowest file position first: deterministic
        if (!done[i] && indegree[i] == 0) pick = i;
      if (pick == n) break;
      done[pick] = true;
      order.push_back(pick);
      for (const auto& e : spec.edges)
        if (e.producer == pick) --indegree[e.consumer];
    }
    if (order.size() < n) {
      std::vector<std::string> cyc;
      for (std::size_t i = 0; i < n; ++i)
        if (!done[i]) cyc.push_back(spec.nodes[i].name);
      problems.push_back(file + ": the graph has a cycle through the nodes " + joinQuoted(cyc) +
                         "; a node cannot consume its own output, directly or through others");
    } else {
      std::vector<std::size_t> position(n);
      for (std::size_t i = 0; i < n; ++i) position[order[i]] = i;
      std::vector<PipelineNode> sorted;
      for (std::size_t i : order) sorted.push_back(std::move(spec.nodes[i]));
      spec.nodes = std::move(sorted);
      for (auto& e : spec.edges) {
        e.producer = position[e.producer];
        e.consumer = position[e.consumer];
      }
      std::sort(spec.edges.begin(), spec.edges.end(), [](const PipelineEdge& a, const PipelineEdge& b) {
        return std::tie(a.producer, a.output, a.consumer, a.input) < std::tie(b.producer, b.output, b.consumer, b.input);
      });
    }
  }
  bool has_source = std::any_of(spec.nodes.begin(), spec.nodes.end(),
                                [](const PipelineNode& p) { return p.descriptor && p.descriptor->role == Role::Source; });
  if (problems.empty() && !has_source)
    problems.push_back(file + ": the pipeline has no source node (a plugin of role 'source' that produces data)");
  if (!problems.empty()) throw ConfigError(problems);
  recordPlugins(spec, registry);
  recordResolvedParams(spec);
  return spec;
}

}  // namespace rslam
