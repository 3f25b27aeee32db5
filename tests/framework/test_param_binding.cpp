// rslam/param_binding.hpp: one binding declares the schema (defaults from the options struct,
// units, ranges, choices) and reads validated Params back into the struct, nested members,
// angles in degrees and enum choices included.
#include <gtest/gtest.h>
#include <rslam/param_binding.hpp>

namespace {

enum class Mode { Fast, Exact };
struct Inner {
  int count = 7;
};
struct Options {
  double max_range_m = 80.0;
  double fov_rad = rslam::degToRad(56.5);
  bool enabled = true;
  std::string frame = "base_link";
  Mode mode = Mode::Exact;
  Inner inner;
};

rslam::ParamBinding<Options> binding() {
  rslam::ParamBinding<Options> b;
  b.add(
       "max_range_m", [](auto& o) -> auto& { return o.max_range_m; }, "m", "Farther points are ignored.")
      .range(0.1, 500.0);
  b.addAngle(
       "fov_deg", [](auto& o) -> auto& { return o.fov_rad; }, "Field of view.")
      .range(0.0, 360.0);
  b.add(
      "enabled", [](auto& o) -> auto& { return o.enabled; }, "", "On or off.");
  b.add(
      "frame", [](auto& o) -> auto& { return o.frame; }, "", "frame_id.");
  b.addChoice(
      "mode", [](auto& o) -> auto& { return o.mode; },
      std::vector<std::pair<std::string, Mode>>{{"fast", Mode::Fast}, {"exact", Mode::Exact}}, "How.");
  b.add(
       "count", [](auto& o) -> auto& { return o.inner.count; }, "", "Nested member.")
      .min(1);
  return b;
}

}  // namespace

TEST(ParamBinding, DeclaresTheSchemaFromTheStructsDefaults) {
  rslam::ParamSchema s;
  binding().declare(s);
  ASSERT_EQ(s.specs().size(), 6u);
  EXPECT_EQ(s.specs()[0].key, "max_range_m");  // binding order
  EXPECT_EQ(std::get<double>(s.find("max_range_m")->default_value), 80.0);
  EXPECT_EQ(s.find("max_range_m")->unit, "m");
  EXPECT_EQ(*s.find("max_range_m")->max, 500.0);
  EXPECT_EQ(std::get<double>(s.find("fov_deg")->default_value), 56.5);  // radians declared in degrees
  EXPECT_EQ(s.find("fov_deg")->unit, "deg");
  EXPECT_EQ(std::get<std::string>(s.find("mode")->default_value), "exact");
  EXPECT_EQ(s.find("mode")->choices, (std::vector<std::string>{"fast", "exact"}));
  EXPECT_EQ(std::get<std::int64_t>(s.find("count")->default_value), 7);
}

TEST(ParamBinding, ReadsEveryKeyBackIntoTheStruct) {
  rslam::ParamSchema s;
  binding().declare(s);
  rslam::Params p;
  for (const auto& spec : s.specs()) p.set(spec.key, spec.default_value);
  Options defaults_back;
  defaults_back.max_range_m = -1.0;
  binding().readInto(p, defaults_back);
  EXPECT_EQ(defaults_back.max_range_m, 80.0);
  EXPECT_EQ(defaults_back.fov_rad, rslam::degToRad(56.5));  // bit for bit
  p.set("max_range_m", 12.5);
  p.set("fov_deg", 90.0);
  p.set("enabled", false);
  p.set("frame", std::string("radar"));
  p.set("mode", std::string("fast"));
  p.set("count", std::int64_t{3});
  Options o;
  binding().readInto(p, o);
  EXPECT_EQ(o.max_range_m, 12.5);
  EXPECT_DOUBLE_EQ(o.fov_rad, rslam::kPi / 2);
  EXPECT_FALSE(o.enabled);
  EXPECT_EQ(o.frame, "radar");
  EXPECT_EQ(o.mode, Mode::Fast);
  EXPECT_EQ(o.inner.count, 3);
  p.set("mode", std::string("other"));
  EXPECT_THROW(binding().readInto(p, o), std::invalid_argument);
}

