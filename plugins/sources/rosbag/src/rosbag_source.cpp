#include "rslam/rosbag/rosbag_source.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <rslam/io/trajectory_io.hpp>

namespace rslam::bagio {

namespace {
const std::vector<double> kIdentity{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0};
}

ParamSchema RosbagSource::schema() {
  ParamSchema s;
  s.add("path", "", "path", "ROS1 bag file to read; a relative path is relative to the file that sets it.");
  s.add("radar_topic", "/hugin_raf_1/radar_data", "",
        "sensor_msgs/PointCloud2 topic of the radar (TI bag: /ti_mmwave/radar_scan_pcl).");
  s.add("imu_topic", "/imu/data", "",
        "sensor_msgs/Imu topic (TI bag: /sensor_platform/imu); empty reads the radar only.");
  s.add("x_field", "x", "", "PointCloud2 field with the x coordinate (read by name, never by offset).");
  s.add("y_field", "y", "", "PointCloud2 field with the y coordinate.");
  s.add("z_field", "z", "", "PointCloud2 field with the z coordinate.");
  s.add(
      "doppler_field", "doppler", "",
      "PointCloud2 field with the radial velocity: 'doppler' on the Hugin (Mine-and-Forest), 'velocity' on TI mmWave.");
  s.add("power_field", "power", "",
        "PointCloud2 field with the return strength: 'power' on the Hugin, 'intensity' on TI mmWave.");
  s.add("doppler_sign", 1, "",
        "+1 if the sensor reports positive Doppler for targets moving away (the SDK convention), -1 to flip.")
      .range(-1, 1);
  s.add("T_base_radar", kIdentity, "m, quaternion",
        "Radar pose in the base frame [x, y, z, qx, qy, qz, qw]; points are transformed into the base frame. "
        "Hugin (y forward): [0, 0, 0, 0, 0, -0.7071067811865476, 0.7071067811865476].");
  s.add("T_base_imu", kIdentity, "m, quaternion",
        "IMU pose in the base frame [x, y, z, qx, qy, qz, qw]; gyro, accelerometer and orientation are rotated "
        "into the base frame (no lever-arm correction). Not in the Mine-and-Forest /tf: configure it.");
  s.add("base_frame", "base_link", "", "frame_id given to the clouds after the transform; empty keeps the bag's.");
  s.add("start_s", 0.0, "s", "Start of the time window, from the bag's first receive time.").min(0.0);
  s.add("duration_s", 0.0, "s", "Length of the time window; 0 reads to the end of the bag.").min(0.0);
  s.add("reorder_window_s", 0.5, "s",
        "How late (in header-stamp time) a message may arrive and still be put in stamp order; later ones are "
        "dropped and counted.")
      .range(0.0, 60.0);
  s.add("stamp_source", "header", "",
        "Message stamps: 'header' stamps; 'trigger' stamps each scan with the preceding trigger_topic header "
        "(TI bag: its radar header stamps are zero); 'receive' uses bag receive time for every topic.")
      .choices({"header", "trigger", "receive"});
  s.add("trigger_topic", "", "",
        "std_msgs/Header trigger topic for stamp_source 'trigger' (TI bag: /sensor_platform/radar_right/trigger).");
  s.add("on_corrupt", "error", "",
        "A damaged bag: 'error' delivers the intact part then fails; 'stop' ends the data there with a warning "
        "and the counter corrupt_bag.")
      .choices({"error", "stop"});
  s.add("reindex_tool", "rosbag", "",
        "Command that rebuilds a truncated bag's index (`rosbag`, Debian package python3-rosbag): a bag without "
        "an index is reindexed into a copy under the run folder's recovered_bags/, its intact part read, then "
        "on_corrupt applies. Empty: a truncated bag fails at open.");
  s.add("max_nonfinite_imu_fraction", 0.05, "fraction",
        "Largest share of IMU messages with a NaN or infinite gyro, accelerometer or orientation that the run "
        "accepts (checked from the 100th IMU message on, and at the end); more is an error. Such messages are "
        "counted (nonfinite_imu) either way: without a finite gyro and accelerometer they are dropped, with only a "
        "non-finite orientation they are delivered without orientation. 1 accepts any number.")
      .range(0.0, 1.0);
  s.add("ground_truth", "", "path",
        "Ground-truth trajectory (TUM, or the dataset CSV sec, nsec, x, y, z, qx, qy, qz, qw) emitted on the "
        "ground_truth port, interleaved by stamp; empty: none.");
  return s;
}

std::vector<PortSpec> RosbagSource::outputs() const {
  return {{"radar", DataKind::RadarCloud, "Radar clouds in the base frame, one per scan (empty scans too).", false},
          {"imu", DataKind::Imu, "IMU samples in the base frame.", false},
          {"ground_truth", DataKind::GroundTruth, "Ground-truth poses within the bag's stamp span.", false}};
}

void RosbagSource::configure(const Params& p, Context& context) {
  ctx_ = &context;
  const std::string path = p.getString("path");
  if (path.empty()) throw std::runtime_error("source.rosbag: parameter 'path' is empty; set it to a ROS1 .bag file.");

  BagReaderOptions o;
  o.radar_topic = p.getString("radar_topic");
  o.imu_topic = p.getString("imu_topic");
  o.fields.x = p.getString("x_field");
  o.fields.y = p.getString("y_field");
  o.fields.z = p.getString("z_field");
  o.fields.doppler = p.getString("doppler_field");
  o.fields.power = p.getString("power_field");
  const int sign = p.getInt("doppler_sign");
  if (sign != 1 && sign != -1)
    throw std::runtime_error("source.rosbag: doppler_sign must be +1 or -1, found " + std::to_string(sign));
  o.doppler_sign = sign;
  o.T_base_radar = poseFromList(p.get<std::vector<double>>("T_base_radar"), "source.rosbag: T_base_radar");
  o.T_base_imu = poseFromList(p.get<std::vector<double>>("T_base_imu"), "source.rosbag: T_base_imu");
  o.base_frame = p.getString("base_frame");
  o.start_s = p.getDouble("start_s");
  o.duration_s = p.getDouble("duration_s");
  o.reorder_window_s = p.getDouble("reorder_window_s");
  o.stamp_source = parseStampSource(p.getString("stamp_source"));
  o.trigger_topic = p.getString("trigger_topic");
  o.on_corrupt = parseCorruptPolicy(p.getString("on_corrupt"));
  o.reindex_tool = p.getString("reindex_tool");
  o.recovery_dir = context.runDirectory();
  o.max_nonfinite_imu_fraction = p.getDouble("max_nonfinite_imu_fraction");

  reader_ = std::make_unique<BagReader>(context.resolvePath(path), o);

  const std::string gt_path = p.getString("ground_truth");
  if (!gt_path.empty()) {
    ground_truth_ = io::readTrajectory(context.resolvePath(gt_path), "auto");
    std::stable_sort(ground_truth_.begin(), ground_truth_.end(),
                     [](const GroundTruthPose& a, const GroundTruthPose& b) { return a.stamp_ns < b.stamp_ns; });
  }
}

bool RosbagSource::next(Emitter& out) {
  if (!pending_ && !reader_done_) {
    try {
      pending_ = reader_->next();
    } catch (...) {
      report();
      throw;
    }
    if (!pending_) reader_done_ = true;
  }
  if (pending_ && !first_bag_stamp_) {
    first_bag_stamp_ = pending_->stamp_ns;
    // Ground truth before the bag's (window's) data has nothing to be compared with.
    while (gt_index_ < ground_truth_.size() && ground_truth_[gt_index_].stamp_ns < *first_bag_stamp_) ++gt_index_;
  }
  if (gt_index_ < ground_truth_.size() && first_bag_stamp_) {
    const GroundTruthPose& g = ground_truth_[gt_index_];
    const bool due = pending_ ? g.stamp_ns < pending_->stamp_ns : g.stamp_ns <= *last_bag_stamp_;
    if (due) {
      ++gt_index_;
      ++gt_emitted_;
      out.emit(kGroundTruthPort, makeMessage(g.stamp_ns, g));
      return true;
    }
  }
  if (pending_) {
    Message m = std::move(*pending_);
    pending_.reset();
    last_bag_stamp_ = m.stamp_ns;
    out.emit(m.kind() == DataKind::RadarCloud ? kRadarPort : kImuPort, std::move(m));
    return true;
  }
  report();
  return false;
}

double RosbagSource::progress() const { return reader_ ? reader_->progress() : 0.0; }

void RosbagSource::report() {
  if (reported_ || !ctx_ || !reader_) return;
  reported_ = true;
  const BagReaderStats& s = reader_->stats();
  auto c = [&](const char* name, std::size_t v) { ctx_->count(name, static_cast<double>(v)); };
  c("radar_scans", s.radar_scans);
  c("imu_samples", s.imu_samples);
  c("points", s.points);
  c("ground_truth_poses", gt_emitted_);
  c("empty_scans", s.empty_scans);
  c("dropped_nonfinite_points", s.nonfinite_points_dropped);
  c("dropped_out_of_order", s.dropped_out_of_order);
  c("dropped_duplicate_stamp", s.dropped_duplicate_stamp);
  c("dropped_no_trigger", s.dropped_no_trigger);
  c("unused_triggers", s.unused_triggers);
  c("corrupt_bag", s.corrupt ? 1 : 0);
  c("triggers_out_of_order", s.triggers_out_of_order);
  c("nonfinite_imu", s.nonfinite_imu);
  c("dropped_nonfinite_imu", s.dropped_nonfinite_imu);
  c("library_log_lines", s.library_log_lines);

  std::ostringstream os;
  os << "read '" << reader_->path() << "': " << s.radar_scans << " scans (" << s.points << " points, " << s.empty_scans
     << " empty), " << s.imu_samples << " IMU samples, " << gt_emitted_ << " ground-truth poses";
  ctx_->log(LogLevel::Info, os.str());
  const std::size_t dropped =
      s.nonfinite_points_dropped + s.dropped_out_of_order + s.dropped_duplicate_stamp + s.dropped_no_trigger;
  if (dropped > 0) {
    std::ostringstream w;
    w << "dropped " << s.nonfinite_points_dropped << " non-finite points, " << s.dropped_out_of_order
      << " messages later than reorder_window_s, " << s.dropped_duplicate_stamp << " duplicate stamps, "
      << s.dropped_no_trigger << " scans without a trigger";
    ctx_->log(LogLevel::Warn, w.str());
  }
  if (s.triggers_out_of_order > 0)
    ctx_->log(LogLevel::Warn,
              std::to_string(s.triggers_out_of_order) +
                  " trigger stamps were earlier than the trigger before them: the scans they stamp were "
                  "put back in stamp order (the sensor's order is not the bag's)");
  if (s.nonfinite_imu > 0)
    ctx_->log(LogLevel::Warn, std::to_string(s.nonfinite_imu) + " of " + std::to_string(s.imu_messages_read) +
                                  " IMU messages had a NaN or infinite value (" +
                                  std::to_string(s.dropped_nonfinite_imu) +
                                  " dropped, the others delivered without orientation)");
  if (s.library_log_lines > kMaxLibraryLogLines)
    ctx_->log(LogLevel::Warn, "rosbag_storage logged " + std::to_string(s.library_log_lines) +
                                  " lines while reading '" + reader_->path() + "'; the first " +
                                  std::to_string(kMaxLibraryLogLines) + " were printed (counter library_log_lines)");
  if (s.corrupt) ctx_->log(LogLevel::Warn, s.corrupt_message);
}

}  // namespace rslam::bagio
