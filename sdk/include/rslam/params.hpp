// Parameter schemas: the one place where a plugin declares each of its parameters (key, type,
// default, unit, description, valid range). The runtime checks every configured value against
// the schema before any plugin code runs, fills in defaults, and `rslam plugins describe` and the
// generated config reference print the same declarations.
#pragma once
#include "rslam/geometry.hpp"
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "rslam/role.hpp"

namespace rslam {

// Component / ComponentList: another plugin (e.g. the registration a loop-closure node uses),
// written in the config as its name or as {plugin: name, params: {...}}; the runtime checks the
// named plugin's role and its parameters against that plugin's schema, like a node's.
enum class ParamType { Bool, Int, Double, String, DoubleList, StringList, Component, ComponentList };

inline const char* toString(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::String:
      return "string";
    case ParamType::DoubleList:
      return "list<double>";
    case ParamType::StringList:
      return "list<string>";
    case ParamType::Component:
      return "component";
    case ParamType::ComponentList:
      return "list<component>";
  }
  return "?";
}

// A configured component: the plugin's name and its parameters as YAML text (already validated
// against the plugin's schema; pass both to Context::createPlugin).
struct ComponentRef {
  std::string plugin;
  std::string params_yaml;
  bool operator==(const ComponentRef& o) const { return plugin == o.plugin && params_yaml == o.params_yaml; }
};

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>,
                                ComponentRef, std::vector<ComponentRef>>;

inline std::string formatParamValue(const ParamValue& v) {
  std::ostringstream os;
  os.precision(10);
  if (auto b = std::get_if<bool>(&v))
    os << (*b ? "true" : "false");
  else if (auto i = std::get_if<std::int64_t>(&v))
    os << *i;
  else if (auto d = std::get_if<double>(&v))
    os << *d;
  else if (auto s = std::get_if<std::string>(&v))
    os << '"' << *s << '"';
  else if (auto dl = std::get_if<std::vector<double>>(&v)) {
    os << '[';
    for (std::size_t k = 0; k < dl->size(); ++k) os << (k ? ", " : "") << (*dl)[k];
    os << ']';
  } else if (auto sl = std::get_if<std::vector<std::string>>(&v)) {
    os << '[';
    for (std::size_t k = 0; k < sl->size(); ++k) os << (k ? ", " : "") << '"' << (*sl)[k] << '"';
    os << ']';
  } else if (auto c = std::get_if<ComponentRef>(&v)) {
    os << c->plugin;
  } else if (auto cl = std::get_if<std::vector<ComponentRef>>(&v)) {
    os << '[';
    for (std::size_t k = 0; k < cl->size(); ++k) os << (k ? ", " : "") << (*cl)[k].plugin;
    os << ']';
  }
  return os.str();
}

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::Double;
  ParamValue default_value;
  std::string unit;           // "m", "deg", "m/s", "" for unitless; "path": a file, resolved by the
                              // runtime against the folder of the config file that wrote the value
  std::string description;    // one sentence: what it does and why one would change it
  std::optional<double> min;  // inclusive bounds for Int/Double (and every DoubleList entry)
  std::optional<double> max;
  std::vector<std::string> choices;    // allowed values of a String parameter (empty: any)
  Role component_role = Role::Source;  // Component / ComponentList: the role the plugin must have
};

// Built fluently in a plugin's static schema() function:
//   ParamSchema s;
//   s.add("max_range_m", 80.0, "m", "Points farther than this are ignored.").range(1.0, 500.0);
class ParamSchema {
 public:
  class Entry {
   public:
    explicit Entry(ParamSpec& spec) : spec_(spec) {}
    Entry& range(double lo, double hi) {
      spec_.min = lo;
      spec_.max = hi;
      return *this;
    }
    Entry& min(double lo) {
      spec_.min = lo;
      return *this;
    }
    Entry& max(double hi) {
      spec_.max = hi;
      return *this;
    }
    Entry& choices(std::vector<std::string> c) {
      spec_.choices = std::move(c);
      return *this;
    }

   private:
    ParamSpec& spec_;
  };

