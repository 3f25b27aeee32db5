// Synthetic structured scenes for the quality tests and benchmark: walls at several orientations
// plus posts, sampled twice independently (two "scans" of the same world), and a small CFEAR-style
// surface-point estimator so CFEAR quality can be exercised without the features plugin.
#pragma once
#include <rslam/roles.hpp>
#include <rslam/types.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <tuple>
#include <vector>

namespace rslam::quality::testing {

struct Segment {
  Eigen::Vector2d a, b;
};

// A room-like world: an outer 40 × 24 m box, slanted inner walls (so no direction is
// unobservable) and a few posts. Heights 0–3 m.
inline std::vector<Segment> worldWalls() {
  return {{{-20, -12}, {20, -12}}, {{20, -12}, {20, 12}}, {{20, 12}, {-20, 12}}, {{-20, 12}, {-20, -12}},
          {{-8, -6}, {0, 2}},      {{4, -10}, {10, -3}},  {{6, 5}, {14, 9}},     {{-15, 4}, {-9, 9}}};
}
inline std::vector<Eigen::Vector2d> worldPosts() {
  return {{-4, -8}, {2, 6}, {12, -7}, {-12, -2}, {8, 0}, {-2, 9}, {15, 2}, {-17, 7}};
}

// n points of the world (in world coordinates), walls and posts, Gaussian noise sigma_m.
inline std::vector<Eigen::Vector3d> sampleWorld(std::size_t n, double sigma_m, std::mt19937& rng) {
  const auto walls = worldWalls();
  const auto posts = worldPosts();
  double total = 0.0;
  for (const auto& w : walls) total += (w.b - w.a).norm();
  const double post_share = 0.15;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma_m);
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    if (u(rng) < post_share) {
      const auto& c = posts[static_cast<std::size_t>(u(rng) * posts.size()) % posts.size()];
      const double phi = 2.0 * 3.14159265358979323846 * u(rng);
      p = Eigen::Vector3d(c.x() + 0.3 * std::cos(phi), c.y() + 0.3 * std::sin(phi), 3.0 * u(rng));
    } else {
      double s = u(rng) * total;
      std::size_t k = 0;
      while (k + 1 < walls.size() && s > (walls[k].b - walls[k].a).norm()) {
        s -= (walls[k].b - walls[k].a).norm();
        ++k;
      }
      const auto& w = walls[k];
      const Eigen::Vector2d q = w.a + (w.b - w.a).normalized() * s;
      p = Eigen::Vector3d(q.x(), q.y(), 3.0 * u(rng));
    }
    out.push_back(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return out;
}

inline std::shared_ptr<RadarCloud> toCloud(const std::vector<Eigen::Vector3d>& world_points,
                                           const Eigen::Isometry3d& T_world_sensor) {
  auto cloud = std::make_shared<RadarCloud>();
  const Eigen::Isometry3d T_sensor_world = T_world_sensor.inverse();
  for (const auto& p : world_points) cloud->push_back((T_sensor_world * p).cast<float>(), 0.0f, 0.0f);
  return cloud;
}

// CFEAR-style oriented surface points: voxel centroids (voxel_m), all points within radius_m of
// each centroid (≥ min_points), mean/covariance, normal = smallest eigenvector flipped towards the
// sensor origin. Brute force: test data only.
inline std::vector<SurfacePoint> surfacePoints(const RadarCloud& cloud, double voxel_m = 1.5, double radius_m = 1.5,
                                               int min_points = 6) {
  std::map<std::tuple<int, int, int>, std::pair<Eigen::Vector3d, int>> voxels;
  for (const auto& pf : cloud.xyz_m) {
    const Eigen::Vector3d p = pf.cast<double>();
    auto key =
        std::make_tuple(static_cast<int>(std::floor(p.x() / voxel_m)), static_cast<int>(std::floor(p.y() / voxel_m)),
                        static_cast<int>(std::floor(p.z() / voxel_m)));
    // Eigen vectors are not zero-initialised: insert an explicit zero sum.
    auto& v = voxels.try_emplace(key, Eigen::Vector3d::Zero(), 0).first->second;
    v.first += p;
    v.second += 1;
  }
  std::vector<SurfacePoint> out;
  for (const auto& [key, v] : voxels) {
    const Eigen::Vector3d c = v.first / v.second;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int n = 0;
    for (const auto& pf : cloud.xyz_m) {
      const Eigen::Vector3d p = pf.cast<double>();
      if ((p - c).squaredNorm() > radius_m * radius_m) continue;
      sum += p;
      outer += p * p.transpose();
      ++n;
    }
    if (n < min_points) continue;
    SurfacePoint sp;
    sp.mean_m = sum / n;
    sp.covariance = (outer - n * sp.mean_m * sp.mean_m.transpose()) / (n - 1);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sp.covariance);
    const Eigen::Vector3d ev = es.eigenvalues();
    if (!(ev(0) > 0.0) || ev(2) / ev(0) > 1e4) continue;
    sp.normal = es.eigenvectors().col(0);
    if (sp.normal.dot(-sp.mean_m) < 0.0) sp.normal = -sp.normal;
    sp.planarity = std::log(1.0 + 0.5 * ev(2) / ev(0));
    sp.count = n;
    out.push_back(sp);
  }
  return out;
}

// Two independent scans of the world: the target at the origin, the source at T_world_source.
struct ScanPair {
  AlignmentInput source;
  AlignmentInput target;
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();  // ground truth
};

inline ScanPair makeScanPair(std::size_t points_per_scan, std::uint32_t seed, const Eigen::Isometry3d& T_world_source,
                             double sigma_m = 0.03, bool with_surface_points = true) {
  std::mt19937 rng(seed);
  ScanPair pair;
  const auto target_pts = sampleWorld(points_per_scan, sigma_m, rng);
  const auto source_pts = sampleWorld(points_per_scan, sigma_m, rng);
  pair.target.cloud = toCloud(target_pts, Eigen::Isometry3d::Identity());
  pair.source.cloud = toCloud(source_pts, T_world_source);
  if (with_surface_points) {
    pair.target.surface_points = surfacePoints(*pair.target.cloud);
    pair.source.surface_points = surfacePoints(*pair.source.cloud);
  }
  pair.T_target_source = T_world_source;
  return pair;
}

inline Eigen::Isometry3d planarPose(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  return T;
}

}  // namespace rslam::quality::testing