namespace {

// A node's components, as loop.tbv and train.alignment hold them.
struct Components {
  rslam::ComponentRef registration{"registration.cfear", ""};
  rslam::ComponentRef verifier;  // none by default
  std::vector<rslam::ComponentRef> quality = {rslam::ComponentRef{"quality.cfear", ""},
                                              rslam::ComponentRef{"quality.coral", ""}};
};

rslam::ParamBinding<Components> componentBinding() {
  rslam::ParamBinding<Components> b;
  b.addComponent(
      "registration", [](auto& o) -> auto& { return o.registration; }, rslam::Role::Registration, "Registers.");
  b.addComponent(
      "verifier", [](auto& o) -> auto& { return o.verifier; }, rslam::Role::Classifier, "Verifies.");
  b.addComponentList(
      "quality", [](auto& o) -> auto& { return o.quality; }, rslam::Role::Quality, "Measures.");
  return b;
}

}  // namespace

// The bound declaration must give the schema the hand-written one gives (the config reference and
// validation read it), with the defaults taken from the struct.
TEST(ParamBinding, DeclaresComponentsAsParamSchemaAddComponentDoes) {
  rslam::ParamSchema bound;
  componentBinding().declare(bound);
  rslam::ParamSchema hand;
  hand.addComponent("registration", rslam::Role::Registration, "registration.cfear", "Registers.");
  hand.addComponent("verifier", rslam::Role::Classifier, "", "Verifies.");
  hand.addComponentList("quality", rslam::Role::Quality, {"quality.cfear", "quality.coral"}, "Measures.");
  ASSERT_EQ(bound.specs().size(), hand.specs().size());
  for (std::size_t k = 0; k < hand.specs().size(); ++k) {
    const rslam::ParamSpec& b = bound.specs()[k];
    const rslam::ParamSpec& h = hand.specs()[k];
    EXPECT_EQ(b.key, h.key);
    EXPECT_EQ(b.type, h.type) << h.key;
    EXPECT_EQ(b.default_value, h.default_value) << h.key;
    EXPECT_EQ(b.unit, h.unit) << h.key;
    EXPECT_EQ(b.description, h.description) << h.key;
    EXPECT_EQ(b.component_role, h.component_role) << h.key;
  }
  EXPECT_EQ(bound.find("quality")->type, rslam::ParamType::ComponentList);
}

TEST(ParamBinding, ReadsComponentsIntoTheirMembers) {
  rslam::Params p;
  p.set("registration", rslam::ComponentRef{"registration.other", "dof: 3\n"});
  p.set("verifier", rslam::ComponentRef{"classifier.logistic_regression", "model: m.txt\n"});
  p.set("quality", std::vector<rslam::ComponentRef>{rslam::ComponentRef{"quality.coral", "min_overlap: 0.2\n"}});
  Components o;
  componentBinding().readInto(p, o);
  EXPECT_EQ(o.registration, (rslam::ComponentRef{"registration.other", "dof: 3\n"}));
  EXPECT_EQ(o.verifier, (rslam::ComponentRef{"classifier.logistic_regression", "model: m.txt\n"}));
  ASSERT_EQ(o.quality.size(), 1u);
  EXPECT_EQ(o.quality[0], (rslam::ComponentRef{"quality.coral", "min_overlap: 0.2\n"}));
}

// A schema default is a plugin name only: parameters in the default member would be lost.
TEST(ParamBinding, RejectsAComponentDefaultWithParameters) {
  Components with_params;
  with_params.registration.params_yaml = "dof: 3\n";
  rslam::ParamSchema s;
  EXPECT_THROW(componentBinding().declare(s, with_params), std::logic_error);
}
