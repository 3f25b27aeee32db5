// The CFEAR registration's Ceres residuals and small helpers, kept out of cfear_registration.cpp
// for its length; included by that one translation unit only (everything here has internal
// linkage), so the heavy Ceres templates are still instantiated once.
#pragma once
#include <ceres/ceres.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "rslam/registration/cfear_registration.hpp"

namespace rslam::cfear {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// nanoflann reads the target means through this adaptor; the points live in TargetSet::Impl.
struct MeanCloud {
  std::vector<std::array<double, 3>> xyz;
  std::size_t kdtree_get_point_count() const { return xyz.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return xyz[i][d]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

template <int D>
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, MeanCloud>, MeanCloud, D, std::uint32_t>;

// Whitening S (SᵀS = Σ'⁻¹) of Σ' = λ I + Σ: S = Lᵀ with L the Cholesky factor of Σ'⁻¹. Eigenvalues
// are floored first so that λ = 0 with a degenerate Σ still gives a finite matrix.
template <int D>
Eigen::Matrix<double, D, D> whitening(const Eigen::Matrix<double, D, D>& cov, double lambda) {
  using M = Eigen::Matrix<double, D, D>;
  const M reg = cov + lambda * M::Identity();
  Eigen::SelfAdjointEigenSolver<M> es(0.5 * (reg + reg.transpose()));
  const auto eval = es.eigenvalues().cwiseMax(1e-9);
  const M inv = es.eigenvectors() * eval.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  Eigen::LLT<M> llt(0.5 * (inv + inv.transpose()));
  return llt.matrixL().transpose();
}

// A source point reduced to what registration needs (dof 2: z components are 0).
struct SourcePoint {
  Eigen::Vector3d mean;
  Eigen::Vector3d normal;
  double planarity;
  int count;
};

// One residual: r = A (T μ_s − μ_t) with A = I (p2p), n_tᵀ (p2l) or S (p2d); rows of A beyond
// `rows` are unused.
struct Correspondence {
  Eigen::Vector3d source_mean;
  Eigen::Vector3d target_mean;
  Eigen::Vector3d target_normal;  // unit, common frame (the conditioning's point-to-plane Jacobian)
  Eigen::Matrix3d A;
  int rows = 1;
  double weight = 1.0;
};

// ---- 2D cost functions with analytic Jacobians (the odometry hot path) ----------------------
// Parameters [x, y, yaw]; p = R(yaw) μ_s + t.
template <int Rows>
class PlanarResidual : public ceres::SizedCostFunction<Rows, 3> {
 public:
  PlanarResidual(const Correspondence& c)
      : mu_s_(c.source_mean.head<2>()), mu_t_(c.target_mean.head<2>()), A_(c.A.topLeftCorner<Rows, 2>()) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* x = parameters[0];
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    const Eigen::Vector2d p(c * mu_s_.x() - s * mu_s_.y() + x[0], s * mu_s_.x() + c * mu_s_.y() + x[1]);
    Eigen::Map<Eigen::Matrix<double, Rows, 1>> r(residuals);
    r = A_ * (p - mu_t_);
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Rows, 3, Eigen::RowMajor>> J(jacobians[0]);
      const Eigen::Vector2d dp_dyaw(-s * mu_s_.x() - c * mu_s_.y(), c * mu_s_.x() - s * mu_s_.y());
      J.template leftCols<2>() = A_;
      J.col(2) = A_ * dp_dyaw;
    }
    return true;
  }

 private:
  Eigen::Vector2d mu_s_, mu_t_;
  Eigen::Matrix<double, Rows, 2> A_;
};

// ---- 3D cost functions (autodiff): translation t[3], unit quaternion q[4] (x, y, z, w) ------
template <int Rows>
struct SpatialResidual {
  explicit SpatialResidual(const Correspondence& c)
      : mu_s_(c.source_mean), mu_t_(c.target_mean), A_(c.A.topRows<Rows>()) {}

