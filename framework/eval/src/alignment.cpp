#include "rslam/eval/metrics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace rslam::eval {
namespace {

// Umeyama (1991): the rotation R, translation t and (optionally) scale c minimising
// Σ ‖y_i − (c R x_i + t)‖² for D-dimensional points (columns of X, Y).
template <int D>
void umeyama(const Eigen::Matrix<double, D, Eigen::Dynamic>& X, const Eigen::Matrix<double, D, Eigen::Dynamic>& Y,
             bool with_scale, Eigen::Matrix<double, D, D>& R, Eigen::Matrix<double, D, 1>& t, double& scale) {
  using MatD = Eigen::Matrix<double, D, D>;
  const double n = static_cast<double>(X.cols());
  const Eigen::Matrix<double, D, 1> mean_x = X.rowwise().mean();
  const Eigen::Matrix<double, D, 1> mean_y = Y.rowwise().mean();
  const Eigen::Matrix<double, D, Eigen::Dynamic> Xc = X.colwise() - mean_x;
  const Eigen::Matrix<double, D, Eigen::Dynamic> Yc = Y.colwise() - mean_y;
  const MatD covariance = Yc * Xc.transpose() / n;
  const Eigen::JacobiSVD<MatD> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // A reflection would fit better for some point sets; the sign fix keeps R a proper rotation.
  MatD S = MatD::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(D - 1, D - 1) = -1.0;
  R = svd.matrixU() * S * svd.matrixV().transpose();
  scale = 1.0;
  if (with_scale) {
    const double variance_x = Xc.squaredNorm() / n;
    if (!(variance_x > 0.0))
      throw std::invalid_argument("Sim(3) alignment: all estimate positions coincide, the scale is undefined");
    scale = (svd.singularValues().asDiagonal() * S).trace() / variance_x;
  }
  t = mean_y - scale * R * mean_x;
}

}  // namespace

std::string toString(Alignment alignment) {
  switch (alignment) {
    case Alignment::None:
      return "none";
    case Alignment::SE3:
      return "se3";
    case Alignment::SE2:
      return "se2";
    case Alignment::Sim3:
      return "sim3";
  }
  return "unknown";
}

Alignment parseAlignment(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto a : {Alignment::None, Alignment::SE3, Alignment::SE2, Alignment::Sim3})
    if (lower == toString(a)) return a;
  throw std::invalid_argument("expected an alignment none, se3, se2 or sim3, found \"" + name + "\"");
}

AlignmentResult alignPositions(const std::vector<Eigen::Vector3d>& est_positions,
                               const std::vector<Eigen::Vector3d>& gt_positions, Alignment alignment) {
  if (est_positions.size() != gt_positions.size())
    throw std::invalid_argument("alignment: expected as many estimate as ground-truth positions (" +
                                std::to_string(gt_positions.size()) + "), found " +
                                std::to_string(est_positions.size()));
  if (est_positions.empty()) throw std::invalid_argument("alignment: expected at least one position pair, found none");
  AlignmentResult result;
  result.method = alignment;
  const auto n = static_cast<Eigen::Index>(est_positions.size());
  if (alignment == Alignment::None) return result;

  if (alignment == Alignment::SE2) {
    Eigen::Matrix<double, 2, Eigen::Dynamic> X(2, n), Y(2, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      X.col(i) = est_positions[static_cast<std::size_t>(i)].head<2>();
      Y.col(i) = gt_positions[static_cast<std::size_t>(i)].head<2>();
    }
    Eigen::Matrix2d R;
    Eigen::Vector2d t;
    umeyama<2>(X, Y, false, R, t, result.scale);
    result.T_gt_est.linear().topLeftCorner<2, 2>() = R;
    result.T_gt_est.translation().head<2>() = t;
    return result;
  }

  Eigen::Matrix<double, 3, Eigen::Dynamic> X(3, n), Y(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    X.col(i) = est_positions[static_cast<std::size_t>(i)];
    Y.col(i) = gt_positions[static_cast<std::size_t>(i)];
  }
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  umeyama<3>(X, Y, alignment == Alignment::Sim3, R, t, result.scale);
  result.T_gt_est.linear() = R;
  result.T_gt_est.translation() = t;
  return result;
}

AteResult computeAte(const std::vector<PosePair>& pairs, Alignment alignment) {
  if (pairs.empty()) throw std::invalid_argument("ATE: expected at least one associated pose pair, found none");
  std::vector<Eigen::Vector3d> est, gt;
  est.reserve(pairs.size());
  gt.reserve(pairs.size());
  for (const auto& p : pairs) {
    est.push_back(p.T_world_base_est.translation());
    gt.push_back(p.T_world_base_gt.translation());
  }
  AteResult result;
  result.alignment = alignPositions(est, gt, alignment);
  result.count = pairs.size();
  result.errors_m.reserve(pairs.size());
  double sum_m = 0.0, sum_sq_m2 = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    Eigen::Vector3d d = gt[i] - result.alignment.apply(est[i]);
    if (alignment == Alignment::SE2) d.z() = 0.0;  // planar evaluation: errors in the xy-plane
    const double e = d.norm();
    result.errors_m.push_back(e);
    sum_m += e;
    sum_sq_m2 += e * e;
    result.max_m = std::max(result.max_m, e);
  }
  const double n = static_cast<double>(pairs.size());
  result.mean_m = sum_m / n;
  result.rmse_m = std::sqrt(sum_sq_m2 / n);
  std::vector<double> sorted = result.errors_m;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t mid = sorted.size() / 2;
  result.median_m = sorted.size() % 2 == 1 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return result;
}

}  // namespace rslam::eval
