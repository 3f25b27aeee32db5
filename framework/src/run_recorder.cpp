#include "run_recorder.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "rslam/io/trajectory_io.hpp"
#include "rslam/framework/error.hpp"

namespace rslam::detail {

namespace {

// docs/architecture.md "A run folder" describes both keyframe files.
constexpr char kKeyframesHeader[] = "keyframe_id,stamp_ns,distance_travelled_m,tx_m,ty_m,tz_m,qx,qy,qz,qw\n";
constexpr char kKeyframeCloudsMagic[8] = {'R', 'S', 'L', 'A', 'M', 'K', 'C', '1'};

// Shortest text that reads back to the same double, like the TUM files.
void appendDouble(std::string& out, double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) throw std::logic_error("to_chars failed for a double");
  out.append(buffer, end);
}

// Little-endian whatever the host: the file is read on other machines (and by viewers).
template <typename T>
void appendLittleEndian(std::string& out, T value) {
  static_assert(sizeof(T) == 4 || sizeof(T) == 8);
  std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> bits;
  std::memcpy(&bits, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((bits >> (8 * i)) & 0xffu));
}

}  // namespace

void RunRecorder::openFiles(const boost::filesystem::path& dir) {
  if (!odom_file_.open(dir / "trajectory_odom.tum") ||
      !odom_file_.write("# timestamp tx ty tz qx qy qz qw  (odometry, world <- base)\n"))
    throw RunError(odom_file_.describe(), "");
  if (!gt_file_.open(dir / "ground_truth.tum") ||
      !gt_file_.write("# timestamp tx ty tz qx qy qz qw  (ground truth, world <- base)\n"))
    throw RunError(gt_file_.describe(), "");
  if (!keyframes_file_.open(dir / "keyframes.csv") || !keyframes_file_.write(kKeyframesHeader))
    throw RunError(keyframes_file_.describe(), "");
  if (!keyframe_clouds_file_.open(dir / "keyframe_clouds.bin") ||
      !keyframe_clouds_file_.write(std::string(kKeyframeCloudsMagic, sizeof(kKeyframeCloudsMagic))))
    throw RunError(keyframe_clouds_file_.describe(), "");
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
      if (node == odometry_node_) recordKeyframe(*msg.get<Keyframe>());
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

void RunRecorder::recordKeyframe(Keyframe kf) {
  static const std::vector<Eigen::Vector3d> kNoPoints;
  const std::vector<Eigen::Vector3d>* kept = &kNoPoints;
  // A keyframe without a cloud gets no entry (the overlap rule tells "no cloud" by its absence).
  if (kf.cloud && !kf.cloud->empty()) {
    // Every n-th point, at most ~400: enough to measure scan overlap and to draw a map, small to keep.
    auto& pts = result_.keyframe_points[kf.id];
    const std::size_t step = std::max<std::size_t>(1, kf.cloud->size() / 400);
    for (std::size_t i = 0; i < kf.cloud->size(); i += step) pts.push_back(kf.cloud->xyz_m[i].cast<double>());
    kept = &pts;
    result_.keyframe_clouds[kf.id] = kf.cloud;
  }
  const auto& pts = *kept;
  if (keyframes_file_.isOpen()) {
    // formatTumLine's fields after the stamp: tx ty tz qx qy qz qw, the quaternion's sign fixed.
    const std::string tum = io::formatTumLine({kf.stamp_ns, kf.T_world_base});
    std::string line = std::to_string(kf.id) + "," + std::to_string(kf.stamp_ns) + ",";
    appendDouble(line, kf.distance_travelled_m);
    for (std::size_t i = tum.find(' '); i != std::string::npos; i = tum.find(' ', i + 1)) {
      const std::size_t end = tum.find(' ', i + 1);
      line += ",";
      line += tum.substr(i + 1, end == std::string::npos ? std::string::npos : end - i - 1);
    }
    if (!keyframes_file_.write(line + "\n")) throw RunError(keyframes_file_.describe(), "");
  }
  if (keyframe_clouds_file_.isOpen()) {
    std::string record;
    record.reserve(20 + 12 * pts.size());
    appendLittleEndian(record, static_cast<std::int64_t>(kf.id));
    appendLittleEndian(record, static_cast<std::int64_t>(kf.stamp_ns));
    appendLittleEndian(record, static_cast<std::uint32_t>(pts.size()));
    // The float32 points the cloud held (keyframe_points widened them to double exactly).
    for (const auto& p : pts)
      for (int k = 0; k < 3; ++k) appendLittleEndian(record, static_cast<float>(p[k]));
    if (!keyframe_clouds_file_.write(record)) throw RunError(keyframe_clouds_file_.describe(), "");
  }
  // Metadata only: the cloud lives on in keyframe_clouds (the nodes that keep keyframes hold it
  // anyway), the surface points nowhere.
  kf.cloud.reset();
  kf.surface_points.clear();
  result_.keyframes.push_back(std::move(kf));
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
// metrics judge where each loop ended); the replaced one goes to moved_loop_candidates. A later
// accepted record of a query and rank the node recorded as rejected is its revised decision (e.g.
// loop.tbv's anchor_deferred: accepted once an anchor brought it within reach) and takes that
// record's place: the run judges each candidate by the node's last word on it.
void RunRecorder::recordCandidate(const std::string& node, const LoopCandidate& c) {
  const auto key = std::make_tuple(node, c.query_id, c.rank);
  if (c.replaces_candidate_id < 0 && c.accepted) {
    const auto seen = candidate_index_.find(key);
    if (seen != candidate_index_.end() && !result_.loop_candidates[seen->second].second.accepted) {
      result_.loop_candidates[seen->second].second = c;
      return;
    }
  }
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
  candidate_index_.emplace(key, result_.loop_candidates.size());
  result_.loop_candidates.emplace_back(node, c);
}

void RunRecorder::collectSlam() {
  result_.slam.clear();
  for (const auto& [stamp, pose] : slam_by_stamp_) result_.slam.push_back(pose);
}

std::vector<std::string> RunRecorder::closeFiles() {
  std::vector<std::string> failed;
  for (auto* f : {&odom_file_, &gt_file_, &keyframes_file_, &keyframe_clouds_file_})
    if (f->isOpen() && !f->close()) failed.push_back(f->describe());
  return failed;
}

}  // namespace rslam::detail
