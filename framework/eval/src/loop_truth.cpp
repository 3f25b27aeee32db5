#include "rslam/eval/metrics.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace rslam::eval {
namespace {

// A hash grid with cells of the search radius: every neighbour within the radius lies in one of
// the 27 cells around a point, so a query costs O(points nearby) instead of O(cloud).
class RadiusGrid {
 public:
  RadiusGrid(const std::vector<Eigen::Vector3d>& points, double radius_m)
      : points_(points), radius_m_(radius_m) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[keyOf(cellOf(points[i]))].push_back(i);
  }

  bool hasNeighbour(const Eigen::Vector3d& p) const {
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

 private:
  Eigen::Array3i cellOf(const Eigen::Vector3d& p) const {
    return (p.array() / radius_m_).floor().cast<int>();
  }
  // 21 bits per axis: cells ±1e6 radii from the origin, far beyond a radar scan.
  static std::uint64_t keyOf(const Eigen::Array3i& c) {
    const auto part = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return part(c.x()) | (part(c.y()) << 21) | (part(c.z()) << 42);
  }

  const std::vector<Eigen::Vector3d>& points_;
  double radius_m_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

bool isTrueLoopByDistance(const Eigen::Isometry3d& T_world_query_gt,
                          const Eigen::Isometry3d& T_world_match_gt, double max_distance_m) {
  return (T_world_query_gt.translation() - T_world_match_gt.translation()).norm() <= max_distance_m;
}

double overlapFraction(const std::vector<Eigen::Vector3d>& query_points,
                       const std::vector<Eigen::Vector3d>& match_points, double radius_m) {
  if (!(radius_m > 0.0))
    throw std::invalid_argument("overlapFraction: expected radius_m > 0, found " + std::to_string(radius_m));
  if (query_points.empty()) return 0.0;
  const RadiusGrid grid(match_points, radius_m);
  std::size_t covered = 0;
  for (const auto& p : query_points)
    if (grid.hasNeighbour(p)) ++covered;
  return static_cast<double>(covered) / static_cast<double>(query_points.size());
}

}  // namespace rslam::eval
