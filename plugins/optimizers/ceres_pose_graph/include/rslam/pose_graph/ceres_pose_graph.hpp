// Pose-graph optimisation with Ceres (manifold API): SE(3) poses as position + unit quaternion
// (EigenQuaternionManifold), or SE(2) poses (x, y, yaw) for spinning radar. The first node is held
// fixed. Odometry edges use a plain squared loss; loop edges a robust loss, so that one wrong
// loop cannot pull the whole map (TBV: Cauchy 0.1). Single-threaded by default: deterministic.
#pragma once
#include <string>

#include "rslam/pose_graph/pose_graph.hpp"

namespace rslam::pose_graph {

struct Options {
  bool planar = false;               // SE(2) instead of SE(3)
  std::string loop_loss = "cauchy";  // cauchy | huber | none
  double loop_loss_scale = 0.1;      // scale of the robust loss on the whitened loop residual
  int max_iterations = 200;
  int threads = 1;  // >1 is faster but not bit-reproducible
};

struct Summary {
  bool usable = false;  // Ceres returned a usable solution
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::string message;
};

// Optimises graph.nodes in place. Edges naming unknown node ids are an error (std::invalid_argument).
Summary optimize(PoseGraph& graph, const Options& options);

}  // namespace rslam::pose_graph
