// One declaration per parameter: a binding of key, options member, unit, description and range
// builds the plugin's schema (the default is the member's value in a default-constructed options
// struct) and reads a validated Params into the options — so a default is written once, in the
// struct, and a key cannot be declared and then forgotten in configure().
//
//   struct MyOptions { double max_range_m = 80.0; double fov_rad = degToRad(60.0); Mode mode = Mode::A; };
//   ParamBinding<MyOptions> b;
//   b.add("max_range_m", [](auto& o) -> auto& { return o.max_range_m; }, "m", "Farther points are ignored.").min(0.0);
//   b.addAngle("fov_deg", [](auto& o) -> auto& { return o.fov_rad; }, "Field of view.").range(0.0, 360.0);
//   b.addChoice("mode", [](auto& o) -> auto& { return o.mode; }, {{"a", Mode::A}, {"b", Mode::B}}, "Which mode.");
//   b.addComponent("registration", [](auto& o) -> auto& { return o.registration; }, Role::Registration, "Which.");
//   b.declare(schema);              // in schema(): defaults from MyOptions{}
//   b.readInto(params, options_);   // in configure(); then ctx.create<Registration>(o.registration.plugin, ...)
//
// `Options` may be the plugin class itself (bind its members from inside a member function, which
// has access to them; defaults then come from a default-constructed plugin).
// The accessors take the options by reference and return the member by reference, so nested
// structs (o.ego.min_power_db) bind the same way. Angles are declared in degrees (key ending in
// _deg) and held in radians; choices map strings to enum values. Components (other plugins a
// node creates, ParamSchema::addComponent) bind to a ComponentRef member, component lists to a
// std::vector<ComponentRef>; the default is the plugin name(s) of the default-constructed member.
#pragma once
#include <cmath>
#include <deque>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rslam/geometry.hpp"
#include "rslam/params.hpp"

namespace rslam {

template <typename Options>
class ParamBinding {
 public:
  // Range and choices, applied to the schema entry when it is declared.
  class Entry {
   public:
    Entry& range(double lo, double hi) {
      min_ = lo;
      max_ = hi;
      return *this;
    }
    Entry& min(double lo) {
      min_ = lo;
      return *this;
    }
    Entry& max(double hi) {
      max_ = hi;
      return *this;
    }

   private:
    friend class ParamBinding;
    std::function<void(ParamSchema&, const Options&, const Entry&)> declare_;
    std::function<void(const Params&, Options&)> read_;
    std::vector<std::string> choices_;
    std::optional<double> min_, max_;
  };

  // T: bool, int, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>.
  template <typename Get>
  Entry& add(std::string key, Get get, std::string unit, std::string description) {
    Entry& e = push();
    e.declare_ = [key, get, unit, description](ParamSchema& s, const Options& d, const Entry& self) {
      finish(s.add(key, get(d), unit, description), self);
    };
    e.read_ = [key, get](const Params& p, Options& o) {
      auto& member = get(o);
      member = p.get<std::decay_t<decltype(member)>>(key);
    };
    return e;
  }
  // An angle: the key in degrees (its name should end in _deg; `unit` may say e.g. deg/sqrt(s)),
  // the member in radians.
  template <typename Get>
  Entry& addAngle(std::string key, Get get, std::string description, std::string unit = "deg") {
    Entry& e = push();
    e.declare_ = [key, get, description, unit](ParamSchema& s, const Options& d, const Entry& self) {
      // Rounded to 1e-9 deg so that a default written as degToRad(56.5) is declared as 56.5 and
      // reads back as the same double.
      const double deg = std::round(radToDeg(get(d)) * 1e9) / 1e9;
      finish(s.add(key, deg, unit, description), self);
    };
    e.read_ = [key, get](const Params& p, Options& o) { get(o) = p.getAngleRad(key); };
    return e;
  }
  // A string parameter with a fixed set of values, each mapped to an enum (or any) value.
  template <typename Get, typename E>
  Entry& addChoice(std::string key, Get get, std::vector<std::pair<std::string, E>> choices, std::string description) {
    Entry& e = push();
    for (const auto& c : choices) e.choices_.push_back(c.first);
    e.declare_ = [key, get, choices, description](ParamSchema& s, const Options& d, const Entry& self) {
      const E value = get(d);
      std::string name;
      for (const auto& c : choices)
        if (c.second == value) name = c.first;
      finish(s.add(key, name, "", description), self);
    };
    e.read_ = [key, get, choices](const Params& p, Options& o) {
      const std::string text = p.getString(key);
      for (const auto& c : choices)
        if (c.first == text) {
          get(o) = c.second;
          return;
        }
      std::string names;
      for (const auto& c : choices) names += (names.empty() ? "" : ", ") + c.first;
      throw std::invalid_argument(key + ": '" + text + "' is not one of the declared choices (" + names + ")");
    };
    return e;
  }

  // A component: the member is a ComponentRef whose default plugin ("" = none configured) is its
  // value in the default-constructed options; readInto() sets it to the configured plugin and
  // parameters, for the owner to create in configure().
  template <typename Get>
  Entry& addComponent(std::string key, Get get, Role role, std::string description) {
    Entry& e = push();
    e.declare_ = [key, get, role, description](ParamSchema& s, const Options& d, const Entry& self) {
      finish(s.addComponent(key, role, defaultPlugin(key, get(d)), description), self);
    };
    e.read_ = [key, get](const Params& p, Options& o) { get(o) = p.getComponent(key); };
    return e;
  }
  // A list of components: the member is a std::vector<ComponentRef>, its default plugins those of
  // the default-constructed options.
  template <typename Get>
  Entry& addComponentList(std::string key, Get get, Role role, std::string description) {
    Entry& e = push();
    e.declare_ = [key, get, role, description](ParamSchema& s, const Options& d, const Entry& self) {
      std::vector<std::string> plugins;
      for (const ComponentRef& c : get(d)) plugins.push_back(defaultPlugin(key, c));
      finish(s.addComponentList(key, role, plugins, description), self);
    };
    e.read_ = [key, get](const Params& p, Options& o) { get(o) = p.getComponents(key); };
    return e;
  }

  // Declares every bound parameter, in binding order, defaults from `defaults`.
  void declare(ParamSchema& schema, const Options& defaults = Options{}) const {
    for (const auto& e : entries_) e.declare_(schema, defaults, e);
  }
  // Every bound key read into `target` (members not bound are left as they are).
  void readInto(const Params& params, Options& target) const {
    for (const auto& e : entries_) e.read_(params, target);
  }

 private:
  Entry& push() {
    entries_.emplace_back();
    return entries_.back();
  }
  // A schema default names a plugin only (its parameters are that plugin's own defaults), so a
  // default member with parameters would be dropped without a word: a programming error.
  static std::string defaultPlugin(const std::string& key, const ComponentRef& c) {
    if (!c.params_yaml.empty())
      throw std::logic_error("ParamBinding: the default of component '" + key + "' has parameters; only a plugin name");
    return c.plugin;
  }
  static void finish(ParamSchema::Entry entry, const Entry& self) {
    if (self.min_) entry.min(*self.min_);
    if (self.max_) entry.max(*self.max_);
    if (!self.choices_.empty()) entry.choices(self.choices_);
  }
  std::deque<Entry> entries_;  // declaration order = schema order; references stay valid
};

}  // namespace rslam
