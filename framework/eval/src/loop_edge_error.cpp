#include "rslam/eval/loop_edge_error.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace rslam::eval {

LoopEdgeError loopEdgeError(const Eigen::Isometry3d& T_measured, const Eigen::Isometry3d& T_true,
                            const Eigen::Matrix<double, 6, 6>& information, double min_fraction) {
  LoopEdgeError e;
  const Eigen::Vector3d dt = T_measured.translation() - T_true.translation();
  e.translation_m = dt.norm();
  e.rotation_deg = Eigen::AngleAxisd(T_true.linear().transpose() * T_measured.linear()).angle() * 180.0 / M_PI;
  const Eigen::Matrix3d H = 0.5 * (information.topLeftCorner<3, 3>() + information.topLeftCorner<3, 3>().transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(H);
  const double largest = es.eigenvalues().maxCoeff();
  if (!(largest > 0.0)) return e;  // constrains no translation (or not finite): no constrained error
  double sq = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (es.eigenvalues()[i] < min_fraction * largest) continue;
    ++e.constrained_translation_dof;
    const double along = es.eigenvectors().col(i).dot(dt);
    sq += along * along;
  }
  e.constrained_translation_m = std::sqrt(sq);
  return e;
}

}  // namespace rslam::eval
