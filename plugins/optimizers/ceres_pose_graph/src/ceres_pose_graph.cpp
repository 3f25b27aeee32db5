#include "rslam/pose_graph/ceres_pose_graph.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace rslam::pose_graph {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Square root of an information matrix: S with SᵀS = Ω, so that ‖S r‖² = rᵀΩr.
template <int N>
Eigen::Matrix<double, N, N> sqrtInformation(const Eigen::Matrix<double, N, N>& info) {
  using M = Eigen::Matrix<double, N, N>;
  Eigen::LLT<M> llt(info);
  if (llt.info() == Eigen::Success) return llt.matrixL().transpose();
  // Positive semi-definite (a measured loop edge with no information along a tunnel's axis):
  // S = Λ^½ Vᵀ, so SᵀS = info and the unobserved directions add nothing to the cost.
  Eigen::SelfAdjointEigenSolver<M> es(0.5 * (info + info.transpose()));
  if (es.info() != Eigen::Success || es.eigenvalues().minCoeff() < -1e-9 * std::max(1.0, es.eigenvalues().maxCoeff()))
    throw std::invalid_argument("pose graph: an edge information matrix is not positive semi-definite");
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

struct RelativePose3Error {
  RelativePose3Error(const Eigen::Isometry3d& T_ab, const Mat6& sqrt_info)
      : p_ab_(T_ab.translation()), q_ab_(Eigen::Quaterniond(T_ab.linear()).normalized()), sqrt_info_(sqrt_info) {}

  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* out) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(pa), p_b(pb);
    Eigen::Map<const Eigen::Quaternion<T>> q_a(qa), q_b(qb);
    const Eigen::Quaternion<T> q_a_inv = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab_est = q_a_inv * q_b;
    const Eigen::Matrix<T, 3, 1> p_ab_est = q_a_inv * (p_b - p_a);
    const Eigen::Quaternion<T> dq = q_ab_.template cast<T>() * q_ab_est.conjugate();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(out);
    r.template head<3>() = p_ab_est - p_ab_.template cast<T>();
    r.template tail<3>() = T(2.0) * dq.vec();
    r.applyOnTheLeft(sqrt_info_.template cast<T>());
    return true;
  }

  Eigen::Vector3d p_ab_;
  Eigen::Quaterniond q_ab_;
  Mat6 sqrt_info_;
};

template <typename T>
T wrapAngle(const T& a) {
  using std::atan2, std::cos, std::sin;
  return atan2(sin(a), cos(a));
}

struct RelativePose2Error {
  RelativePose2Error(double dx, double dy, double dyaw, const Eigen::Matrix3d& sqrt_info)
      : dx_(dx), dy_(dy), dyaw_(dyaw), sqrt_info_(sqrt_info) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* out) const {
    using std::cos, std::sin;
    const T c = cos(a[2]), s = sin(a[2]);
    const T ex = c * (b[0] - a[0]) + s * (b[1] - a[1]);
    const T ey = -s * (b[0] - a[0]) + c * (b[1] - a[1]);
    Eigen::Matrix<T, 3, 1> r(ex - T(dx_), ey - T(dy_), wrapAngle(b[2] - a[2] - T(dyaw_)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> residual(out);
    residual = sqrt_info_.template cast<T>() * r;
    return true;
  }

  double dx_, dy_, dyaw_;
  Eigen::Matrix3d sqrt_info_;
};

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

ceres::LossFunction* makeLoss(const Options& o) {
  if (o.loop_loss == "cauchy") return new ceres::CauchyLoss(o.loop_loss_scale);
  if (o.loop_loss == "huber") return new ceres::HuberLoss(o.loop_loss_scale);
  if (o.loop_loss == "none") return nullptr;
  throw std::invalid_argument("pose graph: loop_loss must be cauchy, huber or none, not '" + o.loop_loss + "'");
}

}  // namespace

