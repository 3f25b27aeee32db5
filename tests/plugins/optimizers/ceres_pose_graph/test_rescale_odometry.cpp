// optimizer.ceres_pose_graph loaded like the runtime does (dlopen + the exported PluginInfo):
// rescale_odometry re-integrates the odometry edges with the newest keyframe's velocity scale.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rslam/plugin.hpp"
#include "rslam/testing/loaded_plugin.hpp"
#include "rslam/testing/null_context.hpp"

namespace {

class PoseEmitter : public rslam::Emitter {
 public:
  void emit(std::size_t port, rslam::Message msg) override {
    if (port == 0) x_by_stamp[msg.stamp_ns] = msg.get<rslam::PoseEstimate>()->T_world_base.translation().x();
  }
  std::map<rslam::StampNs, double> x_by_stamp;
};

// The odometry drove +x: 10 m with its scale estimate at 1.25 (the motion as measured was 12.5 m),
// then 10 m with it settled at 1. No loops: the result is the odometry, rescaled or not.
std::map<rslam::StampNs, double> optimise(bool rescale) {
  const rslam::testing::LoadedPlugin lib("optimizer_ceres_pose_graph.so");
  EXPECT_TRUE(lib.ok()) << lib.error();
  if (!lib.ok()) return {};
  EXPECT_NE(lib.schema().find("rescale_odometry"), nullptr);
  PoseEmitter em;
  {
    std::unique_ptr<rslam::Plugin> plugin = lib.create();
    auto* node = dynamic_cast<rslam::Node*>(plugin.get());
    EXPECT_NE(node, nullptr);
    rslam::Params p = lib.defaults();
    p.set("rescale_odometry", rescale);
    rslam::testing::NullContext ctx("slam");
    node->configure(p, ctx);
    const double xs[] = {0.0, 10.0, 20.0}, scales[] = {1.25, 1.25, 1.0};
    for (int i = 0; i < 3; ++i) {
      rslam::Keyframe kf;
      kf.id = i;
      kf.stamp_ns = 1000 * (i + 1);
      kf.T_world_base.translation().x() = xs[i];
      if (i > 0) kf.T_prev_this.translation().x() = xs[i] - xs[i - 1];
      kf.velocity_scale = scales[i];
      node->process(0, rslam::makeMessage(kf.stamp_ns, kf), em);
    }
    node->finish(em);
  }
  return em.x_by_stamp;
}

TEST(PoseGraphRescaleOdometry, EdgesTakeTheNewestScale) {
  const auto off = optimise(false);
  ASSERT_EQ(off.size(), 3u);
  EXPECT_NEAR(off.at(2000), 10.0, 1e-6);
  EXPECT_NEAR(off.at(3000), 20.0, 1e-6);
  const auto on = optimise(true);
  ASSERT_EQ(on.size(), 3u);
  EXPECT_NEAR(on.at(1000), 0.0, 1e-9);
  EXPECT_NEAR(on.at(2000), 12.5, 1e-6);
  EXPECT_NEAR(on.at(3000), 22.5, 1e-6);
}

}  // namespace
