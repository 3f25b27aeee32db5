// The judging step of loop.tbv without the runtime: what the node computes from a candidate's
// registration and the keyframes' odometry, as pure functions (the node in src/plugin.cpp adds
// the components, the counters and the records). In the order the node uses them:
//   submaps        — the keyframes of a submap and its registration input (surface points in the
//                    newest keyframe's frame, thinned to one per voxel);
//   registrationMeasures — what retrieval and registration say of a candidate, by feature name;
//   odometryGates  — the registered yaw against the odometry's within its drift, and a registration
//                    with an unobservable translation trusted only over so much path;
//   loopPose       — the registration's relative pose, along its unobservable axes the odometry's;
//   anchoredPrior  — along the axis, the odometry chained through the nearest fully observed loop;
//   loopConsistency — the placed edge against the node's loops of the last metres, chained likewise;
//   reanchorTarget, facingKeyframe — which keyframe of the candidate's pass the edge goes to;
//   moveEdge, edgeInformation — the edge's pose and information on that keyframe.
#pragma once
#include <rslam/roles.hpp>
#include <rslam/types.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rslam/loop/place_retrieval.hpp"

namespace rslam::loop {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using KeyframeMap = std::map<std::int64_t, std::shared_ptr<const Keyframe>>;  // by id, odometry order

// Relative yaw of b seen from a (about a's z axis), radians.
double relativeYawRad(const Keyframe& a, const Keyframe& b);
// The odometry says the two keyframes face more than 90 deg apart.
bool oppositeDirection(const Keyframe& a, const Keyframe& b);

// Which keyframes make a submap: the last distance_m travelled (> 0), else the last `keyframes`.
struct SubmapSpec {
  int keyframes = 1;
  double distance_m = 0.0;
  double voxel_m = 1.0;  // distance_m > 0: surface points thinned to one per voxel of this size (0: all)
};

// The keyframes of the submap that ends at `newest` (oldest first); empty if `newest` is not in
// `keyframes`.
std::vector<std::shared_ptr<const Keyframe>> submapEndingAt(const KeyframeMap& keyframes, const Keyframe& newest,
                                                            const SubmapSpec& spec);

// Registration and quality input of a keyframe: its own points, or (spec.distance_m > 0) the
// surface points of its submap in its base frame, thinned to one per voxel (where voxels collide
// the point seen from nearest in time wins).
AlignmentInput alignmentInput(const KeyframeMap& keyframes, const Keyframe& kf, const SubmapSpec& spec);

// What retrieval and registration say of a candidate, by feature name.
std::map<std::string, double> registrationMeasures(const LoopCandidate& c, const RegistrationResult& reg);

// The two gates against the odometry (both off by default).
struct OdometryGateConfig {
  double max_yaw_disagreement_deg = 0.0;  // 0 = off
  double yaw_drift_deg_per_100m = 2.0;
  double degenerate_max_travelled_m = 0.0;  // 0 = off
};

struct OdometryGateResult {
  double yaw_disagreement_deg = 0.0;  // |yaw of T_odom_qc⁻¹ · T_target_source|, degrees
  bool odometry_consistent = true;    // the yaw gate
  bool within_odometry_reach = true;  // the degenerate gate
  bool passed() const { return odometry_consistent && within_odometry_reach; }
};

// The registered yaw must agree with the odometry's within max_yaw_disagreement_deg plus
// yaw_drift_deg_per_100m per 100 m of `travelled_m` (path between query and candidate); a
// registration that could not observe a translation rests on the odometry along it, trusted only
// over degenerate_max_travelled_m of path.
OdometryGateResult odometryGates(const OdometryGateConfig& config, const Eigen::Isometry3d& T_odom_qc,
                                 const RegistrationResult& reg, double travelled_m);

// The translation directions the registration reported unobservable, as unit vectors in the
// query frame (its eigenvectors live in the candidate's frame; T_qc turns them).
std::vector<Eigen::Vector3d> unobservableAxesInQuery(const RegistrationResult& reg, const Eigen::Isometry3d& T_qc);

// The loop's relative pose: the registration's, and (along_axis_from_odometry) along what it
// could not observe the odometry's.
Eigen::Isometry3d loopPose(const RegistrationResult& reg, const Eigen::Isometry3d& T_odom_qc,
                           bool along_axis_from_odometry);

// The registration's information (right perturbation of T_query_candidate, candidate frame)
// expressed over the pose-graph residual of the edge (translation and rotation errors in the
// query frame): H_from = M H M^T with M = blockdiag(R, R), R the edge's rotation.
Matrix6d edgeInformation(const Matrix6d& information, const Eigen::Isometry3d& T_qc);

// The adjoint that maps a right perturbation of T_q_c to one of T_q_k = T_q_c · T_c_k:
// δ_k = Ad δ_c, δθ_k = Rᵀ δθ_c, δt_k = Rᵀ (δt_c + δθ_c × t) (R, t of T_c_k; [δt, δθ] order).
Matrix6d rightPerturbationAdjoint(const Eigen::Isometry3d& T_c_k);

// A loop edge put on keyframe k of the candidate's pass instead of the candidate: its pose in the
// candidate's frame is the odometry's (T_c_k), and the registration's information moves with it
// (first order: that odometry is taken as exact).
struct MovedEdge {
  Eigen::Isometry3d T_query_keyframe = Eigen::Isometry3d::Identity();
  Matrix6d information = Matrix6d::Zero();       // H_k = Ad⁻ᵀ H_c Ad⁻¹ (right perturbation of T_query_keyframe)
  Matrix6d edge_information = Matrix6d::Zero();  // edgeInformation(H_k, T_query_keyframe)
};
MovedEdge moveEdge(const Eigen::Isometry3d& T_qc, const Matrix6d& information, const Eigen::Isometry3d& T_c_k);

// Fraction of the query keyframe's cloud points with a point of `other`'s cloud within radius_m
// under T_query_other (estimated poses only; the run's overlap truth rule does the same with
// ground truth). 0 when either cloud is missing or empty.
double estimatedOverlap(const Keyframe& query, const Keyframe& other, const Eigen::Isometry3d& T_query_other,
                        double radius_m);

// A keyframe's pose in a fed-back estimate (poses by keyframe stamp): its own, or the newest
// estimated keyframe's before it with the odometry from there (the graph chains new keyframes the
// same way); empty before the first estimate.
std::optional<Eigen::Isometry3d> estimatedPose(const std::map<StampNs, Eigen::Isometry3d>& estimates,
                                               const std::map<StampNs, const Keyframe*>& by_stamp, const Keyframe& kf);

// Retrieval cannot tell neighbours along a uniform tunnel apart: the keyframe within
// reanchor_distance_m of path of the candidate (and at least submap_distance_m + 10 m of path from
// the query) that lies nearest the query under T_qc; the candidate itself if none is nearer.
const Keyframe* reanchorTarget(const KeyframeMap& keyframes, const Keyframe& query, const Keyframe& candidate,
                               const Eigen::Isometry3d& T_qc, double reanchor_distance_m, double submap_distance_m);

// reanchorTarget again from the keyframe it found (reach measured from there; its pose from the
// candidate's by odometry), until it stays or after max_steps: a moved edge follows an estimate that
// puts the query beyond reach of the retrieved keyframe.
const Keyframe* reanchorTargetFollowing(const KeyframeMap& keyframes, const Keyframe& query, const Keyframe& candidate,
                                        const Eigen::Isometry3d& T_qc, double reanchor_distance_m,
                                        double submap_distance_m, int max_steps);

// The keyframe of `submap` (the candidate's) whose view overlaps the query's most under T_qc (its
// pose in the candidate's frame is the odometry's), and that overlap; null and -1 for an empty
// submap. With `shifts` (translations in the query frame, e.g. ± a margin along a tunnel's
// unobservable axis), a keyframe's overlap is the least over T_qc and T_qc moved by each shift:
// the pair whose shared view survives the error the loop's pose may have there.
// With target_separation_m > 0: of the keyframes whose overlap (so defined) reaches min_overlap,
// the one whose distance from the query under T_qc is nearest target_separation_m; when none
// reaches it, the largest-overlap keyframe as above (whose overlap is then below min_overlap).
// With max_separation_m > 0 keyframes farther than that from the query under T_qc are never chosen,
// with min_separation_m > 0 none nearer than that (none left: null and -1).
struct FacingKeyframe {
  const Keyframe* keyframe = nullptr;
  double overlap = -1.0;
};
FacingKeyframe facingKeyframe(const std::vector<std::shared_ptr<const Keyframe>>& submap, const Keyframe& query,
                              const Keyframe& candidate, const Eigen::Isometry3d& T_qc, double radius_m,
                              const std::vector<Eigen::Vector3d>& shifts = {}, double target_separation_m = 0.0,
                              double min_overlap = 0.0, double max_separation_m = 0.0, double min_separation_m = 0.0);

// An accepted loop whose registration observed every translation (e.g. at a junction): there the
// odometry of its two passes is tied, along a tunnel's axis too.
struct AnchorLoop {
  const Keyframe* query = nullptr;
  const Keyframe* candidate = nullptr;
  Eigen::Isometry3d T_qc = Eigen::Isometry3d::Identity();  // the registered relative pose
};
// The relative pose of query and candidate through the anchor nearest along both passes —
// path_m = |travelled(query) − travelled(anchor's query)| + |travelled(candidate) −
// travelled(anchor's candidate)| —: odometry from the query to the anchor's query, the anchor's
// pose, odometry from the anchor's candidate to the candidate. Its error along the axis grows
// with path_m, not with the path between the two passes. The first of equally near anchors;
// found = false without anchors.
struct AnchoredPrior {
  bool found = false;
  double path_m = 0.0;
  Eigen::Isometry3d T_qc = Eigen::Isometry3d::Identity();
};

// The keyframes' odometry re-integrated with one velocity scale. Each keyframe's motion since the
// previous one was integrated with its Keyframe::velocity_scale k_i; an odometry that estimates the
// scale online moves k along the run, so a chain of odometry over hundreds of metres — the anchored
// prior's two pieces lie on passes minutes apart — mixes the estimates of different times, and an
// early estimate's error does not cancel between the passes the way a constant one does. Keeps
// P_i = Σ k_j · (p_j − p_{j−1}), the motion as measured; P_b − P_a divided by one scale is the
// displacement a → b as that scale would have integrated it. Approximate where the odometry
// subtracted a lever-arm velocity (ω × r, centimetres per turn) before scaling.
class RescaledOdometry {
 public:
  // In keyframe order; a keyframe seen again is ignored. A scale that is not finite and > 0 counts as 1.
  void add(const Keyframe& kf);
  // The newest keyframe's scale (1 before any): the run's best estimate so far.
  double newestScale() const { return newest_scale_; }
  // T_a_b with its translation re-integrated with velocity_scale; the odometry's own
  // (a.T_world_base⁻¹ · b.T_world_base) when either keyframe was not added.
  Eigen::Isometry3d relative(const Keyframe& a, const Keyframe& b, double velocity_scale) const;

