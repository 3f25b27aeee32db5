#include "rslam/registration/cfear_registration.hpp"

#include "cfear_residuals.hpp"  // residuals and helpers (internal linkage, this file only)

#include <ceres/ceres.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rslam::cfear {

Cost parseCost(const std::string& name) {
  if (name == "p2p") return Cost::PointToPoint;
  if (name == "p2l") return Cost::PointToLine;
  if (name == "p2d") return Cost::PointToDistribution;
  throw std::invalid_argument("CFEAR registration: cost must be p2p, p2l or p2d, not '" + name + "'");
}

Loss parseLoss(const std::string& name) {
  if (name == "huber") return Loss::Huber;
  if (name == "cauchy") return Loss::Cauchy;
  if (name == "none") return Loss::None;
  throw std::invalid_argument("CFEAR registration: loss must be huber, cauchy or none, not '" + name + "'");
}

double similarity(double x, double y) {
  const double sum = x + y;
  if (!(sum > 0.0)) return 0.0;
  return 2.0 * std::min(x, y) / sum;
}

// ---- TargetSet --------------------------------------------------------------------------------

struct TargetSet::Impl {
  int dof = 2;
  std::vector<Eigen::Vector3d> mean, normal;
  std::vector<Eigen::Matrix3d> whitening;  // p2d only (top-left 2×2 used for dof 2)
  std::vector<double> planarity;
  std::vector<int> count;
  MeanCloud cloud;
  std::unique_ptr<KdTree<2>> tree2;
  std::unique_ptr<KdTree<3>> tree3;

  // Nearest target mean to p; false when the set is empty or it is farther than radius.
  bool nearest(const Eigen::Vector3d& p, double radius_m, std::uint32_t& index) const {
    if (mean.empty()) return false;
    double d2 = 0.0;
    std::size_t found = 0;
    if (dof == 2)
      found = tree2->knnSearch(p.data(), 1, &index, &d2);
    else
      found = tree3->knnSearch(p.data(), 1, &index, &d2);
    return found == 1 && d2 <= radius_m * radius_m;
  }
};

TargetSet::TargetSet(const std::vector<SurfacePoint>& points, const Eigen::Isometry3d& T_common_target,
                     const RegistrationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (options.dof != 2 && options.dof != 3)
    throw std::invalid_argument("CFEAR registration: dof must be 2 or 3, got " + std::to_string(options.dof));
  Impl& s = *impl_;
  s.dof = options.dof;
  const bool planar = options.dof == 2;
  const Eigen::Isometry3d T = planar ? toPlanar(T_common_target) : T_common_target;
  const Eigen::Matrix3d R = T.linear();
  const bool p2d = options.cost == Cost::PointToDistribution;
  for (const auto& sp : points) {
    Eigen::Vector3d m = T * sp.mean_m;
    Eigen::Vector3d n = R * sp.normal;
    if (planar) {
      m.z() = 0.0;
      n.z() = 0.0;
    }
    // A point without a usable normal cannot pass the normal gate; skip it here once.
    if (!m.allFinite() || !n.allFinite() || n.norm() < 1e-6) continue;
    n.normalize();
    s.mean.push_back(m);
    s.normal.push_back(n);
    s.planarity.push_back(sp.planarity);
    s.count.push_back(sp.count);
    if (p2d) {
      const Eigen::Matrix3d cov = R * sp.covariance * R.transpose();
      Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
      if (planar)
        W.topLeftCorner<2, 2>() = whitening<2>(cov.topLeftCorner<2, 2>(), options.p2d_regularisation_m2);
      else
        W = whitening<3>(cov, options.p2d_regularisation_m2);
      s.whitening.push_back(W);
    }
    s.cloud.xyz.push_back({m.x(), m.y(), m.z()});
  }
  const nanoflann::KDTreeSingleIndexAdaptorParams params(10);
  if (planar)
    s.tree2 = std::make_unique<KdTree<2>>(2, s.cloud, params);
  else
    s.tree3 = std::make_unique<KdTree<3>>(3, s.cloud, params);
}

