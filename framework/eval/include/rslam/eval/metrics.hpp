// Evaluation metrics, defined as evo, the KITTI devkit and the loop-closure papers define them
// (see shared/reference/evaluation.md): timestamp association, Umeyama alignment, absolute
// trajectory error, KITTI relative drift (SE(3) and SE(2)), the loop ground-truth rules and the
// four loop outcome classes. Plain Eigen/std types in and out. ROC/AUROC and precision–recall are
// rslam_io's (<rslam/io/roc.hpp>, namespace rslam::io), which plugins may use too.
#pragma once
#include <rslam/types.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace rslam::eval {

// ---------------------------------------------------------------------------------------------
// Timestamp association

enum class AssociationMethod {
  // Each estimate pose takes the ground-truth pose nearest in time, if |Δt| ≤ max_dt_ns. The
  // matching is one-to-one: when several estimate poses pick the same ground-truth pose, the
  // closest in time keeps it (the earlier on a tie) and the others are dropped.
  Nearest,
  // Ground truth is interpolated at each estimate stamp: linear in position, slerp in rotation,
  // between the two ground-truth poses around it, if they are at most max_gap_ns apart. Stamps
  // outside the ground-truth time span are dropped (no extrapolation).
  Interpolate,
};

struct AssociationOptions {
  AssociationMethod method = AssociationMethod::Nearest;
  StampNs max_dt_ns = 10'000'000;      // Nearest: tolerance, 10 ms
  StampNs max_gap_ns = 1'000'000'000;  // Interpolate: largest ground-truth gap bridged, 1 s
};

// One estimate pose and its ground-truth counterpart at the same time.
struct PosePair {
  StampNs stamp_ns = 0;  // the estimate's stamp
  Eigen::Isometry3d T_world_base_gt = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_base_est = Eigen::Isometry3d::Identity();
};

struct AssociationResult {
  std::vector<PosePair> pairs;  // in increasing stamp order
  std::size_t dropped = 0;      // estimate poses that found no ground-truth partner
};

// Inputs need not be sorted (they are sorted by stamp, stably, on a copy).
AssociationResult associate(const std::vector<StampedPose>& ground_truth, const std::vector<StampedPose>& estimate,
                            const AssociationOptions& options = {});
// Pairs pose i with pose i (KITTI poses carry no stamps). Throws std::invalid_argument if the
// counts differ.
AssociationResult associateByIndex(const std::vector<StampedPose>& ground_truth,
                                   const std::vector<StampedPose>& estimate);

// ---------------------------------------------------------------------------------------------
// Alignment (Umeyama 1991, least squares) of estimate positions onto ground-truth positions

enum class Alignment {
  None,  // the raw estimate
  SE3,   // rotation + translation (evo -a)
  // Planar evaluation: both trajectories are projected onto the xy-plane and aligned by a rotation
  // about z and an xy translation (no z translation, no roll/pitch). ATE with SE2 is then the
  // error in the plane: z differences are not counted (spinning radar, Boreas --radar).
  SE2,
  Sim3,  // rotation + translation + scale (evo -as), for monocular-like scale-free estimates
};
std::string toString(Alignment alignment);  // "none", "se3", "se2", "sim3"
// Case-insensitive inverse of toString; throws std::invalid_argument naming the choices.
Alignment parseAlignment(const std::string& name);

struct AlignmentResult {
  Alignment method = Alignment::None;
  // Rotation and translation of the fit: p_gt ≈ scale · R · p_est + t.
  Eigen::Isometry3d T_gt_est = Eigen::Isometry3d::Identity();
  double scale = 1.0;  // 1 unless Sim3

  Eigen::Vector3d apply(const Eigen::Vector3d& p_est) const {
    return scale * (T_gt_est.linear() * p_est) + T_gt_est.translation();
  }
};

// Finds the transform that minimises Σ ‖p_gt − (s R p_est + t)‖². For SE2 only the x, y
// coordinates take part. Throws std::invalid_argument when the sizes differ, there are no points,
// or (Sim3) all estimate positions coincide so that no scale is defined.
AlignmentResult alignPositions(const std::vector<Eigen::Vector3d>& est_positions,
                               const std::vector<Eigen::Vector3d>& gt_positions, Alignment alignment);

// ---------------------------------------------------------------------------------------------
// Absolute trajectory error: statistics of ‖p_gt − align(p_est)‖ over the associated pairs.

struct AteResult {
  AlignmentResult alignment;  // which alignment was used, and its transform
  std::size_t count = 0;
  double rmse_m = 0.0;
  double mean_m = 0.0;
  double median_m = 0.0;  // mean of the two middle values for an even count
  double max_m = 0.0;
  std::vector<double> errors_m;  // per pair, in pair order
};

// Throws std::invalid_argument when pairs is empty (or as alignPositions).
AteResult computeAte(const std::vector<PosePair>& pairs, Alignment alignment);

// ---------------------------------------------------------------------------------------------
// KITTI odometry drift (t_rel, r_rel) as the devkit computes it.
//
// Distances accumulate along the ground-truth poses of the pairs. A segment starts at every
// step_frames-th pair f and, for each length, ends at the first pair l with
// dist[l] > dist[f] + length (segments running past the end are skipped). Its error is
// E = (T_est,f⁻¹ T_est,l)⁻¹ (T_gt,f⁻¹ T_gt,l); rotation error acos(clamp((tr R_E − 1)/2)) and
// translation error ‖t_E‖, each divided by the nominal length, averaged over all segments of all
// lengths pooled together. With planar = true both trajectories are first projected to SE(2)
// (x, y, yaw; z = 0, no roll/pitch) and distances are measured in the plane.

