// Internal: metrics.json, computed from what a run recorded.
#pragma once
#include <string>

#include "rslam/framework/executor.hpp"

namespace rslam {
// Ground-truth distance under which two keyframes count as the same place (TBV / the paper).
constexpr double kLoopTruthDistanceM = 6.0;
// A loop is "true" when the ground-truth positions of its two keyframes are this close, and a
// query counts as a loop opportunity only when the earlier keyframe lies at least this far back
// along the odometry path (TBV excludes the most recent 10 m from retrieval).
constexpr double kLoopOpportunityMinTravelM = 10.0;
// Overlap rule: a candidate is a true loop when at least this fraction of the query keyframe's
// points have a candidate point within kOverlapRadiusM after the ground-truth relative transform.
constexpr double kOverlapRadiusM = 1.0;
constexpr double kOverlapThreshold = 0.3;
RunMetrics computeRunMetrics(const RunResult& result);
// loops.csv: every candidate with its features, decision, ground-truth distance, label, outcome.
std::string loopsCsv(const RunResult& result);
std::string metricsToJson(const RunResult& result, const PipelineSpec& spec, const std::string& status);
}  // namespace rslam