TargetSet::~TargetSet() = default;
std::size_t TargetSet::size() const { return impl_->mean.size(); }
int TargetSet::dof() const { return impl_->dof; }

// ---- registration -----------------------------------------------------------------------------

CfearRegistration::CfearRegistration(RegistrationOptions options) : options_(std::move(options)) {
  if (options_.dof != 2 && options_.dof != 3)
    throw std::invalid_argument("CFEAR registration: dof must be 2 or 3, got " + std::to_string(options_.dof));
  if (options_.outer_iterations < 1 || options_.max_inner_iterations < 1)
    throw std::invalid_argument("CFEAR registration: outer_iterations and max_inner_iterations must be >= 1");
  if (!(options_.association_radius_m > 0.0) || !(options_.first_association_radius_m > 0.0))
    throw std::invalid_argument("CFEAR registration: association radii must be > 0");
  if (!(options_.loss_scale > 0.0)) throw std::invalid_argument("CFEAR registration: loss_scale must be > 0");
}

std::shared_ptr<const TargetSet> CfearRegistration::prepareTarget(const std::vector<SurfacePoint>& points,
                                                                  const Eigen::Isometry3d& T_common_target) const {
  return std::make_shared<TargetSet>(points, T_common_target, options_);
}

CfearResult CfearRegistration::align(const std::vector<SurfacePoint>& source, const std::vector<SurfacePoint>& target,
                                     const Eigen::Isometry3d& initial_guess_target_source) const {
  return alignToTargets(source, {prepareTarget(target)}, initial_guess_target_source);
}

namespace {

class Solver {
 public:
  Solver(const RegistrationOptions& o, const std::vector<SurfacePoint>& source,
         const std::vector<std::shared_ptr<const TargetSet>>& targets)
      : o_(o), targets_(targets), planar_(o.dof == 2), cos_max_angle_(std::cos(o.max_normal_angle_rad)) {
    for (const auto& sp : source) {
      SourcePoint p{sp.mean_m, sp.normal, sp.planarity, sp.count};
      if (planar_) {
        p.mean.z() = 0.0;
        p.normal.z() = 0.0;
      }
      if (!p.mean.allFinite() || !p.normal.allFinite() || p.normal.norm() < 1e-6) continue;
      p.normal.normalize();
      source_.push_back(p);
    }
    std::vector<Eigen::Vector3d> means;
    means.reserve(source_.size());
    for (const auto& p : source_) means.push_back(p.mean);
    characteristic_length_m_ = characteristicLength(means);
  }

  std::vector<Correspondence> associate(const Eigen::Isometry3d& T, double radius_m) const {
    std::vector<Correspondence> out;
    const Eigen::Matrix3d R = T.linear();
    for (const auto& sp : source_) {
      const Eigen::Vector3d p = T * sp.mean;
      const Eigen::Vector3d n = R * sp.normal;
      for (const auto& target : targets_) {
        const auto& t = target->impl();
        std::uint32_t j = 0;
        if (!t.nearest(p, radius_m, j)) continue;
        const double cos_angle = n.dot(t.normal[j]);
        if (cos_angle < cos_max_angle_) continue;
        Correspondence c;
        c.source_mean = sp.mean;
        c.target_mean = t.mean[j];
        c.target_normal = t.normal[j];
        c.A.setZero();
        switch (o_.cost) {
          case Cost::PointToPoint:
            if (planar_)
              c.A.topLeftCorner<2, 2>().setIdentity();
            else
              c.A.setIdentity();
            c.rows = planar_ ? 2 : 3;
            break;
          case Cost::PointToLine:
            c.A.row(0) = t.normal[j].transpose();
            c.rows = 1;
            break;
          case Cost::PointToDistribution:
            c.A = t.whitening[j];
            c.rows = planar_ ? 2 : 3;
            break;
        }
        c.weight = o_.similarity_weights
                       ? similarity(sp.count, t.count[j]) + similarity(sp.planarity, t.planarity[j]) + cos_angle
                       : 1.0;
        if (c.weight <= 0.0) continue;  // e.g. both counts and planarities 0 and normals at 90°
        out.push_back(c);
      }
    }
    return out;
  }

