// Place-recognition evaluation on plain vectors, independent of the runtime: recall@1, recall@k
// and precision–recall curves, with the paper's distance-based ground truth (6 m).
//
// Ground truth. Query q has a true loop if an earlier keyframe of the sequence, outside the
// exclusion (q.distance_travelled_m − e.distance_travelled_m ≥ exclusion_distance_m, the same
// rule the retriever uses), is within loop_radius_m of q in ground truth. A retrieved candidate
// is correct if its ground-truth position is within loop_radius_m of the query's.
//
// PR curves. For each query the best returned candidate under a score ((a) d_sc, (b) joint cost)
// is the prediction; at threshold τ it is a detection if its score ≤ τ. A detection is a true
// positive if the candidate is correct, otherwise a false positive (no loop, or the wrong place).
// precision = TP / (TP + FP), recall = TP / (queries with a true loop).
#pragma once
#include <rslam/types.hpp>

#include <Eigen/Core>
#include <vector>

#include "rslam/loop/place_retrieval.hpp"

namespace rslam::loop {

struct EvalQuery {
  std::int64_t keyframe_id = 0;
  StampNs stamp_ns = 0;
  Eigen::Vector3d gt_position_m = Eigen::Vector3d::Zero();
  double distance_travelled_m = 0.0;   // odometry path length, for the exclusion
  std::vector<LoopCandidate> results;  // as returned by the retriever (ranked), may be empty
};

struct EvalOptions {
  double loop_radius_m = 6.0;
  double exclusion_distance_m = 10.0;
  int k = 3;  // recall@k
};

struct PrPoint {
  double threshold = 0.0;
  double precision = 1.0;
  double recall = 0.0;
  int true_positives = 0;
  int false_positives = 0;
};

struct PrCurve {
  std::vector<PrPoint> points;     // one per distinct threshold, ascending
  double average_precision = 0.0;  // Σ precision·Δrecall over the points
  double max_f1 = 0.0;
};

struct EvalReport {
  int queries = 0;
  int queries_with_loop = 0;
  int correct_at_1 = 0;
  int correct_at_k = 0;
  double recall_at_1 = 0.0;  // correct_at_1 / queries_with_loop (0 when there is no loop)
  double recall_at_k = 0.0;
  PrCurve pr_d_sc;
  PrCurve pr_joint;
};

// Every candidate keyframe id must be a keyframe of the sequence (throws std::invalid_argument).
EvalReport evaluateRetrieval(const std::vector<EvalQuery>& sequence, const EvalOptions& options = {});

}  // namespace rslam::loop
