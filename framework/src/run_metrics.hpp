// Internal: metrics.json, computed from what a run recorded.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "rslam/framework/executor.hpp"

namespace rslam {
// Ground-truth distance under which two keyframes count as the same place (TBV / the paper).
// For opposite-direction pairs (see LoopDirection) the distance rule also accepts a pair that the
// overlap rule calls true: two forward-looking radars facing each other 20–40 m apart see one
// scene, and facing away from each other at one spot they see disjoint scenes.
constexpr double kLoopTruthDistanceM = 6.0;
// A loop is "true" when the ground-truth positions of its two keyframes are this close, and a
// query counts as a loop opportunity only when the earlier keyframe lies at least this far back
// along the odometry path (TBV excludes the most recent 10 m from retrieval).
constexpr double kLoopOpportunityMinTravelM = 10.0;
// Overlap rule: a candidate is a true loop when at least this fraction of the query keyframe's
// points (RunResult::keyframe_points, its thinned cloud) have a point of the candidate's whole
// cloud (RunResult::keyframe_clouds) within kOverlapRadiusM after the ground-truth relative transform.
constexpr double kOverlapRadiusM = 1.0;
constexpr double kOverlapThreshold = 0.3;
// Direction of a keyframe pair: opposite when the absolute ground-truth relative yaw (yaw of
// T_world_query_gt⁻¹ · T_world_candidate_gt about z) is above this.
constexpr double kOppositeDirectionYawDeg = 90.0;

enum class LoopDirection { Same, Opposite };
const char* toString(LoopDirection direction);  // "same", "opposite"

// Loop statistics of one direction, judged by the overlap rule.
struct LoopDirectionStats {
  std::size_t candidates = 0;      // judged candidates of this direction
  std::size_t opportunities = 0;   // keyframes with an overlapping earlier keyframe of this direction
  std::size_t accepted_true = 0;   // accepted candidates of this direction, overlap rule true
  std::size_t accepted_false = 0;  // ... overlap rule false
  std::size_t found = 0;           // opportunity keyframes with an accepted true loop of this direction
  std::optional<double> recall;    // found / opportunities; empty without opportunities
};

// loops.by_direction of metrics.json. An opportunity of direction X is a keyframe q with an
// earlier keyframe c at least min_travel_m (kLoopOpportunityMinTravelM + the largest point range:
// a revisit, not the same pass) back along the odometry path whose
// ground-truth relative yaw puts the pair in direction X and whose overlap (q's points near c's
// under the true relative pose, as the overlap rule) is ≥ kOverlapThreshold. Only pairs whose
// ground-truth positions are within pair_bound_m are tested: 2 × the largest point range in the
// keyframe clouds + kOverlapRadiusM, beyond which no point of q can be within the radius of a
// point of c (so the bound loses nothing).
struct LoopDirectionMetrics {
  bool available = false;  // ground truth known
  LoopDirectionStats same, opposite;
  double pair_bound_m = 0.0;
  double min_travel_m = 0.0;
  std::size_t pairs_tested = 0;  // overlap tests run for the opportunities
  const LoopDirectionStats& of(LoopDirection d) const { return d == LoopDirection::Same ? same : opposite; }
  LoopDirectionStats& of(LoopDirection d) { return d == LoopDirection::Same ? same : opposite; }
};

RunMetrics computeRunMetrics(const RunResult& result);
LoopDirectionMetrics computeLoopDirectionMetrics(const RunResult& result);
// loops.csv: every candidate with its features, decision, ground-truth distance, direction,
// label, outcome.
std::string loopsCsv(const RunResult& result);
// The same columns for other records of the run (loop_revisions.csv: the moved loops' earlier edges).
std::string loopsCsv(const RunResult& result, const std::vector<std::pair<std::string, LoopCandidate>>& records);
// Computes computeLoopDirectionMetrics(result) for loops.by_direction.
std::string metricsToJson(const RunResult& result, const PipelineSpec& spec, const std::string& status);
}  // namespace rslam
