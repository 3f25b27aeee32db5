// Doppler+IMU odometry (Kubelka et al. 2024, the odometry of the paper): the radar's linear
// ego-velocity from 3-point RANSAC on the Doppler velocities, rotated into the world with the IMU
// orientation, integrated to a position. No scan matching.
//
// Timing: a scan is processed once the IMU stream has passed its stamp (so the orientation is
// interpolated, not extrapolated), or once any message more than max_imu_gap_s later has arrived
// (then no bracketing IMU sample can come any more), or in finish(). Outputs therefore lag the
// radar input by at most one IMU period in normal operation.
#pragma once
#include <Eigen/Geometry>
#include <deque>
#include <fstream>
#include <memory>
#include <string>

#include "rslam/doppler/ego_velocity.hpp"
#include "rslam/doppler/online_calibration.hpp"
#include "rslam/doppler/orientation_tracker.hpp"
#include "rslam/keyframes.hpp"
#include "rslam/param_binding.hpp"
#include "rslam/roles.hpp"
#include "rslam/surface_points/surface_points.hpp"

namespace rslam::doppler {

class DopplerImuOdometry : public Odometry {
 public:
  enum InputPort : std::size_t { kRadarIn = 0, kImuIn = 1 };
  enum OutputPort : std::size_t { kPoseOut = 0, kKeyframeOut = 1, kInliersOut = 2 };

  static ParamSchema schema();
  void configure(const Params& params, Context& context) override;
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(std::size_t input_port, const Message& msg, Emitter& out) override;
  void finish(Emitter& out) override;

 private:
  struct PendingScan {
    StampNs stamp_ns = 0;
    std::shared_ptr<const RadarCloud> cloud;
  };
  // A scan's ego-velocity in the base frame; degraded when held from the previous scan.
  struct BaseVelocity {
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    bool degraded = false;
    // velocity_mps = unscaled_mps / k̂ − lever_mps (online calibration; k̂ = 1 without it).
    Eigen::Vector3d unscaled_mps = Eigen::Vector3d::Zero();
    Eigen::Vector3d lever_mps = Eigen::Vector3d::Zero();
  };
  void processReadyScans(StampNs now_ns, bool flush, Emitter& out);
  void processScan(const PendingScan& scan, Emitter& out);
  // Returns whether the gyro rate at t is known (then in gyro_base_radps).
  bool updateOrientation(StampNs t_ns, Eigen::Vector3d& gyro_base_radps);
  EgoVelocityResult egoVelocityOf(const PendingScan& scan, bool rate_known, const Eigen::Vector3d& gyro_base_radps);
  BaseVelocity baseVelocityOf(const EgoVelocityResult& ego, StampNs t_ns, bool rate_known,
                              const Eigen::Vector3d& gyro_base_radps);
  void integrate(StampNs t_ns, const Eigen::Matrix3d& R_world_base, const BaseVelocity& v,
                 const Eigen::Vector3d& velocity_world_mps);
  void addKeyframe(StampNs t_ns, const Eigen::Isometry3d& T_world_base, const Eigen::Matrix3d& R_world_base,
                   const std::shared_ptr<RadarCloud>& inliers, Emitter& out);
  std::shared_ptr<RadarCloud> inlierCloudInBase(const RadarCloud& cloud, const EgoVelocityResult& ego) const;
  // Online calibration (online_calibration.hpp): the scale pair ending at a new keyframe, and the
  // estimates at it (calibration.csv).
  bool calibrating() const { return calibration_options_.mount_yaw || calibration_options_.scale; }
  // The radar mount with the estimated mounting yaw (T_base_radar when not calibrating it).
  Eigen::Isometry3d calibratedMount() const;
  void addScalePair(const Keyframe& kf);
  void writeCalibrationRow(const Keyframe& kf);

  // The parameters bound to the members below (one declaration each; doppler_imu_odometry.cpp).
  static const ParamBinding<DopplerImuOdometry>& binding();
  static void bindDetectionFilter(ParamBinding<DopplerImuOdometry>& b);
  static void bindRansac(ParamBinding<DopplerImuOdometry>& b);
  static void bindOrientation(ParamBinding<DopplerImuOdometry>& b);
  static void bindKeyframesAndOutput(ParamBinding<DopplerImuOdometry>& b);
  static void bindCalibration(ParamBinding<DopplerImuOdometry>& b);

