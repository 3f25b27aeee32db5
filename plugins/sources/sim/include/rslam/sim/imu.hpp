// IMU with AHRS (Xsens MTi-30-like in the unreferenced-heading "VRU" mode): gyro and specific
// force with white noise and Gauss-Markov bias instability; an orientation output whose roll and
// pitch stay within a fraction of a degree while yaw drifts with the integrated gyro bias plus a
// random walk.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <random>

#include "rslam/sim/config.hpp"
#include "rslam/sim/trajectory.hpp"
#include "rslam/types.hpp"

namespace rslam::sim {

struct ImuTruth {
  Eigen::Vector3d gyro_true_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_true_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_true = Eigen::Quaterniond::Identity();  // world ← imu
  double ahrs_yaw_error_rad = 0.0;
};

class ImuModel {
 public:
  ImuModel(const ImuConfig& config, const Trajectory& trajectory, std::uint64_t seed);

  Eigen::Isometry3d T_base_imu() const;
  // Samples are sequential (bias and AHRS errors are random walks): each call returns the next
  // one, at t = index / rate_hz after the start; reset() starts over with the same numbers.
  ImuSample next(StampNs stamp_ns, double t_s, ImuTruth* truth = nullptr);
  void reset();
  std::uint64_t index() const { return index_; }
  const ImuConfig& config() const { return cfg_; }

 private:
  ImuConfig cfg_;
  const Trajectory* traj_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::uint64_t index_ = 0;
  Eigen::Vector3d bg_, ba_, bg_on_;
  double roll_err_ = 0, pitch_err_ = 0, yaw_err_ = 0;
};

}  // namespace rslam::sim
