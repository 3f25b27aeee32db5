// Orientation of the base frame in the world from an IMU stream, queryable at any stamp (a radar
// scan's). Two sources: the AHRS quaternion of the sample (e.g. Xsens), or, for gyro-only IMUs
// (e.g. the ADIS16448 of the TI recording), gyro integration after an initial levelling from the
// mean accelerometer reading. Both keep a short history so a query between two samples slerps.
#pragma once
#include <Eigen/Geometry>
#include <deque>

#include "rslam/types.hpp"

namespace rslam::doppler {

enum class OrientationSource { Auto, Ahrs, Gyro };

struct OrientationTrackerOptions {
  // Auto: AHRS if the first sample carries a valid orientation, gyro integration otherwise.
  OrientationSource source = OrientationSource::Auto;
  // Two samples further apart than this do not bracket a query (and are not integrated across).
  double max_gap_s = 0.1;
  // Gyro mode: accelerometer samples averaged for the initial roll/pitch.
  int levelling_samples = 20;
  // Rotate the world about z so that the first orientation has zero yaw (AHRS yaw is arbitrary).
  bool zero_initial_yaw = true;
  Eigen::Quaterniond q_base_imu = Eigen::Quaterniond::Identity();  // base ← imu
};

enum class OrientationStatus { Ok, Gap, NoData };

struct OrientationQuery {
  OrientationStatus status = OrientationStatus::NoData;
  Eigen::Quaterniond q_world_base = Eigen::Quaterniond::Identity();  // valid when Ok
  Eigen::Vector3d gyro_base_radps = Eigen::Vector3d::Zero();         // valid when Ok
};

class OrientationTracker {
 public:
  OrientationTracker() = default;
  explicit OrientationTracker(const OrientationTrackerOptions& options) : options_(options) {}

  // Samples must come in non-decreasing stamp order; samples with a non-finite gyro are dropped.
  void add(const ImuSample& sample);
  // Ok: slerp between the bracketing samples (or the nearest one within max_gap_s at either end,
  // propagated with its gyro); Gap: the bracketing samples are more than max_gap_s apart;
  // NoData: no sample within max_gap_s of the stamp on the side that has data.
  OrientationQuery query(StampNs stamp_ns) const;
  // Drops history older than stamp_ns, keeping the last sample before it for interpolation.
  void pruneBefore(StampNs stamp_ns);

  bool empty() const { return history_.empty(); }
  StampNs latestStamp() const { return history_.empty() ? 0 : history_.back().stamp_ns; }
  OrientationSource activeSource() const { return active_; }
  std::size_t droppedSamples() const { return dropped_; }

 private:
  struct Entry {
    StampNs stamp_ns = 0;
    Eigen::Quaterniond q_frame_imu = Eigen::Quaterniond::Identity();  // before prefix_ is applied
    Eigen::Vector3d gyro_imu_radps = Eigen::Vector3d::Zero();
    bool gap_before = false;  // not integrated from the previous entry
  };
  Eigen::Quaterniond worldFromImu(const Eigen::Quaterniond& q_frame_imu) const;

  OrientationTrackerOptions options_;
  OrientationSource active_ = OrientationSource::Auto;  // decided on the first sample
  std::deque<Entry> history_;
  // AHRS: the yaw correction; gyro: the levelling. Applied on query as world ← frame.
  Eigen::Quaterniond prefix_ = Eigen::Quaterniond::Identity();
  bool have_last_ = false;
  Entry last_;  // the newest sample, also kept when pruned from history_
  // Gyro mode levelling: accelerometer sum expressed in the first IMU frame.
  Eigen::Vector3d accel_sum_ = Eigen::Vector3d::Zero();
  int accel_count_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace rslam::doppler