  struct Step {
    Eigen::Isometry3d T;
    double cost = 0.0;
    int iterations = 0;
    bool usable = false;
  };

  Step solve(const Eigen::Isometry3d& T0, const std::vector<Correspondence>& corr, const MotionPrior* prior) const {
    ceres::Problem::Options problem_options;
    problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    // One robust kernel shared by all residuals; each residual scales it by its weight.
    std::unique_ptr<ceres::LossFunction> base_loss;
    if (o_.loss == Loss::Huber)
      base_loss = std::make_unique<ceres::HuberLoss>(o_.loss_scale);
    else if (o_.loss == Loss::Cauchy)
      base_loss = std::make_unique<ceres::CauchyLoss>(o_.loss_scale);

    std::array<double, 3> xyyaw{};
    std::array<double, 3> t{};
    std::array<double, 4> q{};
    if (planar_) {
      const Pose2 p = Pose2::fromIsometry3(T0);
      xyyaw = {p.x_m, p.y_m, p.yaw_rad};
    } else {
      const Eigen::Quaterniond q0 = Eigen::Quaterniond(T0.linear()).normalized();
      t = {T0.translation().x(), T0.translation().y(), T0.translation().z()};
      q = {q0.x(), q0.y(), q0.z(), q0.w()};
    }
    for (const auto& c : corr) {
      auto* loss = new ceres::ScaledLoss(base_loss.get(), c.weight, ceres::DO_NOT_TAKE_OWNERSHIP);
      ceres::CostFunction* f = nullptr;
      if (planar_) {
        if (c.rows == 1)
          f = new PlanarResidual<1>(c);
        else
          f = new PlanarResidual<2>(c);
        problem.AddResidualBlock(f, loss, xyyaw.data());
      } else {
        if (c.rows == 1)
          f = new ceres::AutoDiffCostFunction<SpatialResidual<1>, 1, 3, 4>(new SpatialResidual<1>(c));
        else
          f = new ceres::AutoDiffCostFunction<SpatialResidual<3>, 3, 3, 4>(new SpatialResidual<3>(c));
        problem.AddResidualBlock(f, loss, t.data(), q.data());
      }
    }
    if (prior) {
      if (planar_) {
        // Rows/columns x, y, yaw of the 6×6 square root.
        const std::array<int, 3> k{0, 1, 5};
        Eigen::Matrix3d S;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) S(r, c) = prior->sqrt_information(k[r], k[c]);
        problem.AddResidualBlock(new PlanarPriorResidual(Pose2::fromIsometry3(prior->T_common_source), S), nullptr,
                                 xyyaw.data());
      } else {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SpatialPriorResidual, 6, 3, 4>(
                                     new SpatialPriorResidual(prior->T_common_source, prior->sqrt_information)),
                                 nullptr, t.data(), q.data());
      }
    }
    if (!planar_) problem.SetManifold(q.data(), new ceres::EigenQuaternionManifold);

    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = o_.max_inner_iterations;
    options.num_threads = 1;  // deterministic
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);

    Step step;
    step.usable = summary.IsSolutionUsable() && std::isfinite(summary.final_cost);
    step.cost = summary.final_cost;
    step.iterations = static_cast<int>(summary.iterations.size());
    if (planar_) {
      step.T = planarPose(xyyaw[0], xyyaw[1], xyyaw[2]);
    } else {
      step.T = Eigen::Isometry3d::Identity();
      step.T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
      step.T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    }
    step.usable = step.usable && isFinite(step.T);
    return step;
  }

  // Σ w ρ'(‖r‖²) JᵀJ with J the Jacobian of each residual with respect to a right perturbation
  // T·Exp([δt, δθ]) (base frame), in the [x y z roll pitch yaw] layout. geometric: J = n_tᵀ ∂p/∂δ
  // (point-to-plane on the target normal, whatever the cost) for the conditioning analysis.
  Mat6 information(const Eigen::Isometry3d& T, const std::vector<Correspondence>& corr, bool geometric = false) const {
    Mat6 H = Mat6::Zero();
    const Eigen::Matrix3d R = T.linear();
    for (const auto& c : corr) {
      const Eigen::Matrix<double, 3, 6> Jp = [&] {
        Eigen::Matrix<double, 3, 6> J;
        J.leftCols<3>() = R;
        Eigen::Matrix3d skew;
        const Eigen::Vector3d& m = c.source_mean;
        skew << 0, -m.z(), m.y(), m.z(), 0, -m.x(), -m.y(), m.x(), 0;
        J.rightCols<3>() = -R * skew;
        return J;
      }();
      const Eigen::Vector3d r = c.A * (T * c.source_mean - c.target_mean);
      const double w = c.weight * lossDerivative(o_.loss, o_.loss_scale, r.squaredNorm());
      if (geometric) {
        const Eigen::Matrix<double, 1, 6> Jn = c.target_normal.transpose() * Jp;
        H.noalias() += w * Jn.transpose() * Jn;
      } else {
        const Eigen::Matrix<double, 3, 6> J = c.A * Jp;  // unused rows of A are 0
        H.noalias() += w * J.transpose() * J;
      }
    }
    if (planar_) {
      // The planar problem has no z/roll/pitch; the skew terms above put z-dependence there only
      // through μ_z = 0, so clear those rows/columns and mark the axes as held fixed.
      for (int k : {2, 3, 4}) {
        H.row(k).setZero();
        H.col(k).setZero();
        H(k, k) = o_.planar_fixed_axis_information;
      }
    }
    return H;
  }

  int sourceSize() const { return static_cast<int>(source_.size()); }

  // The conditioning of the problem at T over the given correspondences.
  Conditioning conditioning(const Eigen::Isometry3d& T, const std::vector<Correspondence>& corr) const {
    return analyseConditioning(information(T, corr, true), planar_, characteristic_length_m_, o_.degeneracy.threshold,
                               o_.degeneracy.coupled);
  }

 private:
  const RegistrationOptions& o_;
  const std::vector<std::shared_ptr<const TargetSet>>& targets_;
  bool planar_;
  double cos_max_angle_;
  double characteristic_length_m_ = 1.0;
  std::vector<SourcePoint> source_;
};

