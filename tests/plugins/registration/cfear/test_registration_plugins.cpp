// Three plugins' libraries; kept with registration.cfear, the first of them.
// The built plugin libraries (registration.cfear, registration.pcl_gicp, features.kstrongest)
// load through the real registry, declare their schemas, and work behind the role interfaces.
#include <gtest/gtest.h>

#include "rslam/framework/registry.hpp"
#include <rslam/testing.hpp>
#include "rslam/testing/synthetic_surfaces.hpp"

using namespace rslam;
using namespace rslam::testing;

namespace {

template <typename T>
std::shared_ptr<T> make(PluginRegistry& reg, const std::string& name, Role role,
                        const std::map<std::string, ParamValue>& overrides = {}) {
  const auto& d = reg.find(name);
  EXPECT_EQ(d.role, role);
  auto plugin = std::dynamic_pointer_cast<T>(reg.create(name));
  if (!plugin) return nullptr;
  TestContext ctx;
  plugin->configure(paramsFrom(d.schema, overrides), ctx);
  return plugin;
}

TEST(RegistrationPlugins, CfearAlignsThroughTheRoleInterface) {
  PluginRegistry reg({RSLAM_PLUGIN_DIR});
  for (const char* key : {"dof", "cost", "loss", "association_radius_m", "first_association_radius_m",
                          "max_normal_angle_deg", "outer_iterations", "max_inner_iterations", "weighting"})
    EXPECT_NE(reg.find("registration.cfear").schema.find(key), nullptr) << key;
  auto cfear = make<Registration>(reg, "registration.cfear", Role::Registration);
  ASSERT_TRUE(cfear);
  const auto scene = streetScene2d();
  const Eigen::Isometry3d T_true = pose2(0.8, -0.5, 4.0);
  AlignmentInput target{sampleSurfaces2d(scene, Eigen::Isometry3d::Identity(), 1.5, 0.0, 1), nullptr};
  AlignmentInput source{sampleSurfaces2d(scene, T_true, 1.5, 0.55, 2), nullptr};
  const auto r = cfear->align(source, target, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(r.converged);
  EXPECT_LT(translationError(r.T_target_source, T_true), 0.02);

  auto cfear3 = make<Registration>(reg, "registration.cfear", Role::Registration,
                                   {{"dof", std::int64_t{3}}, {"cost", std::string("p2d")}});
  ASSERT_TRUE(cfear3);
  const Eigen::Isometry3d T3 = pose3(0.6, -0.4, 0.2, 2.0, -3.0, 5.0);
  AlignmentInput t3{sampleSurfaces3d(streetScene3d(), Eigen::Isometry3d::Identity(), 2.0, 0.0, 1), nullptr};
  AlignmentInput s3{sampleSurfaces3d(streetScene3d(), T3, 2.0, 0.0, 2), nullptr};
  const auto r3 = cfear3->align(s3, t3, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(r3.converged);
  EXPECT_LT(translationError(r3.T_target_source, T3), 0.02);
}

TEST(RegistrationPlugins, PclGicpNeedsCloudsAndAligns) {
  PluginRegistry reg({RSLAM_PLUGIN_DIR});
  auto gicp = make<Registration>(reg, "registration.pcl_gicp", Role::Registration);
  ASSERT_TRUE(gicp);
  EXPECT_THROW(gicp->align(AlignmentInput{}, AlignmentInput{}, Eigen::Isometry3d::Identity()), std::invalid_argument);
  // A structured cloud: the 3D scene's planes on a 0.5 m grid, moved by a small transform.
  auto cloudAt = [](const Eigen::Isometry3d& T_world_sensor) {
    auto c = std::make_shared<RadarCloud>();
    for (const auto& pl : streetScene3d())
      for (double a = 0.25; a < 1.0; a += 0.5 / pl.u.norm())
        for (double b = 0.25; b < 1.0; b += 0.5 / pl.v.norm())
          c->push_back((T_world_sensor.inverse() * (pl.origin + a * pl.u + b * pl.v)).cast<float>(), 0, 0);
    return std::shared_ptr<const RadarCloud>(c);
  };
  const Eigen::Isometry3d T_true = pose3(0.2, 0.1, 0.0, 0.0, 0.0, 2.0);
  const auto r = gicp->align(AlignmentInput{{}, cloudAt(T_true)},
                             AlignmentInput{{}, cloudAt(Eigen::Isometry3d::Identity())}, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(r.converged);
  EXPECT_LT(translationError(r.T_target_source, T_true), 0.05);
  EXPECT_GT(r.correspondences, 0);
}

TEST(RegistrationPlugins, KStrongestNodeFiltersPolarScans) {
  PluginRegistry reg({RSLAM_PLUGIN_DIR});
  auto node = make<Features>(reg, "features.kstrongest", Role::Features, {{"k", std::int64_t{2}}});
  ASSERT_TRUE(node);
  ASSERT_EQ(node->inputs().size(), 1u);
  EXPECT_EQ(node->inputs()[0].kind, DataKind::PolarScan);
  EXPECT_EQ(node->outputs()[0].kind, DataKind::RadarCloud);
  PolarScan s;
  s.stamp_ns = 5;
  s.range_resolution_m = 1.0;
  s.bins = 10;
  s.azimuth_rad = {0.0, 1.0, 2.0};
  s.power.assign(30, 100.0f);
  RecordingEmitter out;
  node->process(0, makeMessage(s.stamp_ns, s), out);
  ASSERT_EQ(out.emitted.size(), 1u);
  EXPECT_EQ(out.emitted[0].second.get<RadarCloud>()->size(), 6u);
}

}  // namespace
