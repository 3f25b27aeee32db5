// Internal helpers of the world builders (not installed).
#pragma once
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "rslam/sim/world.hpp"

namespace rslam::sim::detail {

World buildForest(const WorldConfig& config, std::uint64_t seed, bool small);
World buildMine(const WorldConfig& config, std::uint64_t seed);

// Closed convex-ish blob (a rock or a bush): an octahedron refined once, vertices jittered.
void addBlob(Mesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& half_size, double jitter,
             std::mt19937_64& rng, Material material);
// Oriented box; axes are the box's unit x, y, z in the mesh frame.
void addBox(Mesh& mesh, const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes, const Eigen::Vector3d& half_size,
            Material material);

// Rounds corners with repeated moving averages; endpoints stay where they are.
std::vector<Eigen::Vector3d> smoothPolyline(const std::vector<Eigen::Vector3d>& pts, double spacing_m, double radius_m,
                                            int passes);
// Offsets a polyline sideways by offset(s) (left positive), s = arc length.
template <typename F>
std::vector<Eigen::Vector3d> offsetPolyline(const std::vector<Eigen::Vector3d>& pts, F offset_of_s) {
  std::vector<Eigen::Vector3d> out(pts.size());
  double s = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) s += (pts[i] - pts[i - 1]).head<2>().norm();
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < pts.size() ? i + 1 : i;
    Eigen::Vector2d t = (pts[b] - pts[a]).head<2>();
    if (t.norm() < 1e-9) t = Eigen::Vector2d::UnitX();
    t.normalize();
    const Eigen::Vector2d left(-t.y(), t.x());
    out[i] = pts[i];
    out[i].head<2>() += offset_of_s(s) * left;
  }
  return out;
}

// Ping-pong movers along stretches of a polyline, laterally offset.
MovingObject makeMover(const std::vector<Eigen::Vector3d>& route_local, double s0_m, double length_m, double lateral_m,
                       Material material, const Eigen::Vector3d& size_m, double speed_mps, double phase_m,
                       const Terrain& terrain);

// Applies T_world_local to the mesh and movers (the route stays local).
void transformWorld(World& world);

}  // namespace rslam::sim::detail