// The estimate the outer iterations carry from one to the next.
struct OuterState {
  Eigen::Isometry3d T;
  std::vector<Correspondence> accepted;
  double prev_cost = std::numeric_limits<double>::infinity();
  double prev_compared = std::numeric_limits<double>::infinity();
  bool have_estimate = false;
  bool remapped = false;
};

// One outer iteration: re-associate at the current estimate, solve, accept or revert. False when
// the iterations stop here (out.stop_reason says why).
bool outerIteration(int it, const Solver& solver, const RegistrationOptions& o, const Eigen::Isometry3d& guess,
                    int min_corr, const MotionPrior* prior, OuterState& st, CfearResult& out) {
  OuterIteration rec;
  rec.association_radius_m = it == 0 ? o.first_association_radius_m : o.association_radius_m;
  std::vector<Correspondence> corr = solver.associate(st.T, rec.association_radius_m);
  rec.correspondences = static_cast<int>(corr.size());
  if (rec.correspondences < min_corr) {
    // Before any estimate: nothing to register. Later: keep the last estimate.
    out.trace.push_back(rec);
    out.stop_reason = st.have_estimate ? "too_few_correspondences" : "no_correspondences";
    return false;
  }
  const auto step = solver.solve(st.T, corr, prior);
  rec.cost = step.cost;
  rec.inner_iterations = step.iterations;
  out.inner_iterations += step.iterations;
  if (!step.usable) {
    out.trace.push_back(rec);
    out.stop_reason = "solver_failed";
    return false;
  }
  rec.compared_cost = o.normalise_outer_cost ? step.cost / rec.correspondences : step.cost;
  if (st.have_estimate && rec.compared_cost > st.prev_compared) {
    // The re-association made things worse: keep the previous estimate (CFEAR's revert).
    rec.reverted = true;
    out.trace.push_back(rec);
    out.reverted = true;
    out.stop_reason = "cost_rose";
    return false;
  }
  const double relative = st.have_estimate ? (st.prev_compared - rec.compared_cost) /
                                                 std::max(st.prev_compared, std::numeric_limits<double>::min())
                                           : 1.0;
  st.T = step.T;
  if (o.degeneracy.remap) {
    // Solution remapping: along what these correspondences cannot observe, keep the guess.
    const Conditioning c = solver.conditioning(st.T, corr);
    if (c.degenerate()) {
      st.T = remapToObservable(c, guess, st.T);
      if (o.dof == 2) st.T = toPlanar(st.T);
      st.remapped = true;
    }
  }
  st.prev_cost = step.cost;
  st.prev_compared = rec.compared_cost;
  st.accepted = std::move(corr);
  st.have_estimate = true;
  out.trace.push_back(rec);
  if (relative < o.min_relative_improvement) {
    out.stop_reason = "converged";
    return false;
  }
  return true;
}

}  // namespace

