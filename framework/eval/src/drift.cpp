#include "rslam/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rslam::eval {
namespace {

constexpr double kRadToDeg = 180.0 / EIGEN_PI;

// SE(2) evaluation keeps x, y and yaw only (z = 0, no roll/pitch), for both trajectories.
Eigen::Isometry3d projectToPlane(const Eigen::Isometry3d& T) { return Pose2::fromIsometry3(T).toIsometry3(); }

std::string formatNumber(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

std::string DriftResult::summary() const {
  if (!available())
    return "too short (<" + formatNumber("%g", shortest_length_m) + " m; ground-truth path " +
           formatNumber("%.1f", path_length_m) + " m): no KITTI drift";
  return "t_rel " + formatNumber("%.4f", *t_rel_percent) + " %, r_rel " + formatNumber("%.4f", *r_rel_deg_per_100m) +
         " deg/100 m over " + std::to_string(segment_count) + " segments";
}

DriftResult computeKittiDrift(const std::vector<PosePair>& pairs, const DriftOptions& options) {
  if (options.segment_lengths_m.empty())
    throw std::invalid_argument("KITTI drift: expected at least one segment length, found none");
  for (const double length_m : options.segment_lengths_m)
    if (!(length_m > 0.0))
      throw std::invalid_argument("KITTI drift: expected positive segment lengths, found " + std::to_string(length_m));
  if (options.step_frames == 0) throw std::invalid_argument("KITTI drift: expected step_frames >= 1, found 0");

  const std::size_t n = pairs.size();
  std::vector<Eigen::Isometry3d> gt(n), est(n);
  for (std::size_t i = 0; i < n; ++i) {
    gt[i] = options.planar ? projectToPlane(pairs[i].T_world_base_gt) : pairs[i].T_world_base_gt;
    est[i] = options.planar ? projectToPlane(pairs[i].T_world_base_est) : pairs[i].T_world_base_est;
  }
  std::vector<double> dist_m(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    dist_m[i] = dist_m[i - 1] + (gt[i].translation() - gt[i - 1].translation()).norm();

  DriftResult result;
  result.planar = options.planar;
  result.path_length_m = n > 0 ? dist_m.back() : 0.0;
  result.shortest_length_m = *std::min_element(options.segment_lengths_m.begin(), options.segment_lengths_m.end());

  const std::size_t lengths = options.segment_lengths_m.size();
  std::vector<std::size_t> count(lengths, 0);
  std::vector<double> t_sum(lengths, 0.0), r_sum(lengths, 0.0);
  for (std::size_t first = 0; first < n; first += options.step_frames) {
    for (std::size_t k = 0; k < lengths; ++k) {
      const double length_m = options.segment_lengths_m[k];
      // dist is non-decreasing, so the first frame with dist > dist[first] + length is an
      // upper bound: O(log n) instead of the devkit's linear scan, same frame.
      const auto last_it =
          std::upper_bound(dist_m.begin() + static_cast<std::ptrdiff_t>(first), dist_m.end(), dist_m[first] + length_m);
      if (last_it == dist_m.end()) continue;  // runs past the end of the sequence
      const auto last = static_cast<std::size_t>(last_it - dist_m.begin());
      const Eigen::Isometry3d gt_motion = gt[first].inverse() * gt[last];
      const Eigen::Isometry3d est_motion = est[first].inverse() * est[last];
      const Eigen::Isometry3d E = est_motion.inverse() * gt_motion;
      const double cos_angle = std::clamp(0.5 * (E.linear().trace() - 1.0), -1.0, 1.0);
      r_sum[k] += std::acos(cos_angle) / length_m;
      t_sum[k] += E.translation().norm() / length_m;
      ++count[k];
    }
  }

  double t_total = 0.0, r_total = 0.0;
  for (std::size_t k = 0; k < lengths; ++k) {
    DriftLengthStats stats;
    stats.length_m = options.segment_lengths_m[k];
    stats.segments = count[k];
    if (count[k] > 0) {
      const double c = static_cast<double>(count[k]);
      stats.t_rel_percent = t_sum[k] / c * 100.0;
      stats.r_rel_deg_per_100m = r_sum[k] / c * kRadToDeg * 100.0;
    }
    result.per_length.push_back(stats);
    result.segment_count += count[k];
    t_total += t_sum[k];
    r_total += r_sum[k];
  }
  if (result.segment_count > 0) {
    // Pooled over all segments of all lengths, as the devkit averages (not a mean of means).
    const double c = static_cast<double>(result.segment_count);
    result.t_rel_percent = t_total / c * 100.0;
    result.r_rel_deg_per_100m = r_total / c * kRadToDeg * 100.0;
  }
  return result;
}

}  // namespace rslam::eval