Summary optimize(PoseGraph& graph, const Options& options) {
  Summary summary;
  if (graph.nodes.size() < 2 || graph.edges.empty()) {
    summary.usable = true;
    summary.message = "nothing to optimise";
    return summary;
  }
  std::map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) index[graph.nodes[i].id] = i;
  auto lookup = [&](std::int64_t id) {
    auto it = index.find(id);
    if (it == index.end())
      throw std::invalid_argument("pose graph: an edge names node " + std::to_string(id) +
                                  ", which is not in the graph");
    return it->second;
  };

  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const std::size_t n = graph.nodes.size();
  std::vector<Eigen::Vector3d> positions(n);
  std::vector<Eigen::Quaterniond> rotations(n);
  std::vector<Eigen::Vector3d> planar(n);  // x, y, yaw
  for (std::size_t i = 0; i < n; ++i) {
    const auto& T = graph.nodes[i].T_world_node;
    positions[i] = T.translation();
    rotations[i] = Eigen::Quaterniond(T.linear()).normalized();
    planar[i] = Eigen::Vector3d(T.translation().x(), T.translation().y(), yawOf(T.linear()));
  }

  for (const auto& e : graph.edges) {
    const std::size_t a = lookup(e.from_id), b = lookup(e.to_id);
    ceres::LossFunction* loss = e.kind == PoseGraphEdge::Kind::Loop ? makeLoss(options) : nullptr;
    if (options.planar) {
      Eigen::Matrix3d info;
      const int idx[3] = {0, 1, 5};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) info(r, c) = e.information(idx[r], idx[c]);
      const auto& t = e.T_from_to.translation();
      auto* cost = new ceres::AutoDiffCostFunction<RelativePose2Error, 3, 3, 3>(
          new RelativePose2Error(t.x(), t.y(), yawOf(e.T_from_to.linear()), sqrtInformation<3>(info)));
      problem.AddResidualBlock(cost, loss, planar[a].data(), planar[b].data());
    } else {
      auto* cost = new ceres::AutoDiffCostFunction<RelativePose3Error, 6, 3, 4, 3, 4>(
          new RelativePose3Error(e.T_from_to, sqrtInformation<6>(e.information)));
      problem.AddResidualBlock(cost, loss, positions[a].data(), rotations[a].coeffs().data(), positions[b].data(),
                               rotations[b].coeffs().data());
    }
  }
  if (!options.planar) {
    for (std::size_t i = 0; i < n; ++i)
      if (problem.HasParameterBlock(rotations[i].coeffs().data()))
        problem.SetManifold(rotations[i].coeffs().data(), new ceres::EigenQuaternionManifold);
    if (problem.HasParameterBlock(positions[0].data())) {
      problem.SetParameterBlockConstant(positions[0].data());
      problem.SetParameterBlockConstant(rotations[0].coeffs().data());
    }
  } else if (problem.HasParameterBlock(planar[0].data())) {
    problem.SetParameterBlockConstant(planar[0].data());
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = options.threads;
  solver.minimizer_progress_to_stdout = false;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary s;
  ceres::Solve(solver, &problem, &s);
  summary.usable = s.IsSolutionUsable();
  summary.iterations = static_cast<int>(s.iterations.size());
  summary.initial_cost = s.initial_cost;
  summary.final_cost = s.final_cost;
  summary.message = s.BriefReport();
  if (!summary.usable) return summary;

  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Isometry3d& T = graph.nodes[i].T_world_node;
    if (options.planar) {
      // Apply the yaw correction, keep the node's own roll, pitch and height.
      const double dyaw = planar[i].z() - yawOf(T.linear());
      T.linear() = Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
      T.translation().x() = planar[i].x();
      T.translation().y() = planar[i].y();
    } else {
      T.linear() = rotations[i].normalized().toRotationMatrix();
      T.translation() = positions[i];
    }
  }
  return summary;
}

}  // namespace rslam::pose_graph
