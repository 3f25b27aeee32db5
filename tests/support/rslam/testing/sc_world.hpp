// A procedural planar world for ScanContext tests and benchmarks: landmarks hashed from a 4 m
// grid, so any place can be observed from any pose without storing a map, and revisiting a place
// reproduces its landmarks exactly.
#pragma once
#include <rslam/types.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>

namespace rslam::scancontext::testing {

inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
inline double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }

// Landmarks of the world as seen from a planar pose (x, y, yaw), within range_m, in the base frame.
inline std::shared_ptr<RadarCloud> observe(const Eigen::Vector3d& pose_xy_yaw, double range_m = 80.0,
                                           std::uint64_t seed = 1, double cell_m = 4.0) {
  auto cloud = std::make_shared<RadarCloud>();
  const double cx = pose_xy_yaw.x(), cy = pose_xy_yaw.y();
  const double c = std::cos(pose_xy_yaw.z()), s = std::sin(pose_xy_yaw.z());
  const int i0 = static_cast<int>(std::floor((cx - range_m) / cell_m)),
            i1 = static_cast<int>(std::floor((cx + range_m) / cell_m));
  const int j0 = static_cast<int>(std::floor((cy - range_m) / cell_m)),
            j1 = static_cast<int>(std::floor((cy + range_m) / cell_m));
  cloud->reserve(static_cast<std::size_t>((i1 - i0 + 1) * (j1 - j0 + 1)));
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j) {
      std::uint64_t h = mix(
          seed ^ mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 | static_cast<std::uint32_t>(j)));
      const int count = static_cast<int>(h % 4);  // 0..3 landmarks per cell
      for (int k = 0; k < count; ++k) {
        h = mix(h);
        const double wx = (i + unit(h)) * cell_m;
        h = mix(h);
        const double wy = (j + unit(h)) * cell_m;
        h = mix(h);
        const double z = 3.0 * unit(h) - 0.5;
        h = mix(h);
        const float power = static_cast<float>(20.0 + 60.0 * unit(h));
        const double dx = wx - cx, dy = wy - cy;
        if (dx * dx + dy * dy > range_m * range_m) continue;
        // world → base: rotate by −yaw
        cloud->push_back(Eigen::Vector3f(static_cast<float>(c * dx + s * dy), static_cast<float>(-s * dx + c * dy),
                                         static_cast<float>(z)),
                         0.0f, power);
      }
    }
  return cloud;
}

inline std::shared_ptr<Keyframe> keyframe(std::int64_t id, const Eigen::Vector3d& pose_xy_yaw,
                                          std::shared_ptr<const RadarCloud> cloud, double travelled_m = 0.0) {
  auto kf = std::make_shared<Keyframe>();
  kf->id = id;
  kf->stamp_ns = id * 100000000LL;
  kf->T_world_base = Eigen::Translation3d(pose_xy_yaw.x(), pose_xy_yaw.y(), 0.0) *
                     Eigen::AngleAxisd(pose_xy_yaw.z(), Eigen::Vector3d::UnitZ());
  kf->distance_travelled_m = travelled_m;
  kf->cloud = std::move(cloud);
  return kf;
}

}  // namespace rslam::scancontext::testing
