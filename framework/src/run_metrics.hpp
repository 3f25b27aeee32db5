// Internal: metrics.json, computed from what a run recorded.
#pragma once
#include <string>

#include "rslam/framework/executor.hpp"

namespace rslam {
// Ground-truth distance under which two keyframes count as the same place (TBV / the paper).
constexpr double kLoopTruthDistanceM = 6.0;
RunMetrics computeRunMetrics(const RunResult& result);
std::string metricsToJson(const RunResult& result, const PipelineSpec& spec, const std::string& status);
}  // namespace rslam