  Context* context_ = nullptr;
  // Configuration (from the schema; the initial values are the parameters' defaults).
  EgoVelocityOptions ego_options_;
  EgoVelocityEstimator estimator_;
  OrientationTrackerOptions orientation_options_;
  Eigen::Isometry3d T_base_radar_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_imu_ = Eigen::Isometry3d::Identity();
  KeyframePolicy keyframe_policy_;
  bool compensate_lever_arm_ = true;
  double rotation_sigma_rad_per_sqrt_s_ = degToRad(0.1);
  double degraded_velocity_sigma_mps_ = 1.0;
  std::string base_frame_id_ = "base_link";
  bool surface_points_enabled_ = true;
  surface::SurfacePointOptions surface_options_;
  StampNs max_imu_gap_ns_ = 0;
  // Warnings about scans without a usable IMU orientation: one per gap (at most kMaxGapWarnings),
  // one for scans without any IMU; the counters in metrics.json have the totals.
  bool in_imu_gap_ = false;
  int imu_gap_warnings_ = 0;
  bool warned_without_imu_ = false;
  bool motion_prior_ = true;
  double motion_prior_gate_mps_ = 0.2;
  double motion_prior_max_accel_mps2_ = 2.0;
  double nonholonomic_max_off_axis_mps_ = 0.0;
  CalibrationOptions calibration_options_;
  ComponentRef calibration_registration_spec_{"registration.cfear", ""};

  // State.
  OrientationTracker orientation_;
  std::deque<PendingScan> pending_;
  std::uint64_t scan_index_ = 0;
  bool have_pose_ = false;
  StampNs last_stamp_ns_ = 0;
  Eigen::Quaterniond q_world_base_ = Eigen::Quaterniond::Identity();  // held through IMU gaps
  Eigen::Vector3d position_world_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_base_mps_ = Eigen::Vector3d::Zero();  // held through degraded scans
  Eigen::Vector3d velocity_world_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d unscaled_velocity_base_mps_ = Eigen::Vector3d::Zero();  // held like velocity_base_mps_
  Eigen::Vector3d lever_velocity_base_mps_ = Eigen::Vector3d::Zero();
  // The last non-degraded ego-velocity (radar frame) and its stamp: the motion prior.
  bool have_good_velocity_ = false;
  StampNs good_velocity_stamp_ns_ = 0;
  Eigen::Vector3d good_velocity_radar_mps_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d position_covariance_world_ = Eigen::Matrix3d::Zero();
  double rotation_variance_rad2_ = 0.0;
  double distance_travelled_m_ = 0.0;
  // Keyframes.
  bool have_keyframe_ = false;
  std::int64_t next_keyframe_id_ = 0;
  Eigen::Isometry3d T_world_keyframe_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> covariance_since_keyframe_ = Eigen::Matrix<double, 6, 6>::Zero();
  // Calibration: the estimator, the registration of scale pairs, and the Doppler-integrated
  // positions without 1/k̂ (unscaled) and of the lever arm alone, with their last velocities
  // (world frame), so that a pair's displacement can be rescaled by any k.
  OnlineCalibration calibration_;
  std::shared_ptr<Registration> calibration_registration_;
  Eigen::Vector3d unscaled_position_world_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_position_world_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d unscaled_velocity_world_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_velocity_world_mps_ = Eigen::Vector3d::Zero();
  struct PairKeyframe {
    Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
    Eigen::Vector3d unscaled_position_world_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d lever_position_world_m = Eigen::Vector3d::Zero();
    double distance_travelled_m = 0.0;
    StampNs stamp_ns = 0;
    AlignmentInput input;
  };
  std::deque<PairKeyframe> pair_keyframes_;  // the last pair_distance_m and one more
  std::ofstream calibration_csv_;
  // One row per registered scale pair (calibration_pairs.csv): what each registration said and
  // whether the estimate used it — the estimate's history alone cannot tell a lock-in from a bias.
  std::ofstream calibration_pairs_csv_;
};

}  // namespace rslam::doppler
