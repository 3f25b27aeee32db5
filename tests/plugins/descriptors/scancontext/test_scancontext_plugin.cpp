// The built descriptor.scancontext library, loaded the way the runtime loads it (Boost.DLL alias),
// configured with its schema defaults and used through the rslam::Descriptor interface only.
#include <gtest/gtest.h>
#include <rslam/sdk.hpp>

#include <boost/dll/shared_library.hpp>

#include "rslam/testing/null_context.hpp"
#include "rslam/testing/sc_world.hpp"

using rslam::testing::NullContext;

TEST(ScanContextPlugin, LoadsConfiguresAndMatches) {
  boost::dll::shared_library lib(std::string(RSLAM_PLUGIN_DIR) + "/descriptor_scancontext.so",
                                 boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  const auto& info = lib.get_alias<const rslam::PluginInfo>("rslam_plugin_info");
  EXPECT_EQ(info.api_version, rslam::kApiVersion);
  EXPECT_STREQ(info.name, "descriptor.scancontext");
  EXPECT_EQ(info.role, static_cast<std::uint32_t>(rslam::Role::Descriptor));
  rslam::ParamSchema schema;
  info.schema(schema);
  ASSERT_NE(schema.find("encoding"), nullptr);
  ASSERT_NE(schema.find("empty_value"), nullptr);
  rslam::Params params;
  for (const auto& s : schema.specs()) params.set(s.key, s.default_value);
  params.set("exhaustive", true);

  std::unique_ptr<rslam::Plugin> plugin(info.create());
  NullContext ctx;
  plugin->configure(params, ctx);
  auto* descriptor = dynamic_cast<rslam::Descriptor*>(plugin.get());
  ASSERT_NE(descriptor, nullptr);

  namespace t = rslam::scancontext::testing;
  const auto q = descriptor->compute({t::keyframe(1, {0, 0, 0}, t::observe({0, 0, 0}))});
  const auto c = descriptor->compute({t::keyframe(2, {0, 0, 0.6}, t::observe({0, 0, 0.6}))});
  EXPECT_EQ(q.cells.rows(), 40);
  EXPECT_EQ(q.cells.cols(), 120);
  EXPECT_EQ(q.key.size(), 40);
  EXPECT_EQ(c.keyframe_id, 2);
  const auto m = descriptor->compare(q, c);
  EXPECT_LT(m.distance, 0.2);
  EXPECT_NEAR(m.yaw_rad, -0.6, 3.0 * 3.14159265358979 / 180.0);  // yaw of T_candidate_query
  plugin.reset();                                                // before the library unloads
}
