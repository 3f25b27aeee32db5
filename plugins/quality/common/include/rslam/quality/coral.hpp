// CorAl (Adolfsson et al., "CorAl: Introspection for robust radar and lidar perception in diverse
// environments using differential entropy"): how well two raw clouds are aligned, from the
// entropy of local neighbourhoods. A well-aligned pair looks like one crisp cloud: the joint
// neighbourhoods are barely wider than the separate ones, so H_j − H_s is small.
#pragma once
#include <rslam/params.hpp>
#include <rslam/roles.hpp>
#include <rslam/types.hpp>

#include <string>
#include <vector>

namespace rslam::quality {

struct CoralOptions {
  double radius_m = 1.0;         // neighbourhood radius (radar 1.0, lidar 0.3–0.5)
  int min_points = 3;            // points of the own cloud needed for a covariance
  int min_other_neighbours = 1;  // neighbours from the other cloud needed for a point to count
  // Added to the covariance diagonal (m²) before the entropy: a variance floor of ~3 cm standard
  // deviation, below radar resolution, so collinear or coplanar neighbourhoods (3 points in 3D
  // always are) give a finite entropy instead of −∞.
  double epsilon_m2 = 1e-3;
  int dimension = 3;         // 2: x, y only (spinning radar); 3: x, y, z
  double min_overlap = 0.1;  // H_o below this flags the pair invalid
};

// Names of the measures, in this order.
inline std::vector<std::string> coralMeasureNames() { return {"H_j", "H_s", "H_o"}; }

// Points of both clouds take part; source points are mapped by T_target_source first.
// For each point p of either cloud: own = neighbours within radius in p's own cloud (p included),
// other = neighbours in the other cloud, joint = own ∪ other. p is valid when |own| ≥ min_points,
// |other| ≥ min_other_neighbours and both entropies are finite. Covariances are unbiased sample
// covariances.
//   H_s = mean over valid points of h(Σ_own), H_j = mean of h(Σ_joint),
//   H_o = valid points / all points of both clouds.
// valid = false when H_o < min_overlap. Degenerate input (a cloud empty or null, or no valid
// point at all) gives valid = false with H_j = H_s = H_o = 0; values are never NaN.
QualityMeasures evaluateCoral(const RadarCloud* source, const RadarCloud* target,
                              const Eigen::Isometry3d& T_target_source, const CoralOptions& options);

// The quality.coral plugin: CorAl on AlignmentInput::cloud.
class CoralQuality : public Quality {
 public:
  static ParamSchema schema();
  static CoralOptions optionsFrom(const Params& params);  // throws on an invalid combination

  CoralQuality() = default;
  explicit CoralQuality(const CoralOptions& options) : options_(options) {}

  void configure(const Params& params, Context& context) override;
  std::vector<std::string> measureNames() const override { return coralMeasureNames(); }
  QualityMeasures evaluate(const AlignmentInput& source, const AlignmentInput& target,
                           const Eigen::Isometry3d& T_target_source) const override;
  const CoralOptions& options() const { return options_; }

 private:
  CoralOptions options_;
};

}  // namespace rslam::quality
