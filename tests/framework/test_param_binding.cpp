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
