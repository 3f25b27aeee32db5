#include "run_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "rslam/eval/json.hpp"
#include "rslam/eval/metrics.hpp"

namespace rslam {
namespace {

TrajectoryMetrics trajectoryMetrics(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& gt) {
  TrajectoryMetrics m;
  m.poses = estimate.size();
  if (estimate.empty()) return m;
  if (gt.empty()) {
    m.note = "no ground truth";
    return m;
  }
  eval::AssociationOptions assoc;
  assoc.method = eval::AssociationMethod::Interpolate;
  const auto pairs = eval::associate(gt, estimate, assoc);
  m.matched = pairs.pairs.size();
  if (pairs.pairs.size() < 3) {
    m.note = "fewer than 3 poses matched ground truth";
    return m;
  }
  m.ate_m = eval::computeAte(pairs.pairs, eval::Alignment::SE3).rmse_m;
  const auto drift = eval::computeKittiDrift(pairs.pairs);
  if (drift.available()) {
    m.t_rel_pct = drift.t_rel_percent;
    m.r_rel_deg_per_100m = drift.r_rel_deg_per_100m;
  } else {
    m.note = drift.summary();
  }
  return m;
}

double pathLength(const std::vector<StampedPose>& poses) {
  double d = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    d += (poses[i].T_world_base.translation() - poses[i - 1].T_world_base.translation()).norm();
  return d;
}

// Ground-truth position at a stamp (nearest sample within 0.1 s), if known.
std::optional<Eigen::Vector3d> gtPositionAt(const std::vector<StampedPose>& gt, StampNs t) {
  if (gt.empty()) return std::nullopt;
  auto it = std::lower_bound(gt.begin(), gt.end(), t, [](const StampedPose& p, StampNs s) { return p.stamp_ns < s; });
  const StampedPose* best = nullptr;
  if (it != gt.end()) best = &*it;
  if (it != gt.begin() && (!best || t - std::prev(it)->stamp_ns < best->stamp_ns - t)) best = &*std::prev(it);
  if (!best || std::llabs(best->stamp_ns - t) > 100'000'000) return std::nullopt;
  return best->T_world_base.translation();
}

void writeTrajectory(eval::JsonWriter& j, const char* key, const TrajectoryMetrics& m) {
  j.key(key).beginObject();
  j.key("poses").value(static_cast<double>(m.poses));
  j.key("matched").value(static_cast<double>(m.matched));
  j.key("alignment").value(m.alignment);
  j.key("ate_m").value(m.ate_m);
  j.key("t_rel_pct").value(m.t_rel_pct);
  j.key("r_rel_deg_per_100m").value(m.r_rel_deg_per_100m);
  if (!m.note.empty()) j.key("note").value(m.note);
  j.endObject();
}

}  // namespace

RunMetrics computeRunMetrics(const RunResult& r) {
  RunMetrics m;
  std::vector<StampedPose> gt = r.ground_truth;
  std::sort(gt.begin(), gt.end(), [](const auto& a, const auto& b) { return a.stamp_ns < b.stamp_ns; });
  m.odometry = trajectoryMetrics(r.odometry, gt);
  m.slam = trajectoryMetrics(r.slam, gt);
  if (!gt.empty()) m.distance_m = pathLength(gt);
  else if (!r.odometry.empty()) m.distance_m = pathLength(r.odometry);
  if (r.total_s > 0 && r.data_duration_s > 0) m.realtime_factor = r.data_duration_s / r.total_s;

  m.loops_accepted = r.loops.size();
  m.loop_candidates = r.loops.size();
  for (const auto& [node, counters] : r.counters) {
    auto it = counters.find("loop_candidates");
    if (it != counters.end()) m.loop_candidates = static_cast<std::size_t>(it->second);
  }
  if (!gt.empty() && !r.loops.empty()) {
    std::map<std::int64_t, StampNs> kf_stamp;
    for (const auto& kf : r.keyframes) kf_stamp[kf.id] = kf.stamp_ns;
    std::size_t tp = 0, fp = 0;
    bool all_known = true;
    for (const auto& l : r.loops) {
      auto a = kf_stamp.find(l.from_id), b = kf_stamp.find(l.to_id);
      std::optional<Eigen::Vector3d> pa, pb;
      if (a != kf_stamp.end()) pa = gtPositionAt(gt, a->second);
      if (b != kf_stamp.end()) pb = gtPositionAt(gt, b->second);
      if (!pa || !pb) {
        all_known = false;
        continue;
      }
      ((*pa - *pb).norm() < kLoopTruthDistanceM ? tp : fp)++;
    }
    if (all_known) {
      m.loops_true_positive = tp;
      m.loops_false_positive = fp;
      m.loop_precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
    }
  }
  return m;
}

std::string metricsToJson(const RunResult& r, const PipelineSpec& spec, const std::string& status) {
  const RunMetrics& m = r.metrics;
  eval::JsonWriter j(2);
  j.beginObject();
  j.key("status").value(status);
  if (!r.ok && !r.error.empty()) {
    j.key("error").value(r.error);
    if (!r.failed_node.empty()) j.key("failed_node").value(r.failed_node);
  }
  j.key("pipeline").value(spec.name);
  j.key("config").value(spec.config_path);
  j.key("seed").value(static_cast<double>(spec.seed));
  writeTrajectory(j, "odometry", m.odometry);
  writeTrajectory(j, "slam", m.slam);
  j.key("loops").beginObject();
  j.key("candidates").value(static_cast<double>(m.loop_candidates));
  j.key("accepted").value(static_cast<double>(m.loops_accepted));
  auto optCount = [&](const char* k, const std::optional<std::size_t>& v) {
    if (v) j.key(k).value(static_cast<double>(*v));
    else j.key(k).value(std::optional<double>());
  };
  optCount("true_positive", m.loops_true_positive);
  optCount("false_positive", m.loops_false_positive);
  j.key("precision").value(m.loop_precision);
  j.key("recall").value(m.loop_recall);
  j.key("truth_rule").value("ground-truth distance < 6 m");
  j.endObject();
  j.key("timing").beginObject();
  j.key("total_s").value(r.total_s);
  j.key("realtime_factor").value(m.realtime_factor);
  j.key("per_node_ms").beginObject();
  for (const auto& n : spec.nodes) {
    auto it = r.timing.find(n.name);
    j.key(n.name).value(it == r.timing.end() ? 0.0 : it->second.total_ms);
  }
  j.endObject();
  j.key("per_node_calls").beginObject();
  for (const auto& n : spec.nodes) {
    auto it = r.timing.find(n.name);
    j.key(n.name).value(it == r.timing.end() ? 0.0 : static_cast<double>(it->second.calls));
  }
  j.endObject();
  j.endObject();
  j.key("data").beginObject();
  j.key("duration_s").value(r.data_duration_s);
  j.key("distance_m").value(m.distance_m);
  j.key("scans").value(static_cast<double>(r.scans));
  j.key("messages").value(static_cast<double>(r.messages));
  j.endObject();
  j.key("counters").beginObject();
  for (const auto& [node, counters] : r.counters) {
    j.key(node).beginObject();
    for (const auto& [k, v] : counters) j.key(k).value(v);
    j.endObject();
  }
  j.endObject();
  j.endObject();
  return j.str() + "\n";
}

}  // namespace rslam
