// CFEAR alignment-quality measures as TBV SLAM computes them after registration: the point-to-line
// (P2L) cost of the oriented surface points at the registered pose, with uniform weights.
#pragma once
#include <rslam/geometry.hpp>
#include <rslam/params.hpp>
#include <rslam/roles.hpp>
#include <rslam/types.hpp>

#include <string>
#include <vector>

namespace rslam::quality {

struct CfearQualityOptions {
  double association_radius_m = 2.0;  // nearest target surface point must be closer than this
  bool use_normal_check = true;       // reject pairs whose normals disagree
  double max_normal_angle_rad = degToRad(30.0);
  // Normals are flipped towards their sensor, so by default opposite normals mean the surface is
  // seen from the other side and do not match; true compares |cos| (sign-agnostic).
  bool normal_ignore_sign = false;
  double huber_delta = 0.3;  // Huber loss scale on the P2L residual (m)
};

inline std::vector<std::string> cfearMeasureNames() { return {"C_f", "C_o", "C_a"}; }

// Huber loss as Ceres reports cost: ½r² for |r| ≤ δ, δ(|r| − ½δ) beyond.
double huberCost(double residual, double delta);

// For every source surface point μ_s (mapped by T_target_source, normal rotated with it) the
// nearest target surface point μ_t within association_radius_m is its correspondence, if the
// normals pass the check; residual r = n_tᵀ(T μ_s − μ_t).
//   C_f = Σ huberCost(r) (raw sum, not normalised), C_o = number of correspondences,
//   C_a = (|source| + |target|) / 2.
// valid = false when there is no correspondence (C_f = 0, C_o = 0 then; C_a as defined).
QualityMeasures evaluateCfearQuality(const std::vector<SurfacePoint>& source, const std::vector<SurfacePoint>& target,
                                     const Eigen::Isometry3d& T_target_source, const CfearQualityOptions& options);

// The quality.cfear plugin: CFEAR measures on AlignmentInput::surface_points.
class CfearQuality : public Quality {
 public:
  static ParamSchema schema();
  static CfearQualityOptions optionsFrom(const Params& params);

  CfearQuality() = default;
  explicit CfearQuality(const CfearQualityOptions& options) : options_(options) {}

  void configure(const Params& params, Context& context) override { options_ = optionsFrom(params); }
  std::vector<std::string> measureNames() const override { return cfearMeasureNames(); }
  QualityMeasures evaluate(const AlignmentInput& source, const AlignmentInput& target,
                           const Eigen::Isometry3d& T_target_source) const override {
    return evaluateCfearQuality(source.surface_points, target.surface_points, T_target_source, options_);
  }
  const CfearQualityOptions& options() const { return options_; }

 private:
  CfearQualityOptions options_;
};

}  // namespace rslam::quality
