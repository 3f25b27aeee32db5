#include "rslam/doppler/orientation_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace rslam::doppler {

namespace {

// A quaternion is used as an AHRS output only if it is (close to) unit: drivers of IMUs without
// an AHRS publish all zeros (the TI recording) or leave the field empty.
bool usableOrientation(const std::optional<Eigen::Quaterniond>& q) {
  if (!q) return false;
  if (!q->coeffs().allFinite()) return false;
  return std::abs(q->norm() - 1.0) < 0.1;
}

Eigen::Quaterniond expMap(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * rotation_vector.x(), 0.5 * rotation_vector.y(), 0.5 * rotation_vector.z())
        .normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

Eigen::Quaterniond OrientationTracker::worldFromImu(const Eigen::Quaterniond& q_frame_imu) const {
  return (prefix_ * q_frame_imu).normalized();
}

void OrientationTracker::add(const ImuSample& sample) {
  if (!sample.gyro_radps.allFinite()) {
    ++dropped_;
    return;
  }
  if (active_ == OrientationSource::Auto) {
    if (options_.source == OrientationSource::Auto)
      active_ = usableOrientation(sample.orientation) ? OrientationSource::Ahrs : OrientationSource::Gyro;
    else
      active_ = options_.source;
  }

  Entry e;
  e.stamp_ns = sample.stamp_ns;
  e.gyro_imu_radps = sample.gyro_radps;
  const double max_gap_ns = options_.max_gap_s * 1e9;

  if (active_ == OrientationSource::Ahrs) {
    // A sample without orientation cannot be used; its absence shows up as a gap in time.
    if (!usableOrientation(sample.orientation)) {
      ++dropped_;
      return;
    }
    e.q_frame_imu = sample.orientation->normalized();
    if (!have_last_ && options_.zero_initial_yaw) {
      const Eigen::Matrix3d R_world_base = (e.q_frame_imu * options_.q_base_imu.conjugate()).toRotationMatrix();
      prefix_ = Eigen::Quaterniond(Eigen::AngleAxisd(-yawOf(R_world_base), Eigen::Vector3d::UnitZ()));
    }
    e.gap_before = have_last_ && static_cast<double>(e.stamp_ns - last_.stamp_ns) > max_gap_ns;
  } else {
    if (!have_last_) {
      e.q_frame_imu = Eigen::Quaterniond::Identity();  // the first IMU frame is the reference
    } else {
      const double dt_s = nsToSeconds(e.stamp_ns - last_.stamp_ns);
      if (dt_s * 1e9 > max_gap_ns || dt_s < 0.0) {
        // Integrating a long gap with two end-point rates would invent rotation: hold instead.
        e.q_frame_imu = last_.q_frame_imu;
        e.gap_before = true;
      } else {
        // Trapezoid rate over the interval, applied in the body frame.
        const Eigen::Vector3d omega = 0.5 * (last_.gyro_imu_radps + e.gyro_imu_radps);
        e.q_frame_imu = (last_.q_frame_imu * expMap(omega * dt_s)).normalized();
      }
    }
    if (accel_count_ < options_.levelling_samples && sample.accel_mps2.allFinite()) {
      accel_sum_ += e.q_frame_imu * sample.accel_mps2;
      ++accel_count_;
      // At rest the accelerometer measures the reaction to gravity, i.e. world +z in the IMU
      // frame; the minimal rotation taking it to +z levels the frame without adding yaw.
      if (accel_sum_.norm() > 1e-6 * accel_count_) {
        const Eigen::Quaterniond levelling = Eigen::Quaterniond::FromTwoVectors(accel_sum_, Eigen::Vector3d::UnitZ());
        prefix_ = levelling;
        if (options_.zero_initial_yaw) {
          const Eigen::Matrix3d R_world_base = (levelling * options_.q_base_imu.conjugate()).toRotationMatrix();
          prefix_ = Eigen::Quaterniond(Eigen::AngleAxisd(-yawOf(R_world_base), Eigen::Vector3d::UnitZ())) * levelling;
        }
      }
    }
  }
  history_.push_back(e);
  last_ = e;
  have_last_ = true;
}

OrientationQuery OrientationTracker::query(StampNs t) const {
  OrientationQuery out;
  if (history_.empty()) return out;
  const double max_gap_ns = options_.max_gap_s * 1e9;
  const Eigen::Quaterniond q_imu_base = options_.q_base_imu.conjugate();
  const Eigen::Matrix3d R_base_imu = options_.q_base_imu.toRotationMatrix();

  auto upper =
      std::lower_bound(history_.begin(), history_.end(), t, [](const Entry& e, StampNs s) { return e.stamp_ns < s; });
  Eigen::Quaterniond q_frame_imu;
  Eigen::Vector3d gyro_imu;
  if (upper == history_.end()) {
    // After the newest sample: propagate it with its rate over the (short) remaining interval.
    const Entry& last = history_.back();
    const double dt_ns = static_cast<double>(t - last.stamp_ns);
    if (dt_ns > max_gap_ns) {
      out.status = OrientationStatus::Gap;
      return out;
    }
    q_frame_imu = last.q_frame_imu * expMap(last.gyro_imu_radps * (dt_ns * 1e-9));
    gyro_imu = last.gyro_imu_radps;
  } else if (upper == history_.begin()) {
    const Entry& first = *upper;
    const double dt_ns = static_cast<double>(first.stamp_ns - t);
    if (dt_ns > max_gap_ns) {
      out.status = OrientationStatus::NoData;
      return out;
    }
    q_frame_imu = first.q_frame_imu * expMap(-first.gyro_imu_radps * (dt_ns * 1e-9));
    gyro_imu = first.gyro_imu_radps;
  } else {
    const Entry& b = *upper;
    const Entry& a = *(upper - 1);
    const double span_ns = static_cast<double>(b.stamp_ns - a.stamp_ns);
    if (span_ns > max_gap_ns || b.gap_before) {
      out.status = OrientationStatus::Gap;
      return out;
    }
    const double u = span_ns > 0.0 ? static_cast<double>(t - a.stamp_ns) / span_ns : 1.0;
    q_frame_imu = a.q_frame_imu.slerp(u, b.q_frame_imu);
    gyro_imu = (1.0 - u) * a.gyro_imu_radps + u * b.gyro_imu_radps;
  }
  out.status = OrientationStatus::Ok;
  out.q_world_base = (worldFromImu(q_frame_imu) * q_imu_base).normalized();
  out.gyro_base_radps = R_base_imu * gyro_imu;
  return out;
}

void OrientationTracker::pruneBefore(StampNs t) {
  while (history_.size() > 1 && history_[1].stamp_ns <= t) history_.pop_front();
}

}  // namespace rslam::doppler
