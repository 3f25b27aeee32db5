// loopEdgeError: a loop edge's error against ground truth, counted only where its information
// constrains it (metrics.json loops.edge_error).
#include <gtest/gtest.h>

#include <cmath>

#include "rslam/eval/loop_edge_error.hpp"

using rslam::eval::loopEdgeError;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

namespace {
Eigen::Isometry3d pose(double x, double y, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}
}  // namespace

TEST(LoopEdgeError, IsotropicInformationCountsTheWholeError) {
  const auto e = loopEdgeError(pose(13.0, 0.3, 181.0), pose(15.0, 0.0, 180.0), Matrix6d::Identity() * 1e-6, 0.05);
  EXPECT_NEAR(e.translation_m, std::hypot(2.0, 0.3), 1e-12);
  EXPECT_NEAR(e.constrained_translation_m, e.translation_m, 1e-12);
  EXPECT_EQ(e.constrained_translation_dof, 3);
  EXPECT_NEAR(e.rotation_deg, 1.0, 1e-9);
}

TEST(LoopEdgeError, AnAxisTheEdgeClaimsNothingAlongIsNotCounted) {
  // A tunnel along x: the registration constrains y, z strongly and x at 1 % of them.
  Matrix6d H = Matrix6d::Identity() * 100.0;
  H(0, 0) = 1.0;
  const auto e = loopEdgeError(pose(13.0, 0.3, 180.0), pose(15.0, 0.0, 180.0), H, 0.05);
  EXPECT_EQ(e.constrained_translation_dof, 2);
  EXPECT_NEAR(e.constrained_translation_m, 0.3, 1e-12);  // only the lateral error
  EXPECT_NEAR(e.translation_m, std::hypot(2.0, 0.3), 1e-12);
  // The same error on an axis the edge does constrain counts in full.
  const auto lateral = loopEdgeError(pose(15.0, 2.3, 180.0), pose(15.0, 0.0, 180.0), H, 0.05);
  EXPECT_NEAR(lateral.constrained_translation_m, 2.3, 1e-12);
  // A tilted axis: the eigenvectors, not the coordinate axes, decide.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Matrix6d Ht = H;
  Ht.topLeftCorner<3, 3>() = R * H.topLeftCorner<3, 3>() * R.transpose();
  const auto tilted = loopEdgeError(pose(1.0, 1.0, 0.0), pose(0.0, 0.0, 0.0), Ht, 0.05);
  EXPECT_NEAR(tilted.constrained_translation_m, 0.0, 1e-9);  // the error lies along the weak axis
}

TEST(LoopEdgeError, AnEdgeWithoutTranslationInformationConstrainsNone) {
  Matrix6d H = Matrix6d::Zero();
  H.bottomRightCorner<3, 3>().setIdentity();
  const auto e = loopEdgeError(pose(5.0, 5.0, 10.0), pose(0.0, 0.0, 0.0), H, 0.05);
  EXPECT_EQ(e.constrained_translation_dof, 0);
  EXPECT_EQ(e.constrained_translation_m, 0.0);
  EXPECT_NEAR(e.rotation_deg, 10.0, 1e-9);
}
