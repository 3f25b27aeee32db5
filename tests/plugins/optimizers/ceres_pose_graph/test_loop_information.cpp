// optimizer.ceres_pose_graph loaded like the runtime does (dlopen + the exported PluginInfo): how a
// loop edge is weighted (loop_information). A tunnel's loop: the registration observed the lateral
// offset and the rotations but not the position along the axis (x), where the edge rests on a
// prior that is 1 m off. TBV's isotropic weight believes that metre; the measured information and
// TBV's weight restricted to the observed directions do not, and all three believe the lateral 0.5 m.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rslam/plugin.hpp"
#include "rslam/testing/loaded_plugin.hpp"
#include "rslam/testing/null_context.hpp"

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

class PoseEmitter : public rslam::Emitter {
 public:
  void emit(std::size_t port, rslam::Message msg) override {
    if (port == 0) pose_by_stamp[msg.stamp_ns] = msg.get<rslam::PoseEstimate>()->T_world_base.translation();
  }
  std::map<rslam::StampNs, Eigen::Vector3d> pose_by_stamp;
};

// Keyframes 0, 1, 2 10 m apart along x by odometry; a loop 2 -> 0 says keyframe 0 is 21 m behind and
// 0.5 m to the left of 2 (x: the prior; y: measured). Its measured information holds nothing along x.
// Returns keyframe 2's optimised position.
Eigen::Vector3d optimise(const std::string& loop_information) {
  const rslam::testing::LoadedPlugin lib("optimizer_ceres_pose_graph.so");
  EXPECT_TRUE(lib.ok()) << lib.error();
  if (!lib.ok()) return Eigen::Vector3d::Constant(std::nan(""));
  PoseEmitter em;
  {
    std::unique_ptr<rslam::Plugin> plugin = lib.create();
    auto* node = dynamic_cast<rslam::Node*>(plugin.get());
    EXPECT_NE(node, nullptr);
    rslam::Params p = lib.defaults();
    p.set("loop_information", loop_information);
    // Loops as strong as the odometry and no robust loss, so that what each weight believes shows
    // in full (the measured information is 1e4 per metre here: scaled to the odometry's 100).
    p.set("loop_information_scale", loop_information == "measured" ? 1e-2 : 1.0);
    p.set("loop_loss", std::string("none"));
    // Stiff odometry rotations: the lateral pull moves the keyframe, not the heading of the chain.
    p.set("odometry_information", std::vector<double>{100, 100, 100, 1e6, 1e6, 1e6});
    rslam::testing::NullContext ctx("graph");
    node->configure(p, ctx);
    for (int i = 0; i < 3; ++i) {
      rslam::Keyframe kf;
      kf.id = i;
      kf.stamp_ns = 1000 * (i + 1);
      kf.T_world_base.translation().x() = 10.0 * i;
      if (i > 0) kf.T_prev_this.translation().x() = 10.0;
      if (i == 2) {
        rslam::LoopConstraint l;
        l.from_id = 2;
        l.to_id = 0;
        l.stamp_ns = kf.stamp_ns;
        l.T_from_to.translation() = Eigen::Vector3d(-21.0, 0.5, 0.0);
        l.information = Mat6::Identity() * 1e4;
        l.information(0, 0) = 0.0;  // along the axis: projected out by the registration
        l.probability = 0.99;
        node->process(1, rslam::makeMessage(kf.stamp_ns, l), em);
      }
      node->process(0, rslam::makeMessage(kf.stamp_ns, kf), em);
    }
    node->finish(em);
  }
  EXPECT_EQ(em.pose_by_stamp.count(3000), 1u);
  return em.pose_by_stamp.count(3000) ? em.pose_by_stamp.at(3000) : Eigen::Vector3d::Constant(std::nan(""));
}

TEST(PoseGraphLoopInformation, OnlyTheIsotropicWeightBelievesThePriorAlongTheAxis) {
  const Eigen::Vector3d tbv = optimise("scaled_odometry");
  const Eigen::Vector3d measured = optimise("measured");
  const Eigen::Vector3d observed = optimise("scaled_odometry_observed");
  // The odometry's two edges (information 50 in series) against the loop's 100: the loop gets two
  // thirds of the way in whichever direction it holds information.
  EXPECT_NEAR(tbv.x(), 20.0 + 2.0 / 3.0, 0.05);
  EXPECT_NEAR(measured.x(), 20.0, 1e-2);
  EXPECT_NEAR(observed.x(), 20.0, 1e-2);
  // Keyframe 0 0.5 m to the left of 2 puts 2 to the right of 0: two thirds of -0.5 m.
  for (const Eigen::Vector3d& v : {tbv, measured, observed}) EXPECT_NEAR(v.y(), -1.0 / 3.0, 0.02);
  // Restricted to the observed directions, TBV's weight is TBV's there.
  EXPECT_NEAR(observed.y(), tbv.y(), 1e-3);
}

TEST(PoseGraphLoopInformation, UnknownChoiceIsRejected) {
  const rslam::testing::LoadedPlugin lib("optimizer_ceres_pose_graph.so");
  ASSERT_TRUE(lib.ok()) << lib.error();
  std::unique_ptr<rslam::Plugin> plugin = lib.create();
  auto* node = dynamic_cast<rslam::Node*>(plugin.get());
  ASSERT_NE(node, nullptr);
  rslam::Params p = lib.defaults();
  p.set("loop_information", std::string("observed"));
  rslam::testing::NullContext ctx("graph");
  try {
    node->configure(p, ctx);
    ADD_FAILURE() << "configure accepted loop_information: observed";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scaled_odometry_observed"), std::string::npos) << what;
  }
}

}  // namespace
