#include "rslam/eval/metrics.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rslam::eval {
namespace {

std::vector<StampedPose> sortedByStamp(const std::vector<StampedPose>& poses) {
  std::vector<StampedPose> sorted = poses;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.stamp_ns < b.stamp_ns; });
  return sorted;
}

// |a − b| without overflow for any pair of int64 stamps (saturates at the int64 maximum).
StampNs absDiff(StampNs a, StampNs b) {
  const std::uint64_t d = a > b ? static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b)
                                : static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a);
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<StampNs>::max());
  return static_cast<StampNs>(std::min(d, kMax));
}

AssociationResult associateNearest(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                                   StampNs max_dt_ns) {
  // For each estimate pose its nearest ground-truth index; then, per ground-truth pose, only the
  // closest claimant keeps it, so no ground-truth pose is counted twice.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> nearest(est.size(), kNone);
  std::vector<std::size_t> owner(gt.size(), kNone);
  const auto dtTo = [&](std::size_t e, std::size_t g) { return absDiff(est[e].stamp_ns, gt[g].stamp_ns); };
  for (std::size_t e = 0; e < est.size(); ++e) {
    const auto it = std::lower_bound(gt.begin(), gt.end(), est[e].stamp_ns,
                                     [](const StampedPose& p, StampNs t) { return p.stamp_ns < t; });
    std::size_t best = kNone;
    if (it != gt.end()) best = static_cast<std::size_t>(it - gt.begin());
    if (it != gt.begin()) {
      const auto before = static_cast<std::size_t>(it - gt.begin()) - 1;
      // The earlier pose wins a tie so that the result does not depend on rounding direction.
      if (best == kNone || dtTo(e, before) <= dtTo(e, best)) best = before;
    }
    if (best == kNone || dtTo(e, best) > max_dt_ns) continue;
    nearest[e] = best;
    if (owner[best] == kNone || dtTo(e, best) < dtTo(owner[best], best)) owner[best] = e;
  }
  AssociationResult result;
  for (std::size_t e = 0; e < est.size(); ++e) {
    if (nearest[e] == kNone || owner[nearest[e]] != e) {
      ++result.dropped;
      continue;
    }
    result.pairs.push_back({est[e].stamp_ns, gt[nearest[e]].T_world_base, est[e].T_world_base});
  }
  return result;
}

Eigen::Isometry3d interpolatePose(const StampedPose& a, const StampedPose& b, StampNs t_ns) {
  const double span = static_cast<double>(b.stamp_ns - a.stamp_ns);
  const double u = span > 0.0 ? static_cast<double>(t_ns - a.stamp_ns) / span : 0.0;
  const Eigen::Quaterniond qa(a.T_world_base.linear());
  const Eigen::Quaterniond qb(b.T_world_base.linear());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = qa.slerp(u, qb).normalized().toRotationMatrix();
  T.translation() = (1.0 - u) * a.T_world_base.translation() + u * b.T_world_base.translation();
  return T;
}

AssociationResult associateInterpolated(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                                        StampNs max_gap_ns) {
  AssociationResult result;
  for (const auto& e : est) {
    // First ground-truth pose at or after the estimate stamp.
    const auto after = std::lower_bound(gt.begin(), gt.end(), e.stamp_ns,
                                        [](const StampedPose& p, StampNs t) { return p.stamp_ns < t; });
    if (after != gt.end() && after->stamp_ns == e.stamp_ns) {
      result.pairs.push_back({e.stamp_ns, after->T_world_base, e.T_world_base});
      continue;
    }
    if (after == gt.end() || after == gt.begin()) {
      ++result.dropped;  // outside the ground-truth span: no extrapolation
      continue;
    }
    const auto before = after - 1;
    if (absDiff(after->stamp_ns, before->stamp_ns) > max_gap_ns) {
      ++result.dropped;
      continue;
    }
    result.pairs.push_back({e.stamp_ns, interpolatePose(*before, *after, e.stamp_ns), e.T_world_base});
  }
  return result;
}

}  // namespace

AssociationResult associate(const std::vector<StampedPose>& ground_truth, const std::vector<StampedPose>& estimate,
                            const AssociationOptions& options) {
  if (options.max_dt_ns < 0 || options.max_gap_ns < 0)
    throw std::invalid_argument("associate: expected non-negative max_dt_ns and max_gap_ns, found " +
                                std::to_string(options.max_dt_ns) + " and " + std::to_string(options.max_gap_ns));
  const auto gt = sortedByStamp(ground_truth);
  const auto est = sortedByStamp(estimate);
  if (options.method == AssociationMethod::Interpolate) return associateInterpolated(gt, est, options.max_gap_ns);
  return associateNearest(gt, est, options.max_dt_ns);
}

AssociationResult associateByIndex(const std::vector<StampedPose>& ground_truth,
                                   const std::vector<StampedPose>& estimate) {
  if (ground_truth.size() != estimate.size())
    throw std::invalid_argument("associateByIndex: expected as many estimate poses as ground-truth poses (" +
                                std::to_string(ground_truth.size()) + "), found " + std::to_string(estimate.size()));
  AssociationResult result;
  result.pairs.reserve(estimate.size());
  for (std::size_t i = 0; i < estimate.size(); ++i)
    result.pairs.push_back({estimate[i].stamp_ns, ground_truth[i].T_world_base, estimate[i].T_world_base});
  return result;
}

}  // namespace rslam::eval
