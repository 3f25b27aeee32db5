#include "rslam/eval/metrics.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace rslam::eval {

OverlapIndex::OverlapIndex(std::vector<Eigen::Vector3d> match_points, double radius_m)
    : points_(std::move(match_points)), radius_m_(radius_m) {
  if (!(radius_m > 0.0))
    throw std::invalid_argument("overlapFraction: expected radius_m > 0, found " + std::to_string(radius_m));
  for (std::size_t i = 0; i < points_.size(); ++i) cells_[keyOf(cellOf(points_[i]))].push_back(i);
}

bool OverlapIndex::hasNeighbour(const Eigen::Vector3d& p) const {
  const Eigen::Array3i c = cellOf(p);
  const double radius_sq = radius_m_ * radius_m_;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(keyOf(c + Eigen::Array3i(dx, dy, dz)));
        if (it == cells_.end()) continue;
        for (const std::size_t i : it->second)
          if ((points_[i] - p).squaredNorm() <= radius_sq) return true;
      }
  return false;
}

double OverlapIndex::fraction(const std::vector<Eigen::Vector3d>& query_points) const {
  if (query_points.empty()) return 0.0;
  std::size_t covered = 0;
  for (const auto& p : query_points)
    if (hasNeighbour(p)) ++covered;
  return static_cast<double>(covered) / static_cast<double>(query_points.size());
}

double OverlapIndex::fraction(const std::vector<Eigen::Vector3d>& query_points,
                              const Eigen::Isometry3d& T_match_query) const {
  if (query_points.empty()) return 0.0;
  std::size_t covered = 0;
  for (const auto& p : query_points)
    if (hasNeighbour(T_match_query * p)) ++covered;
  return static_cast<double>(covered) / static_cast<double>(query_points.size());
}

bool OverlapIndex::fractionAtLeast(const std::vector<Eigen::Vector3d>& query_points,
                                   const Eigen::Isometry3d& T_match_query, double threshold) const {
  if (query_points.empty()) return false;
  const double n = static_cast<double>(query_points.size());
  std::size_t covered = 0, left = query_points.size();
  for (const auto& p : query_points) {
    --left;
    if (hasNeighbour(T_match_query * p)) {
      ++covered;
      if (static_cast<double>(covered) / n >= threshold) return true;
    } else if (static_cast<double>(covered + left) / n < threshold) {
      return false;  // even if every remaining point were covered
    }
  }
  return static_cast<double>(covered) / n >= threshold;
}

Eigen::Array3i OverlapIndex::cellOf(const Eigen::Vector3d& p) const {
  return (p.array() / radius_m_).floor().cast<int>();
}

// 21 bits per axis: cells ±1e6 radii from the origin, far beyond a radar scan.
std::uint64_t OverlapIndex::keyOf(const Eigen::Array3i& c) {
  const auto part = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
  return part(c.x()) | (part(c.y()) << 21) | (part(c.z()) << 42);
}

bool isTrueLoopByDistance(const Eigen::Isometry3d& T_world_query_gt, const Eigen::Isometry3d& T_world_match_gt,
                          double max_distance_m) {
  return (T_world_query_gt.translation() - T_world_match_gt.translation()).norm() <= max_distance_m;
}

double overlapFraction(const std::vector<Eigen::Vector3d>& query_points,
                       const std::vector<Eigen::Vector3d>& match_points, double radius_m) {
  if (!(radius_m > 0.0))
    throw std::invalid_argument("overlapFraction: expected radius_m > 0, found " + std::to_string(radius_m));
  if (query_points.empty()) return 0.0;
  return OverlapIndex(match_points, radius_m).fraction(query_points);
}

}  // namespace rslam::eval
