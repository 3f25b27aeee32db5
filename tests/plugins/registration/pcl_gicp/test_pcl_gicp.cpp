// PCL GICP baseline: recovers a known 6-DoF transform of a structured cloud (planar patches of a
// street sampled densely) and degrades cleanly on too-small clouds.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "rslam/registration/pcl_gicp.hpp"
#include "rslam/testing/synthetic_surfaces.hpp"

using namespace rslam;
using namespace rslam::testing;

namespace {

template <typename M>
double minEigenvalue(const M& m) {
  return Eigen::SelfAdjointEigenSolver<M>(m).eigenvalues().minCoeff();
}

// Points on the scene's planes seen from T_world_sensor, in the sensor frame, on a jittered grid
// (so the two views do not sample the same spots).
RadarCloud sampleCloud(const Eigen::Isometry3d& T_world_sensor, double spacing_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.5 * spacing_m, 0.5 * spacing_m);
  const Eigen::Isometry3d T_sensor_world = T_world_sensor.inverse();
  RadarCloud c;
  for (const auto& pl : streetScene3d()) {
    const double lu = pl.u.norm(), lv = pl.v.norm();
    for (double a = 0.5 * spacing_m; a < lu; a += spacing_m)
      for (double b = 0.5 * spacing_m; b < lv; b += spacing_m) {
        const double aa = std::clamp(a + jitter(rng), 0.0, lu), bb = std::clamp(b + jitter(rng), 0.0, lv);
        const Eigen::Vector3d p = pl.origin + aa / lu * pl.u + bb / lv * pl.v;
        c.push_back((T_sensor_world * p).cast<float>(), 0.0f, 50.0f);
      }
  }
  return c;
}

TEST(PclGicp, RecoversKnownTransformOnStructuredCloud) {
  const Eigen::Isometry3d T_true = pose3(0.4, -0.3, 0.1, 1.0, -1.5, 3.0);
  const RadarCloud target = sampleCloud(Eigen::Isometry3d::Identity(), 0.5, 1);
  const RadarCloud source = sampleCloud(T_true, 0.5, 2);
  ASSERT_GT(source.size(), 3000u);
  gicp::GicpOptions o;
  o.max_correspondence_distance_m = 1.5;
  const auto r = gicp::alignGicp(source, target, Eigen::Isometry3d::Identity(), o);
  ASSERT_TRUE(r.converged);
  EXPECT_LT(translationError(r.T_target_source, T_true), 0.03);
  EXPECT_LT(rotationErrorDeg(r.T_target_source, T_true), 0.2);
  EXPECT_GT(r.correspondences, static_cast<int>(source.size()) * 9 / 10);
  EXPECT_EQ(r.source_size, static_cast<int>(source.size()));
  EXPECT_EQ(r.target_size, static_cast<int>(target.size()));
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.final_cost, 0.1);  // mean squared inlier distance, m²
  EXPECT_GT(minEigenvalue(r.information), 0.0);

  // Same input, same output.
  const auto again = gicp::alignGicp(source, target, Eigen::Isometry3d::Identity(), o);
  EXPECT_EQ(again.T_target_source.matrix(), r.T_target_source.matrix());
}

TEST(PclGicp, TooSmallCloudsReturnGuess) {
  RadarCloud tiny;
  for (int i = 0; i < 5; ++i) tiny.push_back(Eigen::Vector3f(i, 0, 0), 0, 0);
  const RadarCloud big = sampleCloud(Eigen::Isometry3d::Identity(), 1.0, 1);
  const Eigen::Isometry3d guess = pose3(1, 2, 0, 0, 0, 10);
  using P = std::pair<const RadarCloud*, const RadarCloud*>;
  for (const auto& [s, t] : {P{&tiny, &big}, P{&big, &tiny}}) {
    const auto r = gicp::alignGicp(*s, *t, guess, gicp::GicpOptions{});
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.correspondences, 0);
    EXPECT_TRUE(r.T_target_source.isApprox(guess));
    EXPECT_TRUE(r.information.allFinite());
  }
}

}  // namespace
