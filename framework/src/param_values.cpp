// Parameter values from configuration: scalars parsed by linear scanners, checked against the
// schema (type, range, choices, components) and reported with file, line, node and key.
#include "param_values.hpp"

#include <boost/filesystem.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "rslam/framework/error.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/framework/text.hpp"

namespace fs = boost::filesystem;

namespace rslam {
namespace detail {

// Numbers and names from user input are checked by linear scanners, never std::regex: libstdc++'s
// regex recurses per character and a 100 000-digit number or a 50 000-character name overflowed
// the stack (issue #13).
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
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
  if (spec.min && spec.max)
    r = "[" + formatParamValue(*spec.min) + ", " + formatParamValue(*spec.max) + "]";
  else if (spec.min)
    r = ">= " + formatParamValue(*spec.min);
  else if (spec.max)
    r = "<= " + formatParamValue(*spec.max);
  return r;
}

bool checkRange(double v, const ParamSpec& spec) {
  return (!spec.min || v >= *spec.min) && (!spec.max || v <= *spec.max);
}

std::string convertComponent(const ConfigNode& n, const ParamSpec& spec, const std::string& where_prefix,
                             std::vector<std::string>& problems, PluginRegistry& registry, ComponentRef& out);

ConfigNode scalarNode(std::string text, bool quoted) {
  ConfigNode n;
  n.type = ConfigNode::Type::Scalar;
  n.scalar = std::move(text);
  n.quoted = quoted;
  return n;
}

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
        return "expected a finite number, found " + n.scalar +
               (std::isinf(d) && n.scalar[0] != '.' && n.scalar[1] != '.' ? " (too large for a double)" : "");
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
      if (k != "plugin" && k != "params") return "unknown key '" + k + "' in a component (valid: 'plugin', 'params')";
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
    return "plugin '" + out.plugin + "' " + d->version + " is a " + toString(d->role) +
           " plugin, expected one of role '" + toString(spec.component_role) + "'";
  const Params validated = validateParams(
      params, d->schema, where_prefix + ": parameter '" + spec.key + "' (" + out.plugin + ")", problems, registry);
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

}  // namespace detail

using namespace detail;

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

}  // namespace rslam
