#include "rslam/surface_points/surface_points.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <nanoflann.hpp>
#include <numeric>
#include <stdexcept>
#include <string>

namespace rslam::surface {

namespace {

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("SurfacePointOptions: " + what);
}

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
template <int D>
using Mat = Eigen::Matrix<double, D, D>;

template <int D>
struct PointSet {  // nanoflann dataset adaptor
  const std::vector<Vec<D>>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i](static_cast<Eigen::Index>(d)); }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

template <int D>
struct Gaussian {
  Vec<D> mean = Vec<D>::Zero();
  Vec<D> normal = Vec<D>::Zero();
  Mat<D> covariance = Mat<D>::Identity();
  double planarity = 0.0;
  int count = 0;
};

template <int D>
std::vector<Gaussian<D>> compute(const std::vector<Vec<D>>& input, const std::vector<double>& intensity,
                                 const Vec<D>& sensor_origin, const SurfacePointOptions& o) {
  validate(o);
  if (!intensity.empty() && intensity.size() != input.size())
    throw std::invalid_argument("computeSurfacePoints: " + std::to_string(intensity.size()) + " intensities for " +
                                std::to_string(input.size()) + " points");
  const bool weighted = o.intensity_weighting && !intensity.empty();

  std::vector<Vec<D>> pts;
  std::vector<double> weight;
  pts.reserve(input.size());
  weight.reserve(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (!input[i].allFinite()) continue;
    double w = 1.0;
    if (weighted) w = std::isfinite(intensity[i]) ? std::max(intensity[i] - o.intensity_min, 0.0) : 0.0;
    pts.push_back(input[i]);
    weight.push_back(w);
  }
  std::vector<Gaussian<D>> out;
  if (pts.size() < static_cast<std::size_t>(o.min_points)) return out;

  // Voxel centroids, in lexicographic voxel order so the output does not depend on hashing.
  const double voxel_m = o.radius_m / o.voxel_factor;
  using Key = std::array<std::int64_t, D>;
  std::vector<std::pair<Key, std::size_t>> keyed(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Key k;
    for (int d = 0; d < D; ++d)
      k[static_cast<std::size_t>(d)] = static_cast<std::int64_t>(std::floor(pts[i](d) / voxel_m));
    keyed[i] = {k, i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Vec<D>> centres;
  for (std::size_t a = 0; a < keyed.size();) {
    std::size_t b = a;
    Vec<D> sum = Vec<D>::Zero();
    while (b < keyed.size() && keyed[b].first == keyed[a].first) sum += pts[keyed[b++].second];
    centres.push_back(sum / static_cast<double>(b - a));
    a = b;
  }

  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointSet<D>>, PointSet<D>, D,
                                                   std::size_t>;
  const PointSet<D> dataset{pts};
  Tree tree(D, dataset, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  std::vector<std::pair<std::size_t, double>> matches;
  const nanoflann::SearchParams no_sort(32, 0.0f, false);
  const double radius2 = o.radius_m * o.radius_m;

  for (const Vec<D>& centre : centres) {
    matches.clear();
    tree.radiusSearch(centre.data(), radius2, matches, no_sort);
    if (matches.size() < static_cast<std::size_t>(o.min_points)) continue;
    double weight_sum = 0.0;
    for (const auto& m : matches) weight_sum += weight[m.first];
    if (!(weight_sum > 0.0)) continue;  // all returns at or below intensity_min: no evidence
    Vec<D> mean = Vec<D>::Zero();
    for (const auto& m : matches) mean += (weight[m.first] / weight_sum) * pts[m.first];
    Mat<D> cov = Mat<D>::Zero();
    for (const auto& m : matches) {
      const Vec<D> e = pts[m.first] - mean;
      cov.noalias() += (weight[m.first] / weight_sum) * e * e.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Mat<D>> eig(cov);
    if (eig.info() != Eigen::Success) continue;
    const double lambda_min = eig.eigenvalues()(0);
    const double lambda_max = eig.eigenvalues()(D - 1);
    if (!(lambda_min > 0.0)) continue;
    const double ratio = lambda_max / lambda_min;
    if (ratio > o.max_eigenvalue_ratio || !(cov.determinant() > o.min_determinant)) continue;
    Gaussian<D> g;
    g.mean = mean;
    g.covariance = cov;
    g.normal = eig.eigenvectors().col(0).normalized();
    if (g.normal.dot(sensor_origin - mean) < 0.0) g.normal = -g.normal;
    g.planarity = std::log(1.0 + 0.5 * ratio);
    g.count = static_cast<int>(matches.size());
    out.push_back(g);
  }
  return out;
}

}  // namespace

void validate(const SurfacePointOptions& o) {
  require(o.radius_m > 0.0 && std::isfinite(o.radius_m), "radius_m must be positive");
  require(o.voxel_factor > 0.0 && std::isfinite(o.voxel_factor), "voxel_factor must be positive");
  require(o.min_points >= 3, "min_points must be >= 3 (a covariance needs them)");
  require(o.max_eigenvalue_ratio >= 1.0, "max_eigenvalue_ratio must be >= 1");
  require(o.min_determinant >= 0.0, "min_determinant must be >= 0");
}

std::vector<SurfacePoint> computeSurfacePoints3d(const std::vector<Eigen::Vector3d>& points_m,
                                                 const std::vector<double>& intensity,
                                                 const Eigen::Vector3d& sensor_origin_m,
                                                 const SurfacePointOptions& options) {
  const auto gaussians = compute<3>(points_m, intensity, sensor_origin_m, options);
  std::vector<SurfacePoint> out;
  out.reserve(gaussians.size());
  for (const auto& g : gaussians) {
    SurfacePoint p;
    p.mean_m = g.mean;
    p.normal = g.normal;
    p.covariance = g.covariance;
    p.planarity = g.planarity;
    p.count = g.count;
    out.push_back(p);
  }
  return out;
}

std::vector<SurfacePoint> computeSurfacePoints3d(const RadarCloud& cloud, const Eigen::Vector3d& sensor_origin_m,
                                                 const SurfacePointOptions& options) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> intensity;
  pts.reserve(cloud.size());
  for (const auto& p : cloud.xyz_m) pts.push_back(p.cast<double>());
  if (cloud.power_db.size() == cloud.size()) {
    intensity.reserve(cloud.size());
    for (float v : cloud.power_db) intensity.push_back(static_cast<double>(v));
  }
  return computeSurfacePoints3d(pts, intensity, sensor_origin_m, options);
}

std::vector<SurfacePoint2d> computeSurfacePoints2d(const std::vector<Eigen::Vector2d>& points_m,
                                                   const std::vector<double>& intensity,
                                                   const Eigen::Vector2d& sensor_origin_m,
                                                   const SurfacePointOptions& options) {
  const auto gaussians = compute<2>(points_m, intensity, sensor_origin_m, options);
  std::vector<SurfacePoint2d> out;
  out.reserve(gaussians.size());
  for (const auto& g : gaussians) out.push_back({g.mean, g.normal, g.covariance, g.planarity, g.count});
  return out;
}

SurfacePoint toSurfacePoint3(const SurfacePoint2d& p) {
  SurfacePoint s;
  s.mean_m = Eigen::Vector3d(p.mean_m.x(), p.mean_m.y(), 0.0);
  s.normal = Eigen::Vector3d(p.normal.x(), p.normal.y(), 0.0);
  s.covariance.setZero();
  s.covariance.topLeftCorner<2, 2>() = p.covariance;
  s.covariance(2, 2) = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p.covariance).eigenvalues()(0);
  s.planarity = p.planarity;
  s.count = p.count;
  return s;
}

}  // namespace rslam::surface