  template <typename T>
  bool operator()(const T* t, const T* q, T* out) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> trans(t);
    Eigen::Map<const Eigen::Quaternion<T>> rot(q);
    const Eigen::Matrix<T, 3, 1> p = rot * mu_s_.cast<T>() + trans;
    Eigen::Map<Eigen::Matrix<T, Rows, 1>> r(out);
    r = A_.template cast<T>() * (p - mu_t_.template cast<T>());
    return true;
  }

  Eigen::Vector3d mu_s_, mu_t_;
  Eigen::Matrix<double, Rows, 3> A_;
};

// The motion prior's residual, planar: S₃ [R_pᵀ (t − t_p); wrap(yaw − yaw_p)].
class PlanarPriorResidual : public ceres::SizedCostFunction<3, 3> {
 public:
  PlanarPriorResidual(const Pose2& prior, const Eigen::Matrix3d& S) : prior_(prior), S_(S) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* x = parameters[0];
    const double c = std::cos(prior_.yaw_rad), s = std::sin(prior_.yaw_rad);
    const double dx = x[0] - prior_.x_m, dy = x[1] - prior_.y_m;
    const Eigen::Vector3d e(c * dx + s * dy, -s * dx + c * dy, std::remainder(x[2] - prior_.yaw_rad, 2.0 * M_PI));
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = S_ * e;
    if (jacobians && jacobians[0]) {
      Eigen::Matrix3d de;
      de << c, s, 0, -s, c, 0, 0, 0, 1;
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> J(jacobians[0]);
      J = S_ * de;
    }
    return true;
  }

 private:
  Pose2 prior_;
  Eigen::Matrix3d S_;
};

// The motion prior's residual, 3D: S [R_pᵀ (t − t_p); 2 vec(q_p⁻¹ q)] (the rotation vector to
// first order, sign-fixed so that q and −q give the same residual).
struct SpatialPriorResidual {
  SpatialPriorResidual(const Eigen::Isometry3d& prior, const Eigen::Matrix<double, 6, 6>& S)
      : t_p_(prior.translation()), q_p_(Eigen::Quaterniond(prior.linear()).normalized()), S_(S) {}

  template <typename T>
  bool operator()(const T* t, const T* q, T* out) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> trans(t);
    Eigen::Map<const Eigen::Quaternion<T>> rot(q);
    const Eigen::Quaternion<T> qp = q_p_.cast<T>();
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() = qp.conjugate() * (trans - t_p_.cast<T>());
    const Eigen::Quaternion<T> dq = qp.conjugate() * rot;
    const T sign = dq.w() < T(0) ? T(-1) : T(1);
    e.template tail<3>() = T(2) * sign * dq.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(out);
    r = S_.cast<T>() * e;
    return true;
  }

  Eigen::Vector3d t_p_;
  Eigen::Quaterniond q_p_;
  Eigen::Matrix<double, 6, 6> S_;
};

// Derivative ρ'(s) of the robust loss at squared residual norm s (for the information matrix).
double lossDerivative(Loss loss, double scale, double s) {
  switch (loss) {
    case Loss::Huber: {
      const double b = scale * scale;
      return s <= b ? 1.0 : scale / std::sqrt(s);
    }
    case Loss::Cauchy:
      return 1.0 / (1.0 + s / (scale * scale));
    case Loss::None:
      return 1.0;
  }
  return 1.0;
}

Eigen::Isometry3d planarPose(double x, double y, double yaw) { return Pose2{x, y, yaw}.toIsometry3(); }

// Projects a pose onto the plane (x, y, yaw); z, roll and pitch are dropped.
Eigen::Isometry3d toPlanar(const Eigen::Isometry3d& T) { return Pose2::fromIsometry3(T).toIsometry3(); }

bool isFinite(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

}  // namespace

}  // namespace rslam::cfear