 private:
  std::map<std::int64_t, Eigen::Vector3d> measured_position_;  // P_i by keyframe id
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_measured_ = Eigen::Vector3d::Zero();
  double newest_scale_ = 1.0;
};

// With `rescaled`, both odometry pieces are re-integrated with its newest scale.
AnchoredPrior anchoredPrior(const std::vector<AnchorLoop>& anchors, const Keyframe& query, const Keyframe& candidate,
                            const RescaledOdometry* rescaled = nullptr);

// Consistency with the node's own recent loops (pairwise consistency, as PCM — Mangelson, Dominic,
// Eustice & Vasudevan, ICRA 2018 — checks it, restricted to the loops just before: the queries
// within window_m of path). Loop j chained with the odometry on both passes predicts the new loop's
// relative pose, T_odom(q, q_j) · T_j · T_odom(c_j, c) (anchoredPrior's chain with j as the anchor);
// the new loop is consistent with j when its translation is within tolerance_m + drift_per_m ·
// (|travelled(q) − travelled(q_j)| + |travelled(c) − travelled(c_j)|) of the prediction. Along a
// tunnel a registration can lock onto the wrong stretch, or keep a prior that is metres off, with
// every other measure of a good loop; the loops of the same revisit a few metres before did not.
// Compared in full translation, not weighted by the loops' information: a loop that claims no
// information along the axis still says which keyframe it ties.
struct LoopConsistencyConfig {
  double window_m = 0.0;      // 0 = off
  double tolerance_m = 2.0;   // disagreement allowed with no odometry between the loops
  double drift_per_m = 0.05;  // more per metre of odometry chained (TBV's odom_sigma)
  int min_loops = 2;          // fewer comparable recent loops: no judgement (passed)
  bool contenders = false;    // the node keeps rejected candidates as contenders (consistency_contenders)
};
struct LoopConsistency {
  int comparable = 0;  // recent loops whose query lies within window_m of path before this query
  int consistent = 0;
  // `contenders` (candidates this check rejected earlier, of other queries within the window) that
  // agree with the new loop, by index.
  std::vector<std::size_t> supporting_contenders;
  // Passed unless there are at least min_loops comparable loops and the agreeing ones, supporting
  // contenders included, are fewer than the disagreeing recent loops: one wrong loop cannot veto
  // the next right one, a run of right loops vetoes a wrong one, and a run of rejected loops that
  // agree with each other outvotes the older accepted ones it contradicts once it outnumbers them
  // within the window. Without contenders: fewer than half of the comparable agreeing.
  bool passed = true;
  // Passed against the recent loops (fewer than half of at least min_loops agreeing) thanks to the
  // supporting contenders: the new loop sides with them, and they are accepted late. A loop that
  // passes because most recent loops agree with it does not accept a contender that also agrees
  // within the tolerance (fresh seed 361, session 24: such a contender, 3.8 m off, was accepted).
  bool decided_by_contenders = false;
};
LoopConsistency loopConsistency(const LoopConsistencyConfig& config, const std::vector<AnchorLoop>& recent,
                                const Keyframe& query, const Keyframe& candidate, const Eigen::Isometry3d& T_qc,
                                const std::vector<AnchorLoop>& contenders = {});

// The classifier's features, by name, from the measures of a candidate; throws
// std::runtime_error naming what is measured when a feature is not.
std::vector<double> classifierFeatures(const Classifier& classifier, const std::map<std::string, double>& measures);

}  // namespace rslam::loop