CfearResult CfearRegistration::alignToTargets(const std::vector<SurfacePoint>& source,
                                              const std::vector<std::shared_ptr<const TargetSet>>& targets,
                                              const Eigen::Isometry3d& initial_guess_common_source,
                                              const MotionPrior* prior) const {
  if (prior && !(prior->T_common_source.matrix().allFinite() && prior->sqrt_information.allFinite()))
    throw std::invalid_argument("CFEAR registration: the motion prior has non-finite values");
  for (const auto& t : targets)
    if (!t || t->dof() != options_.dof)
      throw std::invalid_argument("CFEAR registration: a target set is null or was prepared for another dof");

  Solver solver(options_, source, targets);
  const bool planar = options_.dof == 2;
  const Eigen::Isometry3d guess = planar ? toPlanar(initial_guess_common_source) : initial_guess_common_source;
  const int min_corr = options_.min_correspondences > 0 ? options_.min_correspondences : (planar ? 3 : 6);

  CfearResult out;
  out.result.T_target_source = guess;
  out.result.source_size = static_cast<int>(source.size());
  int target_size = 0;
  for (const auto& t : targets) target_size += static_cast<int>(t->size());
  out.result.target_size = target_size;
  out.result.information = Mat6::Zero();

  if (!isFinite(guess)) {
    out.stop_reason = "solver_failed";
    return out;
  }

  OuterState st;
  st.T = guess;
  out.stop_reason = "max_outer_iterations";
  for (int it = 0; it < options_.outer_iterations; ++it)
    if (!outerIteration(it, solver, options_, guess, min_corr, prior, st, out)) break;

  out.result.iterations = static_cast<int>(out.trace.size());
  if (!st.have_estimate) {
    // Nothing usable: the guess is returned unchanged, flagged as not converged.
    out.result.correspondences = 0;
    return out;
  }
  out.result.T_target_source = st.T;
  out.result.final_cost = st.prev_cost;
  out.result.correspondences = static_cast<int>(st.accepted.size());
  out.result.conditioning = solver.conditioning(st.T, st.accepted);
  out.result.conditioning.remapped = st.remapped && out.result.conditioning.degenerate();
  // The information a pose-graph edge may use: none along what the geometry does not observe.
  out.result.information = observableInformation(out.result.conditioning, solver.information(st.T, st.accepted));
  out.result.converged = out.result.information.allFinite();
  if (!out.result.converged) out.result.information = Mat6::Zero();
  return out;
}

}  // namespace rslam::cfear
