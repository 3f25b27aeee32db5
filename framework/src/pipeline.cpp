#include "rslam/framework/pipeline.hpp"

#include "param_values.hpp"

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
      {"nodes", "the list of nodes: {name, plugin, params, inputs, feedback}"},
  };
  return keys;
}

using detail::isIdentifier;
using detail::parseInt;
using detail::scalarNode;
using detail::toConfigNode;
using detail::where;

namespace {

std::vector<std::string> topKeyNames() {
  std::vector<std::string> k;
  for (const auto& e : pipelineKeys()) k.push_back(e.key);
  return k;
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
    for (const auto& dir : configPluginPaths(spec.resolved, spec.config_path))
      abs.push_back(scalarNode(fs::absolute(dir).lexically_normal().string(), true));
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

namespace {

// buildPipeline's steps over one file. Each step adds what is wrong to problems_ and goes on
// where it can, so that one validation reports every mistake of the file at once.
class PipelineBuilder {
 public:
  PipelineBuilder(const ConfigNode& root, const std::string& config_path, PluginRegistry& registry)
      : root_(root), file_(config_path), registry_(registry) {
    spec_.config_path = config_path;
    spec_.config_dir = fs::path(config_path).parent_path().string();
    spec_.resolved = root;
  }

  PipelineSpec build() {
    readTopLevel();
    const ConfigNode& nodes = nodeList();
    // Pass 1: nodes, plugins, parameters, ports.
    for (const auto& n : nodes.items) addNode(n);
    // Pass 2: edges.
    for (const auto& pn : spec_.nodes) all_names_.push_back(pn.name);
    for (std::size_t c = 0; c < spec_.nodes.size(); ++c) connectInputs(c);
    // Pass 3: order (Kahn); leftover nodes are on or behind a cycle.
    if (problems_.empty()) orderNodes();
    const bool has_source = std::any_of(spec_.nodes.begin(), spec_.nodes.end(), [](const PipelineNode& p) {
      return p.descriptor && p.descriptor->role == Role::Source;
    });
    if (problems_.empty() && !has_source)
      problems_.push_back(file_ + ": the pipeline has no source node (a plugin of role 'source' that produces data)");
    if (!problems_.empty()) throw ConfigError(problems_);
    recordPlugins(spec_, registry_);
    recordResolvedParams(spec_);
    return std::move(spec_);
  }

 private:
  // (reference text, target port name or "" to bind by kind, location)
  using InputRef = std::tuple<std::string, std::string, const ConfigNode*>;

  // Top-level keys, the format version, the pipeline's name and seed.
  void readTopLevel() {
    if (!root_.isMap()) throw ConfigError(file_ + ": a pipeline file must be a map");
    for (const auto& [key, value] : root_.entries) {
      const auto names = topKeyNames();
      if (std::find(names.begin(), names.end(), key) == names.end())
        problems_.push_back(where(value) + ": unknown top-level key '" + key + "';" + didYouMean(key, names) +
                            " valid keys: " + joinQuoted(names));
    }
    const ConfigNode* version = root_.find("rslam");
    if (!version)
      problems_.push_back(file_ + ": missing key 'rslam' (the file format version): add 'rslam: 1'");
    else if (!version->isScalar() || version->scalar != "1")
      problems_.push_back(where(*version) + ": 'rslam' must be 1 (this runtime reads format 1), found '" +
                          version->scalar + "'");
    if (const ConfigNode* name = root_.find("pipeline"); name && name->isScalar())
      spec_.name = name->scalar;
    else
      spec_.name = fs::path(file_).stem().string();
    if (const ConfigNode* seed = root_.find("seed")) {
      std::int64_t s = 0;
      if (!seed->isScalar() || !parseInt(seed->scalar, s) || s < 0)
        problems_.push_back(where(*seed) + ": 'seed' must be a non-negative integer, found '" + seed->scalar + "'");
      else
        spec_.seed = static_cast<std::uint64_t>(s);
    }
  }

  // The node list; without one nothing else can be checked.
  const ConfigNode& nodeList() {
    const ConfigNode* nodes = root_.find("nodes");
    if (!nodes) {
      problems_.push_back(file_ + ": missing key 'nodes' (the list of pipeline nodes)");
      throw ConfigError(problems_);
    }
    if (!nodes->isSequence()) {
      problems_.push_back(where(*nodes) + ": 'nodes' must be a list of nodes, found " + nodes->typeName());
      throw ConfigError(problems_);
    }
    if (nodes->items.empty()) {
      problems_.push_back(where(*nodes) + ": the pipeline is empty: 'nodes' has no entries");
      throw ConfigError(problems_);
    }

    return *nodes;
  }

  // One node: name, plugin, parameters, an instance and its ports.
  void addNode(const ConfigNode& n) {
    static const std::vector<std::string> node_keys = {"name", "plugin", "params", "inputs", "feedback"};
    if (!n.isMap()) {
      problems_.push_back(where(n) + ": each node must be a map {name, plugin, params, inputs}, found " + n.typeName());
      return;
    }
    PipelineNode pn;
    pn.loc = n.loc;
    const ConfigNode* name = n.find("name");
    if (!name || !name->isScalar() || name->scalar.empty()) {
      problems_.push_back(where(n) + ": node without a 'name'");
      return;
    }
    pn.name = name->scalar;
    invalid_names_.insert(pn.name);  // until it passes every check below
    const std::string ctx = "node '" + pn.name + "'";
    // Names become file names, CSV columns and log prefixes: a generous cap, said in the error.
    constexpr std::size_t kMaxNodeName = 128;
    if (pn.name.size() > kMaxNodeName) {
      problems_.push_back(where(*name) + ": node '" + pn.name.substr(0, 32) + "...': expected a name of at most " +
                          std::to_string(kMaxNodeName) + " characters, found " + std::to_string(pn.name.size()));
      return;
    }
    if (!isIdentifier(pn.name))
      problems_.push_back(where(*name) + ": " + ctx + ": names may use letters, digits and '_' only");
    if (by_name_.count(pn.name)) {
      problems_.push_back(where(*name) + ": two nodes are named '" + pn.name + "' (the first is at " +
                          spec_.nodes[by_name_[pn.name]].loc.str() + ")");
      return;
    }
    for (const auto& [key, value] : n.entries)
      if (std::find(node_keys.begin(), node_keys.end(), key) == node_keys.end())
        problems_.push_back(where(value) + ": " + ctx + ": unknown key '" + key + "';" + didYouMean(key, node_keys) +
                            " valid keys: " + joinQuoted(node_keys));
    const ConfigNode* plugin = n.find("plugin");
    if (!plugin || !plugin->isScalar()) {
      problems_.push_back(where(n) + ": " + ctx + ": missing 'plugin' (the plugin name, see `rslam plugins list`)");
      return;
    }
    pn.plugin = plugin->scalar;
    try {
      pn.descriptor = &registry_.find(pn.plugin);
    } catch (const PluginError& e) {
      problems_.push_back(where(*plugin) + ": " + ctx + ": " + e.what());
      return;
    }
    const std::string pctx = ctx + " (" + pn.plugin + ")";
    if (!isStreamingRole(pn.descriptor->role)) {
      problems_.push_back(where(*plugin) + ": " + pctx + ": a " + toString(pn.descriptor->role) +
                          " plugin is a component, not a graph node; name it in the parameters of the node that "
                          "uses it");
      return;
    }
    pn.params = validateParams(n.find("params"), pn.descriptor->schema, pctx, problems_, registry_);
    try {
      pn.instance = registry_.create(pn.plugin);
    } catch (const PluginError& e) {
      problems_.push_back(where(*plugin) + ": " + pctx + ": " + e.what());
      return;
    }
    pn.node = dynamic_cast<Node*>(pn.instance.get());
    if (!pn.node) {
      problems_.push_back(where(*plugin) + ": " + pctx + ": declares role " + toString(pn.descriptor->role) +
                          " but does not implement rslam::Node");
      return;
    }
    try {
      pn.inputs = pn.node->inputs();
      pn.outputs = pn.node->outputs();
    } catch (const std::exception& e) {
      problems_.push_back(where(*plugin) + ": " + pctx + ": failed to declare its ports: " + e.what());
      return;
    }
    invalid_names_.erase(pn.name);
    by_name_[pn.name] = spec_.nodes.size();
    spec_.nodes.push_back(std::move(pn));
    input_nodes_.push_back(n.find("inputs"));
    feedback_nodes_.push_back(n.find("feedback"));
  }

  // The inputs of node c, each bound to a producer's output by port name or by kind.
  void connectInputs(std::size_t c) {
    PipelineNode& consumer = spec_.nodes[c];
    const std::string ctx = "node '" + consumer.name + "' (" + consumer.plugin + ")";
    std::vector<bool> bound(consumer.inputs.size(), false);
    bool depends_on_invalid = false;
    // (reference text, target port name or "" to bind by kind, location)
    for (const auto& [ref, target, loc] : inputRefs(input_nodes_[c], "inputs", ctx))
      connect(c, ref, target, loc, bound, depends_on_invalid, false);
    // Feedback: a later node's output delivered back (e.g. the pose graph's current estimate to a
    // loop detector); bound like an input, left out of the node order, so it may close a cycle.
    for (const auto& [ref, target, loc] : inputRefs(feedback_nodes_[c], "feedback", ctx))
      connect(c, ref, target, loc, bound, depends_on_invalid, true);
    for (std::size_t i = 0; i < consumer.inputs.size() && !depends_on_invalid; ++i) {
      if (bound[i] || consumer.inputs[i].optional) continue;
      std::vector<std::string> producers;
      for (const auto& p : spec_.nodes)
        for (const auto& o : p.outputs)
          if (o.kind == consumer.inputs[i].kind && p.name != consumer.name) producers.push_back(p.name + "." + o.name);
      problems_.push_back(consumer.loc.str() + ": " + ctx + ": input '" + consumer.inputs[i].name + "' (" +
                          toString(consumer.inputs[i].kind) +
                          ") has no producer; outputs of that kind: " + joinQuoted(producers));
    }
  }

  // The references of an 'inputs' or 'feedback' entry: a list of 'node.port', a map from input
  // port name to 'node.port', or one 'node.port'.
  std::vector<InputRef> inputRefs(const ConfigNode* in, const char* key, const std::string& ctx) {
    std::vector<InputRef> refs;
    if (!in) return refs;
    if (in->isSequence()) {
      for (const auto& r : in->items)
        if (r.isScalar())
          refs.emplace_back(r.scalar, "", &r);
        else
          problems_.push_back(where(r) + ": " + ctx + ": each of '" + key + "' is 'node.port', found " + r.typeName());
    } else if (in->isMap()) {
      for (const auto& [port, r] : in->entries)
        if (r.isScalar())
          refs.emplace_back(r.scalar, port, &r);
        else
          problems_.push_back(where(r) + ": " + ctx + ": input '" + port + "' must be 'node.port'");
    } else if (in->isScalar()) {
      refs.emplace_back(in->scalar, "", in);
    } else {
      problems_.push_back(where(*in) + ": " + ctx + ": '" + key + "' must be a list of 'node.port'");
    }
    return refs;
  }

  // One input reference of node c.
  void connect(std::size_t c, const std::string& ref, const std::string& target, const ConfigNode* loc,
               std::vector<bool>& bound, bool& depends_on_invalid, bool feedback) {
    PipelineNode& consumer = spec_.nodes[c];
    const std::string ctx = "node '" + consumer.name + "' (" + consumer.plugin + ")";
    const auto [pname, port] = splitRef(ref);
    auto pit = by_name_.find(pname);
    if (pit == by_name_.end() && invalid_names_.count(pname)) {
      depends_on_invalid = true;  // its own problem is already reported
      return;
    }
    if (pit == by_name_.end()) {
      problems_.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "': no node named '" + pname + "';" +
                          didYouMean(pname, all_names_) + " nodes are: " + joinQuoted(all_names_));
      return;
    }
    const PipelineNode& producer = spec_.nodes[pit->second];
    std::size_t out_index = producer.outputs.size();
    if (port.empty()) {
      if (producer.outputs.size() == 1)
        out_index = 0;
      else {
        problems_.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "': node '" + pname + "' has " +
                            std::to_string(producer.outputs.size()) + " outputs, name one as '" + pname +
                            ".<port>': " + portList(producer.outputs));
        return;
      }
    } else {
      for (std::size_t o = 0; o < producer.outputs.size(); ++o)
        if (producer.outputs[o].name == port) out_index = o;
      if (out_index == producer.outputs.size()) {
        std::vector<std::string> names;
        for (const auto& o : producer.outputs) names.push_back(o.name);
        problems_.push_back(where(*loc) + ": " + ctx + ": input '" + ref + "': node '" + pname + "' (" +
                            producer.plugin + ") has no output '" + port + "';" + didYouMean(port, names) +
                            " its outputs are: " + portList(producer.outputs));
        return;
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
        problems_.push_back(where(*loc) + ": " + ctx + ": has no input '" + target + "';" + didYouMean(target, names) +
                            " its inputs are: " + portList(consumer.inputs));
        return;
      }
      if (consumer.inputs[in_index].kind != out.kind) {
        problems_.push_back(where(*loc) + ": " + ctx + ": input '" + target + "' expects " +
                            toString(consumer.inputs[in_index].kind) + ", but '" + ref + "' produces " +
                            toString(out.kind));
        return;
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
        problems_.push_back(
            where(*loc) + ": " + ctx + ": input '" + ref + "' produces " + toString(out.kind) +
            (any_kind ? ", but every input of that kind is already connected" : ", which this node does not accept") +
            "; its inputs are: " + portList(consumer.inputs));
        return;
      }
    }
    if (bound[in_index] && !consumer.inputs[in_index].many) {
      problems_.push_back(where(*loc) + ": " + ctx + ": input '" + consumer.inputs[in_index].name +
                          "' is connected twice");
      return;
    }
    if (feedback && pit->second == c) {
      problems_.push_back(where(*loc) + ": " + ctx + ": feedback '" + ref + "' is the node's own output");
      return;
    }
    bound[in_index] = true;
    spec_.edges.push_back({pit->second, out_index, c, in_index, feedback});
  }

  void orderNodes() {
    if (problems_.empty()) {
      const std::size_t n = spec_.nodes.size();
      std::vector<std::size_t> indegree(n, 0);
      for (const auto& e : spec_.edges)
        if (!e.feedback) ++indegree[e.consumer];
      std::vector<std::size_t> order;
      std::vector<bool> done(n, false);
      while (order.size() < n) {
        std::size_t pick = n;
        for (std::size_t i = 0; i < n && pick == n; ++i)  // lowest file position first: deterministic
          if (!done[i] && indegree[i] == 0) pick = i;
        if (pick == n) break;
        done[pick] = true;
        order.push_back(pick);
        for (const auto& e : spec_.edges)
          if (e.producer == pick && !e.feedback) --indegree[e.consumer];
      }
      if (order.size() < n) {
        std::vector<std::string> cyc;
        for (std::size_t i = 0; i < n; ++i)
          if (!done[i]) cyc.push_back(spec_.nodes[i].name);
        problems_.push_back(file_ + ": the graph has a cycle through the nodes " + joinQuoted(cyc) +
                            "; a node cannot consume its own output, directly or through others (unless it is "
                            "declared as 'feedback')");
      } else {
        std::vector<std::size_t> position(n);
        for (std::size_t i = 0; i < n; ++i) position[order[i]] = i;
        std::vector<PipelineNode> sorted;
        for (std::size_t i : order) sorted.push_back(std::move(spec_.nodes[i]));
        spec_.nodes = std::move(sorted);
        for (auto& e : spec_.edges) {
          e.producer = position[e.producer];
          e.consumer = position[e.consumer];
        }
        std::sort(spec_.edges.begin(), spec_.edges.end(), [](const PipelineEdge& a, const PipelineEdge& b) {
          return std::tie(a.producer, a.output, a.consumer, a.input) <
                 std::tie(b.producer, b.output, b.consumer, b.input);
        });
      }
    }
  }

  const ConfigNode& root_;
  const std::string file_;
  PluginRegistry& registry_;
  PipelineSpec spec_;
  std::vector<std::string> problems_;
  std::map<std::string, std::size_t> by_name_;
  std::set<std::string> invalid_names_;  // nodes already reported: edges to them are not reported again
  std::vector<const ConfigNode*> input_nodes_;
  std::vector<const ConfigNode*> feedback_nodes_;
  std::vector<std::string> all_names_;
};

}  // namespace

PipelineSpec buildPipeline(const ConfigNode& root, const std::string& config_path, PluginRegistry& registry) {
  return PipelineBuilder(root, config_path, registry).build();
}

}  // namespace rslam
