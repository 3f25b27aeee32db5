#include "model_provenance.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cctype>
#include <sstream>

namespace fs = boost::filesystem;

namespace rslam::detail {
std::string yamlDoubleQuoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

namespace {

std::string valueText(const ParamValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) {
    std::ostringstream os;
    os.precision(10);
    os << *d;
    return os.str();
  }
  return formatParamValue(v);
}

// A scalar for a YAML flow map: plain when it cannot be misread there, double-quoted otherwise.
std::string scalar(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' || c == '-' || c == '+';
  }) && s[0] != '-';
  return plain ? s : yamlDoubleQuoted(s);
}

std::string flowMap(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string s = "{";
  for (std::size_t k = 0; k < entries.size(); ++k)
    s += (k ? ", " : "") + entries[k].first + ": " + scalar(entries[k].second);
  return s + "}";
}

std::string lookup(const std::vector<std::pair<std::string, std::string>>& entries, const std::string& key,
                   bool& found) {
  for (const auto& [k, v] : entries)
    if (k == key) {
      found = true;
      return v;
    }
  found = false;
  return "";
}

}  // namespace

DataDescription describeData(const PipelineSpec& spec, const std::string& node) {
  DataDescription d;
  std::size_t index = spec.nodes.size();
  for (std::size_t i = 0; i < spec.nodes.size(); ++i)
    if (node.empty() ? spec.nodes[i].descriptor->role == Role::Source : spec.nodes[i].name == node) {
      index = i;
      break;
    }
  if (index == spec.nodes.size()) return d;
  const PipelineNode& n = spec.nodes[index];
  d.node = n.name;
  if (n.params.has("seed")) d.seed = valueText(n.params.values().at("seed"));
  auto param = [&](const std::string& key) { return n.params.has(key) ? valueText(n.params.values().at(key)) : ""; };
  if (n.plugin == "source.sim") {
    // Which of the simulator's radars the pipeline reads: the 4D radar's profile and detection
    // model mean nothing to a spinning-radar pipeline, which reads only the polar port.
    bool reads_radar = false, reads_polar = false;
    for (const auto& e : spec.edges) {
      if (e.producer != index) continue;
      reads_radar = reads_radar || n.outputs[e.output].name == "radar";
      reads_polar = reads_polar || n.outputs[e.output].name == "polar";
    }
    const bool spinning = reads_polar && !reads_radar;
    d.entries = {{"source", "sim"}, {"world", param("world")}, {"radar", spinning ? "spinning" : "4d"}};
    if (!spinning) {
      d.entries.emplace_back("radar_profile", param("radar_profile"));
      d.entries.emplace_back("radar_detection_model", param("radar_detection_model"));
    }
    return d;
  }
  d.entries = {{"source", n.plugin}};
  for (const auto& s : n.descriptor->schema.specs())
    if (s.unit == "path" && !param(s.key).empty()) d.entries.emplace_back(s.key, param(s.key));
  return d;
}

std::string dataYaml(const DataDescription& data, const std::vector<std::string>& seeds) {
  std::string s = flowMap(data.entries);
  if (seeds.empty()) return s;
  s.pop_back();
  s += std::string(data.entries.empty() ? "" : ", ") + "seeds: [";
  for (std::size_t k = 0; k < seeds.size(); ++k) s += (k ? ", " : "") + scalar(seeds[k]);
  return s + "]}";
}

const std::vector<std::string>& comparedDataKeys() {
  static const std::vector<std::string> keys = {"source", "world", "radar", "radar_profile", "radar_detection_model"};
  return keys;
}

std::optional<DataMismatch> compareModelData(const std::string& path, const DataDescription& run) {
  boost::system::error_code ec;
  // A model is a small text file; anything large under a classifier's path parameter is not one.
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > (4u << 20) || ec) return std::nullopt;
  YAML::Node data;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap() || !root["training"] || !root["training"].IsMap()) return std::nullopt;
    data = root["training"]["data"];
  } catch (const YAML::Exception&) {
    return std::nullopt;  // the classifier that loaded it reports a malformed file itself
  }
  if (!data || !data.IsMap()) return std::nullopt;
  std::vector<std::pair<std::string, std::string>> trained, uses;
  DataMismatch m;
  for (const auto& key : comparedDataKeys()) {
    const YAML::Node v = data[key];
    if (!v || !v.IsScalar()) continue;
    bool found = false;
    const std::string here = lookup(run.entries, key, found);
    trained.emplace_back(key, v.Scalar());
    uses.emplace_back(key, found ? here : "(none)");
    if (!found || here != v.Scalar()) m.differ.push_back(key);
  }
  if (m.differ.empty()) return std::nullopt;
  m.trained_on = flowMap(trained);
  m.run_uses = flowMap(uses);
  if (std::find(m.differ.begin(), m.differ.end(), "source") != m.differ.end()) {
    // Another kind of source: its own description (plugin, file) says more than a row of "(none)".
    m.differ = {"source"};
    m.run_uses = flowMap(run.entries);
    bool found = false;
    m.other_source = lookup(run.entries, "source", found) != "sim";
  }
  return m;
}

}  // namespace rslam::detail
