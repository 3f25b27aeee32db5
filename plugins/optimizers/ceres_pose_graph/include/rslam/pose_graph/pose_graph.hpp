// The pose graph as plain data: keyframe poses and relative-pose constraints with their
// information. optimizer.ceres_pose_graph builds it from the keyframes and loop constraints it
// receives and rslam::pose_graph::optimize solves it; no other plugin sees it (loop-closure nodes
// emit rslam::LoopConstraint, an SDK type), so it lives here, not in the SDK. No solver types here.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "rslam/types.hpp"

namespace rslam {

struct PoseGraphNode {
  std::int64_t id = 0;
  StampNs stamp_ns = 0;
  Eigen::Isometry3d T_world_node = Eigen::Isometry3d::Identity();
};

struct PoseGraphEdge {
  enum class Kind { Odometry, Loop };
  Kind kind = Kind::Odometry;
  std::int64_t from_id = 0;
  std::int64_t to_id = 0;
  Eigen::Isometry3d T_from_to = Eigen::Isometry3d::Identity();  // measured pose of `to` in `from`
  // Information over the residual [dx dy dz, 2·qx 2·qy 2·qz] of the relative pose (SE(3)), or
  // over [dx dy dyaw] in its top-left/bottom-right entries (0,1,5) for SE(2).
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();
};

struct PoseGraph {
  std::vector<PoseGraphNode> nodes;  // the first node is held fixed (gauge)
  std::vector<PoseGraphEdge> edges;
};

}  // namespace rslam
