// Synthetic oriented surface points with known geometry for registration tests and benchmarks:
// line segments (2D) or planar patches (3D) sampled into SurfacePoints whose normals,
// covariances, counts and planarities are what the CFEAR extraction would produce for them.
// The same world is "seen" from two poses; every number comes from a fixed-seed generator.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "rslam/types.hpp"

namespace rslam::testing {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Segment2 {
  Eigen::Vector2d a, b;
};

// An urban-ish scene: outer walls, building fronts at several angles and a few small boxes, so x,
// y and yaw are all constrained. Roughly 40 m × 30 m.
inline std::vector<Segment2> streetScene2d() {
  std::vector<Segment2> s;
  auto add = [&](double ax, double ay, double bx, double by) { s.push_back({{ax, ay}, {bx, by}}); };
  add(-20, -14, 22, -14);
  add(22, -14, 22, 12);
  add(22, 12, -20, 16);
  add(-20, 16, -20, -14);
  add(-8, -6, -2, -9);
  add(4, 6, 11, 3);
  add(12, -8, 15, -2);
  add(-12, 5, -9, 9);
  for (double cx : {-14.0, 6.0, 16.0}) {  // boxes
    const double cy = cx * 0.3 - 1.0;
    add(cx - 1, cy - 1, cx + 1, cy - 1);
    add(cx + 1, cy - 1, cx + 1, cy + 1);
    add(cx + 1, cy + 1, cx - 1, cy + 1);
    add(cx - 1, cy + 1, cx - 1, cy - 1);
  }
  return s;
}

// Surface points of the segments seen from a sensor at T_world_sensor (points in the sensor
// frame): one every spacing_m along each segment, shifted by along_offset_m (so two views need not
// sample the same spots), normal perpendicular and flipped towards the sensor, covariance
// σ_along² along and σ_across² across, z = 0.
inline std::vector<SurfacePoint> sampleSurfaces2d(const std::vector<Segment2>& segments,
                                                  const Eigen::Isometry3d& T_world_sensor, double spacing_m,
                                                  double along_offset_m, std::uint32_t seed, double max_range_m = 1e9,
                                                  double along_jitter_m = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(8, 40);
  std::uniform_real_distribution<double> jitter(-along_jitter_m, along_jitter_m);
  const Eigen::Isometry3d T_sensor_world = T_world_sensor.inverse();
  const Eigen::Vector2d origin = T_world_sensor.translation().head<2>();
  std::vector<SurfacePoint> out;
  for (const auto& seg : segments) {
    const Eigen::Vector2d d = (seg.b - seg.a).normalized();
    const double len = (seg.b - seg.a).norm();
    Eigen::Vector2d n(-d.y(), d.x());
    for (double s = std::fmod(along_offset_m + 0.5 * spacing_m, spacing_m); s < len; s += spacing_m) {
      const Eigen::Vector2d p = seg.a + std::clamp(s + jitter(rng), 0.0, len) * d;
      if ((p - origin).norm() > max_range_m) continue;
      const Eigen::Vector2d nn = n.dot(origin - p) < 0 ? Eigen::Vector2d(-n) : n;
      const double var_along = 0.6, var_across = 0.004;
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      cov.topLeftCorner<2, 2>() = var_along * d * d.transpose() + var_across * nn * nn.transpose();
      cov(2, 2) = var_across;
      SurfacePoint sp;
      sp.mean_m = T_sensor_world * Eigen::Vector3d(p.x(), p.y(), 0.0);
      sp.normal = T_sensor_world.linear() * Eigen::Vector3d(nn.x(), nn.y(), 0.0);
      sp.covariance = T_sensor_world.linear() * cov * T_sensor_world.linear().transpose();
      sp.planarity = std::log(1.0 + (var_along / var_across) / 2.0);
      sp.count = count(rng);
      out.push_back(sp);
    }
  }
  return out;
}

struct Plane3 {
  Eigen::Vector3d origin, u, v;  // patch = origin + a u + b v, a, b in [0, 1]
};

// A street with a ground plane, building fronts, a sloped ramp and some boxes: all six DoF
// constrained. Roughly 40 m × 30 m × 8 m.
inline std::vector<Plane3> streetScene3d() {
  std::vector<Plane3> p;
  auto add = [&](Eigen::Vector3d o, Eigen::Vector3d u, Eigen::Vector3d v) { p.push_back({o, u, v}); };
  add({-20, -14, -1.5}, {42, 0, 0}, {0, 30, 0});  // ground
  add({-20, -14, -1.5}, {42, 0, 0}, {0, 0, 8});   // wall y=-14
  add({22, -14, -1.5}, {0, 26, 4}, {0, 0, 8});    // skewed wall
  add({-20, 16, -1.5}, {0, -30, 0}, {0, 0, 6});   // wall x=-20
  add({-6, 2, -1.5}, {8, 3, 0}, {0, 0, 5});       // oblique front
  add({4, -8, -1.5}, {6, 0, 2.0}, {0, 5, 0});     // ramp
  add({-12, -8, -1.5}, {3, 0, 0}, {0, 0, 3});     // box faces
  add({-9, -8, -1.5}, {0, 3, 0}, {0, 0, 3});
  add({-12, -5, 1.5}, {3, 0, 0}, {0, -3, 0});  // box top
  add({10, 6, -1.5}, {0, 4, 0}, {0, 0, 2.5});
  add({10, 6, -1.5}, {-4, 0, 0}, {0, 0, 2.5});
  return p;
}

inline std::vector<SurfacePoint> sampleSurfaces3d(const std::vector<Plane3>& planes,
                                                  const Eigen::Isometry3d& T_world_sensor, double spacing_m,
                                                  double offset_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(8, 40);
  const Eigen::Isometry3d T_sensor_world = T_world_sensor.inverse();
  const Eigen::Vector3d origin = T_world_sensor.translation();
  std::vector<SurfacePoint> out;
  for (const auto& pl : planes) {
    Eigen::Vector3d n = pl.u.cross(pl.v).normalized();
    const double lu = pl.u.norm(), lv = pl.v.norm();
    const Eigen::Vector3d du = pl.u / lu, dv = (pl.v - pl.v.dot(du) * du).normalized();
    for (double a = std::fmod(offset_m + 0.5 * spacing_m, spacing_m); a < lu; a += spacing_m)
      for (double b = std::fmod(offset_m + 0.5 * spacing_m, spacing_m); b < lv; b += spacing_m) {
        const Eigen::Vector3d p = pl.origin + a * du + b * (pl.v / lv);
        const Eigen::Vector3d nn = n.dot(origin - p) < 0 ? Eigen::Vector3d(-n) : n;
        const double var_in = 0.5, var_normal = 0.003;
        const Eigen::Matrix3d cov =
            var_in * (du * du.transpose() + dv * dv.transpose()) + var_normal * nn * nn.transpose();
        SurfacePoint sp;
        sp.mean_m = T_sensor_world * p;
        sp.normal = T_sensor_world.linear() * nn;
        sp.covariance = T_sensor_world.linear() * cov * T_sensor_world.linear().transpose();
        sp.planarity = std::log(1.0 + (var_in / var_normal) / 2.0);
        sp.count = count(rng);
        out.push_back(sp);
      }
  }
  return out;
}

inline Eigen::Isometry3d pose2(double x, double y, double yaw_deg) { return Pose2{x, y, yaw_deg * kDeg}.toIsometry3(); }

inline Eigen::Isometry3d pose3(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Translation and rotation error of an estimate against the truth.
inline double translationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.inverse() * b).translation().norm();
}
inline double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd((a.inverse() * b).linear()).angle() / kDeg;
}

}  // namespace rslam::testing
