// CFEAR oriented surface points (Adolfsson et al.): local Gaussians of a filtered radar cloud.
// A voxel grid of size r/f proposes centres (the centroid of each occupied voxel); all points
// within r of a centre form an intensity-weighted Gaussian, whose smallest-eigenvalue eigenvector
// is the surface normal (flipped towards the sensor). Elongated or collapsed Gaussians
// (λmax/λmin > max_eigenvalue_ratio, det ≤ min_determinant) are rejected.
// 3D for 4D-radar keyframe clouds, 2D for points extracted from spinning-radar polar scans.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "rslam/types.hpp"

namespace rslam::surface {

struct SurfacePointOptions {
  double radius_m = 3.0;      // r: neighbourhood radius (CFEAR-3: 3 m)
  double voxel_factor = 1.0;  // f: voxel size r/f; f > 1 gives more, overlapping surface points
  int min_points = 6;         // fewer neighbours give no surface point
  // Weights max(I − intensity_min, 0), normalised; uniform when intensity_weighting is false.
  bool intensity_weighting = true;
  double intensity_min = 0.0;
  double max_eigenvalue_ratio = 1e4;
  double min_determinant = 1e-5;
};

// Throws std::invalid_argument naming the first option outside its valid range.
void validate(const SurfacePointOptions& options);

// intensity: one per point, or empty (then uniform weights whatever intensity_weighting says).
// Non-finite points are ignored. Output order is deterministic (voxel order).
std::vector<SurfacePoint> computeSurfacePoints3d(const std::vector<Eigen::Vector3d>& points_m,
                                                 const std::vector<double>& intensity,
                                                 const Eigen::Vector3d& sensor_origin_m,
                                                 const SurfacePointOptions& options);
// The cloud's power_db is the intensity.
std::vector<SurfacePoint> computeSurfacePoints3d(const RadarCloud& cloud, const Eigen::Vector3d& sensor_origin_m,
                                                 const SurfacePointOptions& options);

struct SurfacePoint2d {
  Eigen::Vector2d mean_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  double planarity = 0.0;  // log(1 + (λmax/λmin)/2)
  int count = 0;
};

std::vector<SurfacePoint2d> computeSurfacePoints2d(const std::vector<Eigen::Vector2d>& points_m,
                                                   const std::vector<double>& intensity,
                                                   const Eigen::Vector2d& sensor_origin_m,
                                                   const SurfacePointOptions& options);

// Embeds a planar surface point in 3D (z = 0) for the SE(3) registration interfaces. The
// out-of-plane variance is set to the in-plane λmin so the Gaussian stays invertible and is as
// thin across the plane as across the surface.
SurfacePoint toSurfacePoint3(const SurfacePoint2d& p);

}  // namespace rslam::surface
