// CFEAR oriented surface points: normals of synthetic planes (3D) and walls (2D), orientation
// towards the sensor, and the rejections (too few points, degenerate shapes, zero weights).
#include <gtest/gtest.h>

#include <random>

#include "rslam/surface_points/surface_points.hpp"

using namespace rslam::surface;

namespace {

// Noisy samples of the plane through `centre` with normal `n`, over a side × side patch.
std::vector<Eigen::Vector3d> planePoints(const Eigen::Vector3d& centre, const Eigen::Vector3d& n, int count,
                                         double side_m, double noise_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 * side_m, 0.5 * side_m);
  std::normal_distribution<double> noise(0.0, noise_m);
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < count; ++i) pts.push_back(centre + u(rng) * a + u(rng) * b + noise(rng) * n);
  return pts;
}

}  // namespace

TEST(SurfacePoints3d, PlaneGivesItsNormalTowardsTheSensor) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const Eigen::Vector3d centre(10.0, 2.0, -1.0);
  const auto pts = planePoints(centre, n, 600, 8.0, 0.03, 1);
  const std::vector<double> intensity(pts.size(), 30.0);
  const auto sps = computeSurfacePoints3d(pts, intensity, Eigen::Vector3d::Zero(), SurfacePointOptions{});
  ASSERT_GE(sps.size(), 4u);
  for (const auto& sp : sps) {
    EXPECT_GT(std::abs(sp.normal.dot(n)), 0.99);
    EXPECT_GT(sp.normal.dot(Eigen::Vector3d::Zero() - sp.mean_m), 0.0);  // faces the sensor
    EXPECT_NEAR(sp.normal.norm(), 1.0, 1e-9);
    EXPECT_NEAR((sp.mean_m - centre).dot(n), 0.0, 0.05);  // on the plane
    EXPECT_GE(sp.count, 6);
    EXPECT_GT(sp.planarity, std::log(1.0 + 0.5 * 100.0));  // flat: λmax/λmin ≫ 1
    EXPECT_TRUE(sp.covariance.allFinite());
  }
  // Sensor on the other side: normals flip.
  const auto flipped = computeSurfacePoints3d(pts, intensity, centre + 20.0 * n, SurfacePointOptions{});
  ASSERT_EQ(flipped.size(), sps.size());
  for (std::size_t i = 0; i < sps.size(); ++i) EXPECT_NEAR(flipped[i].normal.dot(sps[i].normal), -1.0, 1e-9);
}

TEST(SurfacePoints3d, IntensityWeightingPullsTheMean) {
  // Two parallel layers 0.4 m apart; the strong one dominates the weighted mean.
  auto low = planePoints(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::UnitX(), 200, 4.0, 0.02, 2);
  auto high = planePoints(Eigen::Vector3d(5.4, 0, 0), Eigen::Vector3d::UnitX(), 200, 4.0, 0.02, 3);
  std::vector<Eigen::Vector3d> pts = low;
  pts.insert(pts.end(), high.begin(), high.end());
  std::vector<double> intensity(400, 11.0);
  std::fill(intensity.begin() + 200, intensity.end(), 50.0);
  SurfacePointOptions o;
  o.intensity_min = 10.0;
  const auto w = computeSurfacePoints3d(pts, intensity, Eigen::Vector3d::Zero(), o);
  o.intensity_weighting = false;
  const auto u = computeSurfacePoints3d(pts, intensity, Eigen::Vector3d::Zero(), o);
  ASSERT_FALSE(w.empty());
  ASSERT_FALSE(u.empty());
  EXPECT_GT(w.front().mean_m.x(), 5.35);
  EXPECT_NEAR(u.front().mean_m.x(), 5.2, 0.05);
  // Everything at or below intensity_min carries no weight: no surface points.
  std::vector<double> weak(pts.size(), 10.0);
  o.intensity_weighting = true;
  EXPECT_TRUE(computeSurfacePoints3d(pts, weak, Eigen::Vector3d::Zero(), o).empty());
}

