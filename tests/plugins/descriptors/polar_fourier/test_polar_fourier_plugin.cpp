// descriptor.polar_fourier, loaded the way the runtime loads it and used through rslam::Descriptor
// only: the distance is yaw invariant without a shift search, the yaw comes out below one sector
// with the SDK's sign convention (the same as ScanContext's), and different places are farther.
#include <gtest/gtest.h>
#include <rslam/sdk.hpp>

#include <boost/dll/shared_library.hpp>

#include <rslam/testing.hpp>
#include "rslam/testing/sc_world.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
namespace t = rslam::scancontext::testing;

struct Loaded {
  boost::dll::shared_library lib;
  std::unique_ptr<rslam::Plugin> plugin;
  rslam::Descriptor* descriptor = nullptr;
  ~Loaded() { plugin.reset(); }  // before the library unloads
};

std::unique_ptr<Loaded> load(const std::map<std::string, rslam::ParamValue>& overrides = {}) {
  auto l = std::make_unique<Loaded>();
  l->lib = boost::dll::shared_library(std::string(RSLAM_PLUGIN_DIR) + "/descriptor_polar_fourier.so",
                                      boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  const auto& info = l->lib.get_alias<const rslam::PluginInfo>("rslam_plugin_info");
  EXPECT_EQ(info.api_version, rslam::kApiVersion);
  EXPECT_STREQ(info.name, "descriptor.polar_fourier");
  EXPECT_EQ(info.role, static_cast<std::uint32_t>(rslam::Role::Descriptor));
  rslam::ParamSchema schema;
  info.schema(schema);
  rslam::testing::TestContext ctx;
  l->plugin.reset(info.create());
  l->plugin->configure(rslam::testing::paramsFrom(schema, overrides), ctx);
  l->descriptor = dynamic_cast<rslam::Descriptor*>(l->plugin.get());
  EXPECT_NE(l->descriptor, nullptr);
  return l;
}

}  // namespace

TEST(PolarFourierPlugin, YawInvariantDistanceAndSubSectorYaw) {
  const auto l = load();
  ASSERT_NE(l->descriptor, nullptr);
  const auto& d = *l->descriptor;
  const auto q = d.compute({t::keyframe(1, {0, 0, 0}, t::observe({0, 0, 0}))});
  EXPECT_EQ(q.cells.rows(), 40);
  EXPECT_EQ(q.cells.cols(), 120);
  EXPECT_EQ(q.key.size(), 40);
  EXPECT_EQ(q.keyframe_id, 1);
  // The same place seen with the vehicle turned by 0.6 rad (34.4°, not a multiple of the 3° sector).
  for (const double yaw : {0.6, -2.0, 3.0}) {
    const auto c = d.compute({t::keyframe(2, {0, 0, yaw}, t::observe({0, 0, yaw}))});
    const auto m = d.compare(q, c);
    EXPECT_LT(m.distance, 0.02) << yaw;
    // Yaw of T_candidate_query: the candidate is turned by +yaw, so query points appear at −yaw.
    double err = m.yaw_rad + yaw;
    err = std::atan2(std::sin(err), std::cos(err));
    EXPECT_LT(std::abs(err), 1.0 * kDeg) << "yaw " << yaw << " estimated " << m.yaw_rad;
    // The key is yaw invariant as well.
    EXPECT_LT((q.key - c.key).norm(), 0.05 * q.key.norm() + 1e-6);
  }
  // Another place 300 m away is farther than the turned copy of this one.
  const auto other = d.compute({t::keyframe(3, {300, 0, 0}, t::observe({300, 0, 0}))});
  EXPECT_GT(d.compare(q, other).distance, 0.05);
  // Without the prepared data (a PlaceDescriptor rebuilt from cells) the answer is the same.
  auto bare = other;
  bare.prepared.reset();
  EXPECT_NEAR(d.compare(q, bare).distance, d.compare(q, other).distance, 1e-6);
}

TEST(PolarFourierPlugin, ConfigurationErrorsNameTheLimit) {
  try {
    load({{"sectors", std::int64_t{20}}, {"harmonics", std::int64_t{16}}});
    FAIL() << "harmonics beyond sectors/2 + 1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sectors/2 + 1 = 11"), std::string::npos) << e.what();
  }
}