  Entry add(std::string key, bool def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::Bool, def, std::move(unit), std::move(desc));
  }
  Entry add(std::string key, int def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::Int, static_cast<std::int64_t>(def), std::move(unit), std::move(desc));
  }
  Entry add(std::string key, std::int64_t def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::Int, def, std::move(unit), std::move(desc));
  }
  Entry add(std::string key, double def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::Double, def, std::move(unit), std::move(desc));
  }
  Entry add(std::string key, const char* def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::String, std::string(def), std::move(unit), std::move(desc));
  }
  Entry add(std::string key, std::string def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::String, std::move(def), std::move(unit), std::move(desc));
  }
  Entry add(std::string key, std::vector<double> def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::DoubleList, std::move(def), std::move(unit), std::move(desc));
  }
  Entry add(std::string key, std::vector<std::string> def, std::string unit, std::string desc) {
    return addSpec(std::move(key), ParamType::StringList, std::move(def), std::move(unit), std::move(desc));
  }

  // A component parameter: default plugin name ("" = none configured), the role it must have.
  Entry addComponent(std::string key, Role role, std::string default_plugin, std::string desc) {
    Entry e =
        addSpec(std::move(key), ParamType::Component, ComponentRef{std::move(default_plugin), ""}, "", std::move(desc));
    specs_.back().component_role = role;
    return e;
  }
  Entry addComponentList(std::string key, Role role, std::vector<std::string> default_plugins, std::string desc) {
    std::vector<ComponentRef> refs;
    for (auto& name : default_plugins) refs.push_back({std::move(name), ""});
    Entry e = addSpec(std::move(key), ParamType::ComponentList, std::move(refs), "", std::move(desc));
    specs_.back().component_role = role;
    return e;
  }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& key) const {
    for (const auto& s : specs_)
      if (s.key == key) return &s;
    return nullptr;
  }

 private:
  Entry addSpec(std::string key, ParamType type, ParamValue def, std::string unit, std::string desc) {
    for (const auto& s : specs_)
      if (s.key == key) throw std::logic_error("ParamSchema: parameter '" + key + "' declared twice");
    specs_.push_back(
        ParamSpec{std::move(key), type, std::move(def), std::move(unit), std::move(desc), {}, {}, {}, Role::Source});
    return Entry(specs_.back());
  }
  // std::vector would invalidate the Entry reference on growth; Entry is used immediately only.
  std::vector<ParamSpec> specs_;
};

// Validated parameter values of one plugin instance: every schema key is present (configured
// value or default) with the declared type, so get<T>() only fails on a programming error.
class Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, ParamValue> values) : values_(std::move(values)) {}

  template <typename T>
  T get(const std::string& key) const {
    auto it = values_.find(key);
    if (it == values_.end()) throw std::out_of_range("parameter '" + key + "' is not in the schema");
    if constexpr (std::is_same_v<T, int>) {
      return static_cast<int>(std::get<std::int64_t>(it->second));
    } else if constexpr (std::is_same_v<T, float>) {
      return static_cast<float>(std::get<double>(it->second));
    } else {
      const T* v = std::get_if<T>(&it->second);
      if (!v) throw std::logic_error("parameter '" + key + "' is not of the requested type");
      return *v;
    }
  }
  double getDouble(const std::string& key) const { return get<double>(key); }
  int getInt(const std::string& key) const { return get<int>(key); }
  bool getBool(const std::string& key) const { return get<bool>(key); }
  std::string getString(const std::string& key) const { return get<std::string>(key); }
  ComponentRef getComponent(const std::string& key) const { return get<ComponentRef>(key); }
  std::vector<ComponentRef> getComponents(const std::string& key) const { return get<std::vector<ComponentRef>>(key); }
  // Convenience for parameters declared with unit "deg": configs use degrees, code radians.
  double getAngleRad(const std::string& key) const { return degToRad(get<double>(key)); }

  bool has(const std::string& key) const { return values_.count(key) > 0; }
  const std::map<std::string, ParamValue>& values() const { return values_; }
  void set(const std::string& key, ParamValue v) { values_[key] = std::move(v); }

 private:
  std::map<std::string, ParamValue> values_;
};

}  // namespace rslam
