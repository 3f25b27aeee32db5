// CFEAR registration (Adolfsson et al.): aligns oriented surface points (local Gaussians with a
// normal) of a source scan to one or several target sets with Ceres. 2D (x, y, yaw; points use
// x, y) or 3D (x, y, z + unit quaternion on Ceres' EigenQuaternionManifold).
//
// Each outer iteration associates every source point with its nearest target mean (KD-tree) in
// every target set, within a radius and a normal-angle gate, then runs at most
// max_inner_iterations of Ceres on the robust, weighted residuals. The outer loop re-associates
// until the cost rises (the previous estimate is restored) or improves by less than
// min_relative_improvement. Single-threaded, so the same input gives bit-identical output.
#pragma once
#include <rslam/geometry.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "rslam/params.hpp"
#include "rslam/roles.hpp"
#include "rslam/types.hpp"

namespace rslam::cfear {

enum class Cost { PointToPoint, PointToLine, PointToDistribution };
enum class Loss { Huber, Cauchy, None };

Cost parseCost(const std::string& name);  // "p2p" | "p2l" | "p2d"; std::invalid_argument otherwise
Loss parseLoss(const std::string& name);  // "huber" | "cauchy" | "none"

struct RegistrationOptions {
  int dof = 2;  // 2: x, y, yaw (planar; z, roll, pitch of the guess are dropped); 3: full 6-DoF
  Cost cost = Cost::PointToLine;
  Loss loss = Loss::Huber;
  double loss_scale = 0.1;
  // p2d: Σ' = λ_reg I + R Σ_t Rᵀ. Keeps line-like Gaussians (one tiny eigenvalue) from weighting a
  // residual by ~1e4, which would let a handful of points dominate.
  double p2d_regularisation_m2 = 0.1;
  // Weight = Sim(count) + Sim(normal direction) + Sim(planarity); false: every residual weight 1.
  bool similarity_weights = true;
  double association_radius_m = 2.0;
  double first_association_radius_m = 4.0;  // wider on the first pass: the guess may be off
  double max_normal_angle_rad = degToRad(30.0);
  int max_inner_iterations = 20;
  int outer_iterations = 8;
  double min_relative_improvement = 1e-5;
  // What the outer loop compares between iterations. CFEAR compares the summed cost, but each
  // re-association changes how many residuals there are: as the estimate improves more source
  // points fall inside the radius and the sum grows although the alignment got better, which
  // stops the loop early (measured: p2p from 0.9 m / 4° stalls 0.5 m off). true: compare the cost
  // per correspondence; false: CFEAR's summed cost.
  bool normalise_outer_cost = true;
  // Fewer correspondences than this and the problem is treated as unobservable (converged=false).
  int min_correspondences = 0;  // 0: dof-dependent default (3 for 2D, 6 for 3D)
  // Information put on z, roll and pitch for dof 2: the planar solution holds them fixed, so they
  // are "known" (a large value rather than 0 keeps the 6×6 matrix invertible for the pose graph).
  double planar_fixed_axis_information = 1e6;
  // Degeneracy (rslam/conditioning.hpp): the conditioning is analysed on the point-to-plane
  // Jacobians of the correspondences (target normals), whatever the cost — a p2d or p2p cost has
  // information along a flat wall that comes from where voxels cut it, not from the world. A
  // direction whose normalised eigenvalue is below the threshold is unobservable. With remapping,
  // after every outer iteration the estimate is moved back onto the initial guess along the
  // unobservable directions (the guess — odometry, motion prior — is kept there instead of
  // sliding); without, they are analysed and reported only.
  DegeneracyOptions degeneracy;
};

// The registration's parameters — every RegistrationOptions field but dof, with its defaults —
// defined once for the component plugin registration.cfear and for nodes that register directly
// (odometry.cfear), and read back into options of the given dof.
void addRegistrationParams(ParamSchema& schema);
RegistrationOptions registrationOptionsFromParams(const Params& params, int dof);

// A prepared target: surface points expressed in the registration's common frame (e.g. world),
// with a KD-tree over their means and, for p2d, the whitening matrices. Build it once per
// keyframe and reuse it for every scan that registers against that keyframe.
class TargetSet {
 public:
  TargetSet(const std::vector<SurfacePoint>& points, const Eigen::Isometry3d& T_common_target,
            const RegistrationOptions& options);
  ~TargetSet();
  TargetSet(const TargetSet&) = delete;
  TargetSet& operator=(const TargetSet&) = delete;

  std::size_t size() const;
  int dof() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// One outer iteration as it happened (for diagnostics and tests).
struct OuterIteration {
  double association_radius_m = 0.0;
  int correspondences = 0;
  double cost = 0.0;           // Ceres' final cost on this iteration's correspondences (a sum)
  double compared_cost = 0.0;  // what the stopping rule used: cost, or cost / correspondences
  int inner_iterations = 0;
  bool reverted = false;  // the cost rose: this iteration's estimate was discarded
};

struct CfearResult {
  RegistrationResult result;  // T_target_source is T_common_source for the multi-target call
  std::vector<OuterIteration> trace;
  int inner_iterations = 0;  // Ceres iterations over all outer iterations
  bool reverted = false;
  // "converged" | "cost_rose" | "max_outer_iterations" | "no_correspondences" (nothing registered,
  // guess returned) | "too_few_correspondences" (later pass; previous estimate kept) | "solver_failed"
  std::string stop_reason;
};

// A Gaussian prior on the solution (a motion model's prediction): the residual
// S · [R_pᵀ (t − t_p); θ] with θ the rotation vector of R_pᵀ R, both in the prior pose's frame
// ([x y z roll pitch yaw] layout; dof 2 uses rows/columns x, y, yaw), added to the data terms
// without a robust loss. Unlike solution remapping it needs no threshold: where the geometry
// constrains a direction the data outweigh it, where it hardly does (a tunnel's axis, or the
// screw motion along a curved tunnel that no single-block analysis flags) the prior holds the
// prediction. S is in the units of a unit-weight data residual (metres): S = σ_data / σ_prior.
struct MotionPrior {
  Eigen::Isometry3d T_common_source = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> sqrt_information = Eigen::Matrix<double, 6, 6>::Zero();
};

class CfearRegistration {
 public:
  explicit CfearRegistration(RegistrationOptions options = {});
  const RegistrationOptions& options() const { return options_; }

  std::shared_ptr<const TargetSet> prepareTarget(
      const std::vector<SurfacePoint>& points,
      const Eigen::Isometry3d& T_common_target = Eigen::Isometry3d::Identity()) const;

  // Source to several targets (scan-to-keyframes): every source point may pair with one point
  // of each target. Returns T_common_source.
  CfearResult alignToTargets(const std::vector<SurfacePoint>& source,
                             const std::vector<std::shared_ptr<const TargetSet>>& targets,
                             const Eigen::Isometry3d& initial_guess_common_source,
                             const MotionPrior* prior = nullptr) const;

  // Pairwise: T_target_source.
  CfearResult align(const std::vector<SurfacePoint>& source, const std::vector<SurfacePoint>& target,
                    const Eigen::Isometry3d& initial_guess_target_source) const;

 private:
  RegistrationOptions options_;
};

// Sim(x, y) = 2 min(x, y) / (x + y): 1 for equal values, → 0 as they diverge; 0 when both are 0.
double similarity(double x, double y);

}  // namespace rslam::cfear
