// A synthetic spinning-radar sequence for the CFEAR odometry tests and benchmarks: a field of
// random walls and poles ray-cast into 400-azimuth polar images along a known drive (straight, a
// 36° turn with ramped yaw rate, straight) at 4 m/s. Every azimuth is rendered from the pose at
// its own capture time, so the scans carry the real motion distortion. Fixed seeds throughout.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rslam/geometry.hpp"
#include "rslam/types.hpp"

namespace rslam::testing::polar {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
using rslam::kPi;  // rslam/geometry.hpp

// The drive: 4 m/s forward; the yaw rate ramps 0 → 12°/s over 2–3 s, holds until 5 s and ramps
// back to 0 by 6 s (a 36° turn). Integrated numerically on a 0.1 ms grid, interpolated between.
struct Truth {
  double v = 4.0, w = 12.0 * kDeg;
  static constexpr double kStep = 1e-4, kEnd = 10.0;
  std::vector<Eigen::Vector3d> table;  // x, y, yaw per step from t = 0

  double yawRate(double t) const {
    if (t < 2.0 || t > 6.0) return 0.0;
    if (t < 3.0) return w * (t - 2.0);
    if (t < 5.0) return w;
    return w * (6.0 - t);
  }
  Truth() {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    table.push_back(s);
    for (int i = 0; i * kStep < kEnd; ++i) {
      const double t = i * kStep;
      // Midpoint rule: second order, ample at this step.
      const double yaw_mid = s.z() + 0.5 * kStep * yawRate(t);
      s += kStep * Eigen::Vector3d(v * std::cos(yaw_mid), v * std::sin(yaw_mid), yawRate(t + 0.5 * kStep));
      table.push_back(s);
    }
  }
  Eigen::Isometry3d pose(double t) const {
    if (t <= 0.0) return Pose2{v * t, 0.0, 0.0}.toIsometry3();  // straight before the start
    const double f = t / kStep;
    const std::size_t i = std::min(static_cast<std::size_t>(f), table.size() - 2);
    const double a = f - static_cast<double>(i);
    const Eigen::Vector3d p = (1.0 - a) * table[i] + a * table[i + 1];
    return Pose2{p.x(), p.y(), p.z()}.toIsometry3();
  }
};

inline const Truth& truth() {
  static const Truth t;
  return t;
}

struct Segment {
  Eigen::Vector2d a, b;
};

// Random walls (3–9 m) and poles (as short segments seen from every side: tiny squares) in the
// area around the drive, none closer than 4 m to the path.
inline std::vector<Segment> makeWorld() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-25.0, 60.0), uy(-30.0, 40.0), len(3.0, 9.0), ang(0.0, kPi);
  auto distToPath = [&](const Eigen::Vector2d& q) {
    double d = 1e9;
    for (double t = -1.0; t <= 10.0; t += 0.1) d = std::min(d, (truth().pose(t).translation().head<2>() - q).norm());
    return d;
  };
  std::vector<Segment> world;
  while (world.size() < 90) {
    const Eigen::Vector2d c(ux(rng), uy(rng));
    const double L = len(rng), a = ang(rng);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const Segment s{c - 0.5 * L * d, c + 0.5 * L * d};
    bool ok = true;
    for (double f = 0.0; f <= 1.0; f += 0.1) ok = ok && distToPath(s.a + f * (s.b - s.a)) > 4.0;
    if (ok) world.push_back(s);
  }
  std::uniform_real_distribution<double> px(-10.0, 45.0), py(-15.0, 25.0);
  for (int n = 0; n < 40;) {
    const Eigen::Vector2d c(px(rng), py(rng));
    if (distToPath(c) < 4.0) continue;
    const double h = 0.15;
    world.push_back({c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, -h)});
    world.push_back({c + Eigen::Vector2d(h, -h), c + Eigen::Vector2d(h, h)});
    world.push_back({c + Eigen::Vector2d(h, h), c + Eigen::Vector2d(-h, h)});
    world.push_back({c + Eigen::Vector2d(-h, h), c + Eigen::Vector2d(-h, -h)});
    ++n;
  }
  return world;
}

struct Radar {
  int rows = 400, bins = 200;
  double res_m = 0.175, period_s = 0.25;
};

// One revolution starting at t_s along any drive: row r is captured at t_s + r/rows·period from
// pose_at(that time) (world <- base, base = radar).
template <typename PoseAt>
PolarScan renderAlong(const std::vector<Segment>& world, const Radar& radar, double t_s, std::uint32_t seed,
                      PoseAt pose_at) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(0.0f, 45.0f), jitter(0.0f, 15.0f);
  PolarScan scan;
  scan.stamp_ns = secondsToNs(t_s);
  scan.range_resolution_m = radar.res_m;
  scan.bins = radar.bins;
  scan.power.resize(static_cast<std::size_t>(radar.rows) * radar.bins);
  for (auto& p : scan.power) p = noise(rng);
  for (int r = 0; r < radar.rows; ++r) {
    const double az = 2.0 * kPi * r / radar.rows;
    const double t = t_s + radar.period_s * r / radar.rows;
    scan.azimuth_rad.push_back(az);
    scan.azimuth_stamp_ns.push_back(secondsToNs(t));
    const Eigen::Isometry3d T = pose_at(t);
    const Eigen::Vector2d o = T.translation().head<2>();
    const double phi = Pose2::fromIsometry3(T).yaw_rad + az;
    const Eigen::Vector2d d(std::cos(phi), std::sin(phi));
    for (const auto& s : world) {
      // o + λ d = a + μ (b − a), λ > 0, μ ∈ [0, 1].
      const Eigen::Vector2d e = s.b - s.a, f = s.a - o;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const double lambda = (f.x() * (-e.y()) - f.y() * (-e.x())) / den;
      const double mu = (d.x() * f.y() - d.y() * f.x()) / den;
      if (lambda <= 0.0 || mu < 0.0 || mu > 1.0) continue;
      const int bin = static_cast<int>(lambda / radar.res_m);
      for (int db = -1; db <= 1; ++db) {
        const int b = bin + db;
        if (b < 0 || b >= radar.bins) continue;
        float& cell = scan.power[static_cast<std::size_t>(r) * radar.bins + b];
        cell = std::max(cell, (db == 0 ? 95.0f : 70.0f) + jitter(rng));
      }
    }
  }
  return scan;
}

// One revolution of the drive above starting at t_s.
inline PolarScan render(const std::vector<Segment>& world, const Radar& radar, double t_s, std::uint32_t seed) {
  return renderAlong(world, radar, t_s, seed, [](double t) { return truth().pose(t); });
}

// 32 scans (8 s, 31 m), rendered once.
inline const std::vector<PolarScan>& sequence() {
  static const std::vector<PolarScan> scans = [] {
    const auto world = makeWorld();
    std::vector<PolarScan> s;
    for (int i = 0; i < 32; ++i) s.push_back(render(world, Radar{}, 0.25 * i, 100 + i));
    return s;
  }();
  return scans;
}

}  // namespace rslam::testing::polar
