#include <gtest/gtest.h>

#include <random>

#include "rslam/pose_graph/ceres_pose_graph.hpp"

using namespace rslam;

namespace {
using Mat6 = Eigen::Matrix<double, 6, 6>;

// A square loop of side 20 m, one node per metre: ground truth.
std::vector<Eigen::Isometry3d> squareLoop() {
  std::vector<Eigen::Isometry3d> poses;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 20; ++k) {
      poses.push_back(T);
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.translation() = Eigen::Vector3d(1.0, 0, 0);
      if (k == 19) step.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T = T * step;
    }
  }
  return poses;
}

double positionRmse(const PoseGraph& g, const std::vector<Eigen::Isometry3d>& truth) {
  double s = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    s += (g.nodes[i].T_world_node.translation() - truth[i].translation()).squaredNorm();
  return std::sqrt(s / static_cast<double>(truth.size()));
}

// Odometry with a heading bias and noise, chained into initial node poses.
PoseGraph noisyOdometryGraph(const std::vector<Eigen::Isometry3d>& truth, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.01);
  PoseGraph g;
  Eigen::Isometry3d T = truth[0];
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      Eigen::Isometry3d meas = truth[i - 1].inverse() * truth[i];
      meas.translation() += Eigen::Vector3d(n(rng), n(rng), 0);
      meas.linear() = meas.linear() * Eigen::AngleAxisd(0.01 + n(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      PoseGraphEdge e;
      e.from_id = static_cast<std::int64_t>(i - 1);
      e.to_id = static_cast<std::int64_t>(i);
      e.T_from_to = meas;
      e.information = Mat6::Identity() * 100.0;
      g.edges.push_back(e);
      T = T * meas;
    }
    g.nodes.push_back({static_cast<std::int64_t>(i), static_cast<StampNs>(i), T});
  }
  return g;
}

PoseGraphEdge loopEdge(const std::vector<Eigen::Isometry3d>& truth, int from, int to, double weight) {
  PoseGraphEdge e;
  e.kind = PoseGraphEdge::Kind::Loop;
  e.from_id = from;
  e.to_id = to;
  e.T_from_to = truth[static_cast<std::size_t>(from)].inverse() * truth[static_cast<std::size_t>(to)];
  e.information = Mat6::Identity() * weight;
  return e;
}
}  // namespace

TEST(PoseGraph, LoopConstraintRecoversANoisySquareLoop) {
  const auto truth = squareLoop();
  PoseGraph g = noisyOdometryGraph(truth, 1);
  const double before = positionRmse(g, truth);
  g.edges.push_back(loopEdge(truth, 0, 79, 100.0));
  pose_graph::Options o;
  o.loop_loss = "none";
  const auto s = pose_graph::optimize(g, o);
  ASSERT_TRUE(s.usable) << s.message;
  const double after = positionRmse(g, truth);
  EXPECT_GT(before, 1.0);           // the heading bias makes the odometry drift by metres
  EXPECT_LT(after, 0.25 * before);  // one true loop removes most of it
  EXPECT_LT(s.final_cost, s.initial_cost);
}

TEST(PoseGraph, FirstNodeStaysFixed) {
  const auto truth = squareLoop();
  PoseGraph g = noisyOdometryGraph(truth, 2);
  g.edges.push_back(loopEdge(truth, 0, 79, 100.0));
  pose_graph::optimize(g, {});
  EXPECT_TRUE(g.nodes[0].T_world_node.isApprox(truth[0], 1e-12));
}

TEST(PoseGraph, RobustLossDownWeightsAWrongLoop) {
  const auto truth = squareLoop();
  // A wrong loop: node 10 claimed to be 15 m sideways of where it is relative to node 50.
  auto wrong = loopEdge(truth, 50, 10, 100.0);
  wrong.T_from_to.translation() += Eigen::Vector3d(0, 15.0, 0);

  PoseGraph robust = noisyOdometryGraph(truth, 3);
  PoseGraph plain = robust;
  const double odometry_only = positionRmse(robust, truth);
  robust.edges.push_back(wrong);
  plain.edges.push_back(wrong);
  pose_graph::Options with_loss;
  with_loss.loop_loss = "cauchy";
  with_loss.loop_loss_scale = 0.1;
  pose_graph::Options no_loss;
  no_loss.loop_loss = "none";
  pose_graph::optimize(robust, with_loss);
  pose_graph::optimize(plain, no_loss);
  // Without a robust loss the wrong loop bends the map far more than with one.
  EXPECT_GT(positionRmse(plain, truth), positionRmse(robust, truth) + 1.0);
  EXPECT_LT(positionRmse(robust, truth), odometry_only + 0.5);
}

TEST(PoseGraph, Se2VariantRecoversThePlanarLoop) {
  const auto truth = squareLoop();
  PoseGraph g = noisyOdometryGraph(truth, 4);
  const double before = positionRmse(g, truth);
  g.edges.push_back(loopEdge(truth, 0, 79, 100.0));
  pose_graph::Options o;
  o.planar = true;
  o.loop_loss = "none";
  ASSERT_TRUE(pose_graph::optimize(g, o).usable);
  EXPECT_LT(positionRmse(g, truth), 0.25 * before);
}

TEST(PoseGraph, DeterministicForTheSameInput) {
  const auto truth = squareLoop();
  PoseGraph a = noisyOdometryGraph(truth, 5), b = noisyOdometryGraph(truth, 5);
  a.edges.push_back(loopEdge(truth, 0, 79, 100.0));
  b.edges.push_back(loopEdge(truth, 0, 79, 100.0));
  pose_graph::optimize(a, {});
  pose_graph::optimize(b, {});
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    EXPECT_EQ(a.nodes[i].T_world_node.matrix(), b.nodes[i].T_world_node.matrix());
}

TEST(PoseGraph, EdgeToUnknownNodeIsAClearError) {
  PoseGraph g;
  g.nodes.push_back({0, 0, Eigen::Isometry3d::Identity()});
  g.nodes.push_back({1, 1, Eigen::Isometry3d::Identity()});
  PoseGraphEdge e;
  e.from_id = 0;
  e.to_id = 7;
  g.edges.push_back(e);
  try {
    pose_graph::optimize(g, {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("names node 7"), std::string::npos);
  }
}