TEST(SurfacePoints3d, TooFewPointsGiveNone) {
  const auto pts = planePoints(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::UnitX(), 5, 1.0, 0.02, 4);
  EXPECT_TRUE(computeSurfacePoints3d(pts, {}, Eigen::Vector3d::Zero(), SurfacePointOptions{}).empty());
  EXPECT_TRUE(computeSurfacePoints3d({}, {}, Eigen::Vector3d::Zero(), SurfacePointOptions{}).empty());
  // Sparse: 20 points, but never 6 within 3 m of each other.
  std::vector<Eigen::Vector3d> sparse;
  for (int i = 0; i < 20; ++i) sparse.emplace_back(10.0 * i, 0.0, 0.0);
  EXPECT_TRUE(computeSurfacePoints3d(sparse, {}, Eigen::Vector3d::Zero(), SurfacePointOptions{}).empty());
}

TEST(SurfacePoints3d, DegenerateShapesAreRejected) {
  // An exact plane (λmin = 0) and a thin line are not valid Gaussians.
  const auto exact = planePoints(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::UnitX(), 200, 4.0, 0.0, 5);
  EXPECT_TRUE(computeSurfacePoints3d(exact, {}, Eigen::Vector3d::Zero(), SurfacePointOptions{}).empty());
  std::vector<Eigen::Vector3d> line;
  std::mt19937_64 rng(6);
  std::normal_distribution<double> tiny(0.0, 1e-4);
  for (int i = 0; i < 100; ++i) line.emplace_back(0.05 * i, tiny(rng), tiny(rng));
  EXPECT_TRUE(computeSurfacePoints3d(line, {}, Eigen::Vector3d(0, 0, 5), SurfacePointOptions{}).empty());
}

TEST(SurfacePoints3d, RadarCloudAndDeterminism) {
  const auto pts = planePoints(Eigen::Vector3d(0, 0, -1.5), Eigen::Vector3d::UnitZ(), 500, 10.0, 0.03, 7);
  rslam::RadarCloud c;
  for (const auto& p : pts) c.push_back(p.cast<float>(), 0.f, 20.f);
  c.push_back(Eigen::Vector3f(std::nanf(""), 0.f, 0.f), 0.f, 20.f);  // ignored
  const auto a = computeSurfacePoints3d(c, Eigen::Vector3d::Zero(), SurfacePointOptions{});
  const auto b = computeSurfacePoints3d(c, Eigen::Vector3d::Zero(), SurfacePointOptions{});
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].mean_m, b[i].mean_m);
    EXPECT_GT(a[i].normal.z(), 0.99);  // ground below the sensor: normal points up
  }
  SurfacePointOptions dense;
  dense.voxel_factor = 2.0;  // voxel r/2: more centres
  EXPECT_GT(computeSurfacePoints3d(c, Eigen::Vector3d::Zero(), dense).size(), a.size());
}

TEST(SurfacePoints2d, WallGivesItsNormal) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> along(-6.0, 6.0);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(along(rng), 5.0 + noise(rng));  // wall y = 5
  const std::vector<double> intensity(pts.size(), 80.0);
  SurfacePointOptions o;
  o.intensity_min = 60.0;  // CFEAR z_min for Navtech intensities
  const auto sps = computeSurfacePoints2d(pts, intensity, Eigen::Vector2d::Zero(), o);
  ASSERT_GE(sps.size(), 3u);
  for (const auto& sp : sps) {
    EXPECT_LT(sp.normal.y(), -0.999);  // towards the sensor at the origin
    EXPECT_NEAR(sp.mean_m.y(), 5.0, 0.02);
    EXPECT_GE(sp.count, 6);
    const auto s3 = toSurfacePoint3(sp);
    EXPECT_GT(s3.covariance.determinant(), 0.0);
    EXPECT_EQ(s3.mean_m.z(), 0.0);
  }
  EXPECT_TRUE(computeSurfacePoints2d({pts.begin(), pts.begin() + 5}, {}, Eigen::Vector2d::Zero(), o).empty());
}

TEST(SurfacePoints, InvalidOptionsThrow) {
  SurfacePointOptions o;
  o.radius_m = 0.0;
  EXPECT_THROW(computeSurfacePoints3d({}, {}, Eigen::Vector3d::Zero(), o), std::invalid_argument);
  EXPECT_THROW(
      computeSurfacePoints3d({Eigen::Vector3d::Zero()}, {1.0, 2.0}, Eigen::Vector3d::Zero(), SurfacePointOptions{}),
      std::invalid_argument);
}
