#include "rslam/sim/imu.hpp"

#include <cmath>

#include "rslam/sim/noise.hpp"

namespace rslam::sim {

namespace {
Eigen::Matrix3d rpy(const Eigen::Vector3d& r) {
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
}  // namespace

ImuModel::ImuModel(const ImuConfig& config, const Trajectory& trajectory, std::uint64_t seed)
    : cfg_(config), traj_(&trajectory), seed_(seed) {
  reset();
}

Eigen::Isometry3d ImuModel::T_base_imu() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rpy(cfg_.mount_rpy_rad);
  T.translation() = cfg_.mount_xyz_m;
  return T;
}

void ImuModel::reset() {
  rng_ = makeRng(seed_, "imu");
  index_ = 0;
  std::normal_distribution<double> N01(0.0, 1.0);
  const double sg = cfg_.gyro_bias_stability_deg_per_h * kDegToRad / 3600.0;
  const double sa = cfg_.accel_bias_stability_ug * 1e-6 * kGravity_mps2;
  // Start in the stationary distribution of the bias processes.
  for (int k = 0; k < 3; ++k) {
    bg_[k] = sg * N01(rng_);
    ba_[k] = sa * N01(rng_);
    bg_on_[k] = cfg_.gyro_initial_bias_dps * kDegToRad * N01(rng_);
  }
  roll_err_ = cfg_.ahrs_roll_pitch_error_rad * N01(rng_);
  pitch_err_ = cfg_.ahrs_roll_pitch_error_rad * N01(rng_);
  yaw_err_ = 0.0;
}

ImuSample ImuModel::next(StampNs stamp_ns, double t_s, ImuTruth* truth) {
  std::normal_distribution<double> N01(0.0, 1.0);
  const double dt = 1.0 / cfg_.rate_hz;
  const FrameKinematics k = traj_->kinematics(t_s, T_base_imu());
  const Eigen::Matrix3d R_wi = k.T_world_frame.linear();
  const Eigen::Vector3d f_true = R_wi.transpose() * (k.accel_world_mps2 + Eigen::Vector3d(0, 0, kGravity_mps2));
  const Eigen::Vector3d w_true = k.omega_frame_radps;

  const double gyro_white = cfg_.gyro_noise_density_dps_per_sqrt_hz * kDegToRad * std::sqrt(cfg_.rate_hz);
  const double accel_white = cfg_.accel_noise_density_ug_per_sqrt_hz * 1e-6 * kGravity_mps2 * std::sqrt(cfg_.rate_hz);
  ImuSample s;
  s.stamp_ns = stamp_ns;
  for (int i = 0; i < 3; ++i) {
    s.gyro_radps[i] = w_true[i] + bg_[i] + bg_on_[i] + gyro_white * N01(rng_);
    s.accel_mps2[i] = f_true[i] + ba_[i] + accel_white * N01(rng_);
  }

  // AHRS output: the filter levels with gravity (bounded roll/pitch error) but has no heading
  // reference, so its yaw integrates the residual vertical gyro bias plus a random walk. The tilt
  // error arises where a real AHRS makes it — from accelerometer bias and unmodelled acceleration
  // along the vehicle's own axes — so it is a roll and pitch about the heading-aligned frame
  // (R_h = the true heading, Rz(ψ)): its effect on the vertical drift is the same whichever way
  // the vehicle heads in the world (issue #20; until 2026-12 the errors were about the world's x
  // and y axes, which made every metric depend on world_yaw_deg).
  if (cfg_.ahrs) {
    const double heading = std::atan2(R_wi(1, 0), R_wi(0, 0));
    const Eigen::Matrix3d R_h = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d R_tilt = (Eigen::AngleAxisd(pitch_err_, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll_err_, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
    const Eigen::Matrix3d R_yaw =
        Eigen::AngleAxisd(yaw_err_ + cfg_.ahrs_yaw_offset_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s.orientation = Eigen::Quaterniond(R_yaw * R_h * R_tilt * R_h.transpose() * R_wi).normalized();
  }
  if (truth) {
    truth->gyro_true_radps = w_true;
    truth->specific_force_true_mps2 = f_true;
    truth->gyro_bias_radps = bg_ + bg_on_;
    truth->accel_bias_mps2 = ba_;
    truth->orientation_true = Eigen::Quaterniond(R_wi);
    truth->ahrs_yaw_error_rad = yaw_err_;
  }

  // Advance the error processes to the next sample.
  const double sg = cfg_.gyro_bias_stability_deg_per_h * kDegToRad / 3600.0;
  const double sa = cfg_.accel_bias_stability_ug * 1e-6 * kGravity_mps2;
  const double pg = std::exp(-dt / cfg_.gyro_bias_correlation_s), pa = std::exp(-dt / cfg_.accel_bias_correlation_s);
  const double pr = std::exp(-dt / cfg_.ahrs_roll_pitch_correlation_s);
  for (int i = 0; i < 3; ++i) {
    bg_[i] = pg * bg_[i] + sg * std::sqrt(1.0 - pg * pg) * N01(rng_);
    ba_[i] = pa * ba_[i] + sa * std::sqrt(1.0 - pa * pa) * N01(rng_);
  }
  roll_err_ = pr * roll_err_ + cfg_.ahrs_roll_pitch_error_rad * std::sqrt(1.0 - pr * pr) * N01(rng_);
  pitch_err_ = pr * pitch_err_ + cfg_.ahrs_roll_pitch_error_rad * std::sqrt(1.0 - pr * pr) * N01(rng_);
  const double vertical_bias = (R_wi * (bg_ + bg_on_)).z();
  yaw_err_ += vertical_bias * dt + cfg_.ahrs_yaw_random_walk_deg_per_sqrt_s * kDegToRad * std::sqrt(dt) * N01(rng_);
  ++index_;
  return s;
}

}  // namespace rslam::sim
