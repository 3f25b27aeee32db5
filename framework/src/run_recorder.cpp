#include "run_recorder.hpp"

#include <algorithm>

#include "rslam/io/trajectory_io.hpp"
#include "rslam/framework/error.hpp"

namespace rslam::detail {

void RunRecorder::openFiles(const boost::filesystem::path& dir) {
  if (!odom_file_.open(dir / "trajectory_odom.tum") ||
      !odom_file_.write("# timestamp tx ty tz qx qy qz qw  (odometry, world <- base)\n"))
    throw RunError(odom_file_.describe(), "");
  if (!gt_file_.open(dir / "ground_truth.tum") ||
      !gt_file_.write("# timestamp tx ty tz qx qy qz qw  (ground truth, world <- base)\n"))
    throw RunError(gt_file_.describe(), "");
}

void RunRecorder::observe(std::size_t node, Role role, const std::string& name, const Message& msg) {
  switch (msg.kind()) {
    case DataKind::RadarCloud:
    case DataKind::PolarScan:
      if (role == Role::Source) ++result_.scans;
      break;
    case DataKind::GroundTruth:
      if (role == Role::Source) {
        const auto* gt = msg.get<GroundTruthPose>();
        result_.ground_truth.push_back(*gt);
        if (gt_file_.isOpen() && !gt_file_.write(io::formatTumLine(*gt) + "\n"))
          throw RunError(gt_file_.describe(), "");
      }
      break;
    case DataKind::Pose: {
      const auto* p = msg.get<PoseEstimate>();
      StampedPose sp{p->stamp_ns, p->T_world_base};
      if (role == Role::Odometry && node == odometry_node_) {
        if (!sp.T_world_base.matrix().allFinite() && nonfinite_odometry_poses_++ == 0)
          first_nonfinite_ns_ = sp.stamp_ns;
        result_.odometry.push_back(sp);
        if (odom_file_.isOpen() && !odom_file_.write(io::formatTumLine(sp) + "\n"))
          throw RunError(odom_file_.describe(), "");
      } else if (role == Role::Optimizer) {
        slam_by_stamp_[sp.stamp_ns] = sp;
      }
      break;
    }
    case DataKind::Keyframe:
      if (node == odometry_node_) {
        Keyframe kf = *msg.get<Keyframe>();
        if (kf.cloud && !kf.cloud->empty()) {
          // Every n-th point, at most ~400: enough to measure scan overlap, small to keep.
          auto& pts = result_.keyframe_points[kf.id];
          const std::size_t step = std::max<std::size_t>(1, kf.cloud->size() / 400);
          for (std::size_t i = 0; i < kf.cloud->size(); i += step) pts.push_back(kf.cloud->xyz_m[i].cast<double>());
        }
        kf.cloud.reset();  // metadata only: the run keeps no clouds alive
        kf.surface_points.clear();
        result_.keyframes.push_back(std::move(kf));
      }
      break;
    case DataKind::Loop:
      recordLoop(*msg.get<LoopConstraint>());
      break;
    case DataKind::LoopCandidate:
      recordCandidate(name, *msg.get<LoopCandidate>());
      break;
    default:
      break;
  }
}

// A moved edge (LoopConstraint::replaces_to_id) replaces the loop it moves: the run keeps the loops
// its optimizer ends with.
void RunRecorder::recordLoop(const LoopConstraint& l) {
  if (l.replaces_to_id >= 0) {
    const auto it = std::find_if(result_.loops.rbegin(), result_.loops.rend(), [&](const LoopConstraint& x) {
      return x.from_id == l.from_id && x.to_id == l.replaces_to_id;
    });
    if (it != result_.loops.rend()) {
      *it = l;
      return;
    }
  }
  result_.loops.push_back(l);
}

// A moved edge's record takes the place of the node's accepted record it replaces (loops.csv and the
// metrics judge where each loop ended); the replaced one goes to moved_loop_candidates.
void RunRecorder::recordCandidate(const std::string& node, const LoopCandidate& c) {
  if (c.replaces_candidate_id >= 0) {
    const auto it = std::find_if(result_.loop_candidates.rbegin(), result_.loop_candidates.rend(),
                                 [&](const std::pair<std::string, LoopCandidate>& x) {
                                   // Same rank too: two accepted candidates of a query can be
                                   // reanchored onto one keyframe.
                                   return x.first == node && x.second.accepted && x.second.query_id == c.query_id &&
                                          x.second.rank == c.rank && x.second.candidate_id == c.replaces_candidate_id;
                                 });
    if (it != result_.loop_candidates.rend()) {
      result_.moved_loop_candidates.push_back(std::move(*it));
      *it = {node, c};
      return;
    }
  }
  result_.loop_candidates.emplace_back(node, c);
}

void RunRecorder::collectSlam() {
  result_.slam.clear();
  for (const auto& [stamp, pose] : slam_by_stamp_) result_.slam.push_back(pose);
}

std::vector<std::string> RunRecorder::closeFiles() {
  std::vector<std::string> failed;
  for (auto* f : {&odom_file_, &gt_file_})
    if (f->isOpen() && !f->close()) failed.push_back(f->describe());
  return failed;
}

}  // namespace rslam::detail
