// How wrong an accepted loop edge is, where it claims to know. The loop truth rules (distance,
// overlap) judge the keyframe *pair* an edge joins, not the pose it measured: a facing edge of an
// opposite-direction loop 13–15 m long joins a pair whose true overlap straddles the rule's 30 %,
// so a correct edge can be called false and a pose 10 m off along a tunnel can be called true.
// What the pose graph suffers from is the error of the edge's relative pose in the directions its
// information constrains. This measures that error against ground truth.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rslam::eval {

// Error of a measured relative pose T_from_to against the ground-truth one (both "to" seen from
// "from"), with the edge's information over [dx dy dz, 2·qx 2·qy 2·qz] in the `from` frame
// (LoopConstraint::information).
struct LoopEdgeError {
  double translation_m = 0.0;              // |t_measured − t_true|, from frame
  double constrained_translation_m = 0.0;  // that error along the directions the information constrains
  int constrained_translation_dof = 0;     // how many translation directions it constrains (0–3)
  double rotation_deg = 0.0;               // angle of R_true⁻¹ R_measured
};

// A translation direction is constrained when its eigenvalue of the translation block of the
// information (the information given the rotation) is at least `min_fraction` of the block's
// largest (scale-aware, like the registrations' degeneracy criterion, rslam/conditioning.hpp); an
// information without any positive translation eigenvalue constrains none, and an isotropic one
// (TBV's loop weight) all three.
LoopEdgeError loopEdgeError(const Eigen::Isometry3d& T_measured, const Eigen::Isometry3d& T_true,
                            const Eigen::Matrix<double, 6, 6>& information, double min_fraction);

}  // namespace rslam::eval
