#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include <cmath>
#include <stdexcept>

#include "rslam/registration/pcl_gicp.hpp"

namespace rslam::gicp {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Exposes PCL's iteration counter (protected in the base class).
class Gicp : public pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  int iterations() const { return nr_iterations_; }
};

Cloud::Ptr toPcl(const RadarCloud& c) {
  Cloud::Ptr out(new Cloud);
  out->reserve(c.size());
  for (const auto& p : c.xyz_m)
    if (p.allFinite()) out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return out;
}

Eigen::Isometry3d toPlanar(const Eigen::Isometry3d& T) { return Pose2::fromIsometry3(T).toIsometry3(); }

Eigen::Matrix<double, 3, 6> pointJacobian(const Eigen::Matrix3d& R, const Eigen::Vector3d& m) {
  Eigen::Matrix<double, 3, 6> J;
  Eigen::Matrix3d skew;
  skew << 0, -m.z(), m.y(), m.z(), 0, -m.x(), -m.y(), m.x(), 0;
  J.leftCols<3>() = R;
  J.rightCols<3>() = -R * skew;
  return J;
}

// Point-to-plane conditioning at T: each source point within the correspondence distance of the
// target contributes n nᵀ-projected Jacobians, n the smallest principal axis of its k nearest
// target points (planar: the normal in the x-y plane).
Conditioning conditioningAt(const Eigen::Isometry3d& T, const Cloud& src, const Cloud& tgt,
                            const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const GicpOptions& o) {
  const int k = std::max(3, o.covariance_neighbours);
  std::vector<int> idx(static_cast<std::size_t>(k));
  std::vector<float> d2(static_cast<std::size_t>(k));
  const double max_d2 = o.max_correspondence_distance_m * o.max_correspondence_distance_m;
  Mat6 H = Mat6::Zero();
  std::vector<Eigen::Vector3d> means;
  means.reserve(src.size());
  const Eigen::Matrix3d R = T.linear();
  for (const auto& p : src.points) {
    const Eigen::Vector3d m(p.x, p.y, p.z);
    means.push_back(o.dof == 2 ? Eigen::Vector3d(m.x(), m.y(), 0.0) : m);
    const Eigen::Vector3d q = T * m;
    const pcl::PointXYZ query(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    const int found = tree.nearestKSearch(query, k, idx, d2);
    if (found < 3 || d2[0] > max_d2) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i = 0; i < found; ++i)
      mean += tgt.points[static_cast<std::size_t>(idx[i])].getVector3fMap().cast<double>();
    mean /= found;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int i = 0; i < found; ++i) {
      const Eigen::Vector3d d = tgt.points[static_cast<std::size_t>(idx[i])].getVector3fMap().cast<double>() - mean;
      C += d * d.transpose();
    }
    if (o.dof == 2) {
      C.row(2).setZero();
      C.col(2).setZero();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    // Planar: the z axis has eigenvalue 0 and must not be the normal; take the smaller x-y axis.
    Eigen::Vector3d n = es.eigenvectors().col(o.dof == 2 ? 1 : 0);
    if (o.dof == 2) {
      n.z() = 0.0;
      if (n.norm() < 1e-9) continue;
      n.normalize();
    }
    const Eigen::Matrix<double, 1, 6> Jn = n.transpose() * pointJacobian(R, m);
    H.noalias() += Jn.transpose() * Jn;
  }
  return analyseConditioning(H, o.dof == 2, characteristicLength(means), o.degeneracy.threshold, o.degeneracy.coupled);
}

}  // namespace

RegistrationResult alignGicp(const RadarCloud& source, const RadarCloud& target,
                             const Eigen::Isometry3d& initial_guess_target_source, const GicpOptions& o) {
  if (o.dof != 2 && o.dof != 3) throw std::invalid_argument("PCL GICP: dof must be 2 or 3");
  RegistrationResult r;
  r.T_target_source = o.dof == 2 ? toPlanar(initial_guess_target_source) : initial_guess_target_source;
  r.information = Mat6::Zero();
  const Cloud::Ptr src = toPcl(source), tgt = toPcl(target);
  r.source_size = static_cast<int>(src->size());
  r.target_size = static_cast<int>(tgt->size());
  const std::size_t min_points = static_cast<std::size_t>(std::max(o.covariance_neighbours, 6));
  if (src->size() < min_points || tgt->size() < min_points) return r;

  Gicp gicp;
  gicp.setInputSource(src);
  gicp.setInputTarget(tgt);
  gicp.setMaxCorrespondenceDistance(o.max_correspondence_distance_m);
  gicp.setMaximumIterations(o.max_iterations);
  gicp.setTransformationEpsilon(o.transformation_epsilon);
  gicp.setEuclideanFitnessEpsilon(o.euclidean_fitness_epsilon);
  gicp.setCorrespondenceRandomness(o.covariance_neighbours);
  Cloud aligned;
  gicp.align(aligned, r.T_target_source.matrix().cast<float>());
  r.iterations = gicp.iterations();

  Eigen::Isometry3d T(gicp.getFinalTransformation().cast<double>());
  if (o.dof == 2) T = toPlanar(T);
  if (!T.matrix().allFinite()) return r;

  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(tgt);
  Conditioning cond = conditioningAt(T, *src, *tgt, tree, o);
  if (o.degeneracy.remap && cond.degenerate()) {
    T = remapToObservable(cond, r.T_target_source, T);
    if (o.dof == 2) T = toPlanar(T);
    cond = conditioningAt(T, *src, *tgt, tree, o);
    cond.remapped = cond.degenerate();
  }

  // Correspondences, fitness and information at the (possibly projected) solution, counted the
  // same way for every method: nearest target point within the correspondence distance.
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  const double max_d2 = o.max_correspondence_distance_m * o.max_correspondence_distance_m;
  double sum_d2 = 0.0;
  int n = 0;
  Mat6 H = Mat6::Zero();
  const Eigen::Matrix3d R = T.linear();
  for (const auto& p : src->points) {
    const Eigen::Vector3d m(p.x, p.y, p.z);
    const Eigen::Vector3d q = T * m;
    const pcl::PointXYZ query(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    if (tree.nearestKSearch(query, 1, idx, d2) != 1 || d2[0] > max_d2) continue;
    sum_d2 += d2[0];
    ++n;
    const Eigen::Matrix<double, 3, 6> J = pointJacobian(R, m);
    H.noalias() += J.transpose() * J;
  }
  if (o.dof == 2)
    for (int k : {2, 3, 4}) {
      H.row(k).setZero();
      H.col(k).setZero();
      H(k, k) = o.planar_fixed_axis_information;
    }
  r.T_target_source = T;
  r.correspondences = n;
  r.final_cost = n > 0 ? sum_d2 / n : 0.0;
  r.conditioning = cond;
  r.information = observableInformation(cond, H);
  r.converged = gicp.hasConverged() && n > 0;
  return r;
}

}  // namespace rslam::gicp