struct DriftOptions {
  std::vector<double> segment_lengths_m = {100, 200, 300, 400, 500, 600, 700, 800};
  std::size_t step_frames = 10;
  bool planar = false;
};

struct DriftLengthStats {
  double length_m = 0.0;
  std::size_t segments = 0;
  std::optional<double> t_rel_percent;       // empty when segments == 0
  std::optional<double> r_rel_deg_per_100m;  // empty when segments == 0
};

struct DriftResult {
  bool planar = false;
  double path_length_m = 0.0;        // ground-truth path length over the pairs
  double shortest_length_m = 100.0;  // the shortest segment length asked for
  std::size_t segment_count = 0;     // all lengths pooled
  // Both empty when no segment fits (path too short): there is no KITTI drift then, not 0.
  std::optional<double> t_rel_percent;       // mean(‖t_E‖ / length) × 100
  std::optional<double> r_rel_deg_per_100m;  // mean(angle(R_E) / length) × 180/π × 100
  std::vector<DriftLengthStats> per_length;

  bool available() const { return segment_count > 0; }
  // "t_rel 1.2300 %, r_rel 0.4560 deg/100 m over 440 segments" or
  // "too short (<100 m; ground-truth path 57.3 m): no KITTI drift".
  std::string summary() const;
};

// Throws std::invalid_argument on an empty length list, a non-positive length or step 0.
DriftResult computeKittiDrift(const std::vector<PosePair>& pairs, const DriftOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Loop ground truth: is a candidate (query, match) a true loop? Both rules take ground-truth data.

// Distance rule (TBV): the two ground-truth positions are within max_distance_m (inclusive).
bool isTrueLoopByDistance(const Eigen::Isometry3d& T_world_query_gt, const Eigen::Isometry3d& T_world_match_gt,
                          double max_distance_m = 6.0);

// Overlap rule (Gupta et al. 2024): the fraction of the query scan's points that have a point of
// the match scan within radius_m, both clouds already in one frame (transformed by ground truth).
// 0 for an empty query; throws std::invalid_argument for radius_m <= 0. A true loop is then
// overlapFraction(...) > the caller's threshold.
double overlapFraction(const std::vector<Eigen::Vector3d>& query_points,
                       const std::vector<Eigen::Vector3d>& match_points, double radius_m);

// The neighbour search of overlapFraction, built once over one match cloud and reused for many
// query clouds (overlapFraction builds one per call). A hash grid with cells of the radius: every
// neighbour within the radius lies in one of the 27 cells around a point.
class OverlapIndex {
 public:
  // Copies the points; throws std::invalid_argument for radius_m <= 0.
  OverlapIndex(std::vector<Eigen::Vector3d> match_points, double radius_m);
  // A match point within radius_m of p (inclusive).
  bool hasNeighbour(const Eigen::Vector3d& p) const;
  // overlapFraction(query_points, match_points, radius_m).
  double fraction(const std::vector<Eigen::Vector3d>& query_points) const;
  // The same with every query point first moved by T_match_query (query frame → the match
  // cloud's frame), without copying the query cloud.
  double fraction(const std::vector<Eigen::Vector3d>& query_points, const Eigen::Isometry3d& T_match_query) const;
  // fraction(query_points, T_match_query) >= threshold, stopping as soon as the answer is known
  // (false for an empty query, like fraction's 0).
  bool fractionAtLeast(const std::vector<Eigen::Vector3d>& query_points, const Eigen::Isometry3d& T_match_query,
                       double threshold) const;
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  double radius_m() const { return radius_m_; }

 private:
  Eigen::Array3i cellOf(const Eigen::Vector3d& p) const;
  static std::uint64_t keyOf(const Eigen::Array3i& c);

  std::vector<Eigen::Vector3d> points_;
  double radius_m_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// ---------------------------------------------------------------------------------------------
// Loop outcome classes (the paper's safety view of loop closure)

enum class LoopOutcome {
  DangerousFailure,          // a false loop accepted: corrupts the map
  SafeFailureFalseRejected,  // a false loop rejected
  SafeFailureTrueRejected,   // a true loop rejected: a missed chance, but safe
  Success,                   // a true loop accepted
};
LoopOutcome classifyLoop(bool is_true_loop, bool accepted);
// "dangerous_failure", "safe_failure_false_rejected", "safe_failure_true_rejected", "success"
std::string toString(LoopOutcome outcome);

struct LoopOutcomeCounts {
  std::size_t dangerous_failure = 0;
  std::size_t safe_failure_false_rejected = 0;
  std::size_t safe_failure_true_rejected = 0;
  std::size_t success = 0;

  void add(LoopOutcome outcome);
  std::size_t count(LoopOutcome outcome) const;
  std::size_t total() const {
    return dangerous_failure + safe_failure_false_rejected + safe_failure_true_rejected + success;
  }
};

// Throws std::invalid_argument when the sizes differ.
LoopOutcomeCounts countLoopOutcomes(const std::vector<bool>& is_true_loop, const std::vector<bool>& accepted);

}  // namespace rslam::eval
