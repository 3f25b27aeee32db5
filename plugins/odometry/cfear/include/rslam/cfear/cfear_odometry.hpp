// CFEAR spinning-radar odometry (Adolfsson et al., CFEAR-3 defaults): per polar scan
//   k-strongest filter → motion compensation of every azimuth by its capture time (with the
//   current velocity estimate) → 2D oriented surface points (rslam_surface_points) →
//   scan-to-keyframes CFEAR registration against a sliding window of keyframes in the world frame,
//   starting from a constant-velocity guess → keyframe when the motion since the last exceeds
//   1.5 m or 5° (rslam::KeyframePolicy).
// The pose of a scan is the base pose at the scan's stamp (its first azimuth, the PolarScan
// convention); every point is compensated to that instant.
// Optional gyro aid (not in CFEAR): with the `imu` input connected the prediction's yaw between
// two scans is the integrated gyro's instead of the constant velocity's, and
// motion_prior_yaw_sigma_deg then weighs that measured yaw inside the registration — the
// heading through the gentle bends of a tunnel, where the walls barely constrain it.
// Optional median speed (speed_median_scans > 1, not in CFEAR): the prediction's forward speed is
// the median of the last N scans' instead of the last scan's, so one registration that snaps to a
// wrong minimum along a tunnel is not carried by the degeneracy handling through every degenerate
// scan after it (docs/results.md, session 16).
#pragma once
#include <Eigen/Geometry>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "rslam/features/kstrongest.hpp"
#include "rslam/keyframes.hpp"
#include "rslam/param_binding.hpp"
#include "rslam/registration/cfear_registration.hpp"
#include "rslam/roles.hpp"
#include "rslam/surface_points/surface_points.hpp"

namespace rslam::cfear {

// A planar body twist (base frame): forward/lateral velocity and yaw rate.
struct PlanarTwist {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

// The SE(2) exponential of twist × dt (exact, also for large rotations) and its inverse.
Eigen::Isometry3d integrateTwist(const PlanarTwist& twist, double dt_s);
PlanarTwist twistBetween(const Eigen::Isometry3d& T_a_b, double dt_s);

// Moves the points of a cloud (base frame, captured at stamp + time_offset_s) to the base frame
// at the stamp, assuming the constant twist: p ← Exp(ξ τ) p.
void compensateMotion(RadarCloud& cloud_base, const std::vector<float>& time_offset_s, const PlanarTwist& twist);

class CfearOdometry : public Odometry {
 public:
  enum InputPort : std::size_t { kScanIn = 0, kImuIn = 1 };
  enum OutputPort : std::size_t { kPoseOut = 0, kKeyframeOut = 1, kInliersOut = 2 };

  static ParamSchema schema();
  void configure(const Params& params, Context& context) override;
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(std::size_t input_port, const Message& msg, Emitter& out) override;
  // Emits keyframes still waiting for a velocity estimate (see below), uncompensated.
  void finish(Emitter& out) override;

  // The velocity estimate used for the next scan's prediction and compensation.
  const PlanarTwist& twist() const { return twist_; }

  // The gyro's yaw increment (base frame, rad) from t0 to t1: the piecewise-linear yaw rate of
  // the samples received, held flat beyond the first and last sample for at most max_imu_gap_s;
  // nothing when a gap between samples (or at either end) is longer than that.
  std::optional<double> gyroYawBetween(StampNs t0_ns, StampNs t1_ns) const;

 private:
  // A scan's compensated cloud and its surface points (base frame).
  struct Frame {
    std::shared_ptr<const RadarCloud> cloud;
    std::vector<SurfacePoint> surface_points;
  };
  // Keyframes taken before the first velocity estimate (the first scan, typically) could not be
  // motion compensated; at ~10 m/s their far side is smeared by ~2 m, which biases every scan
  // registered against them and, through the velocity estimate, the compensation of the next
  // ones (measured: the estimate oscillates and diverges). They are kept raw, rebuilt once the
  // first velocity is known, and only then emitted.
  struct WindowKeyframe {
    std::int64_t id = 0;
    Eigen::Isometry3d T_world_base;
    std::shared_ptr<const TargetSet> target;
    std::shared_ptr<const RadarCloud> raw_base;  // set while the keyframe waits for compensation
    std::shared_ptr<Keyframe> pending;           // not emitted yet
  };

  // A scan's registration against the keyframe window: the pose, and the result it came from.
  struct ScanRegistration {
    Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
    RegistrationResult reg;
    bool degraded = false;  // no registration: the pose is the prediction
  };

  void processScan(const PolarScan& scan, Emitter& out);
  RadarCloud kStrongestInBase(const PolarScan& scan, double dt_s) const;
  // The constant-velocity prediction, with the gyro's yaw when the imu input is connected.
  PlanarTwist predictedTwist(StampNs stamp_ns, double dt_s) const;
  ScanRegistration registerScan(StampNs stamp_ns, double dt_s, const RadarCloud& raw, Frame& frame);
  void updateTwist(const Eigen::Isometry3d& T_world_base, double dt_s);
  void addKeyframe(const PolarScan& scan, const RadarCloud& raw, const Frame& frame, const ScanRegistration& s,
                   Emitter& out);
  Frame buildFrame(const RadarCloud& raw_base, const PlanarTwist* twist) const;
  void compensatePendingKeyframes(Emitter& out);
  Eigen::Matrix<double, 6, 6> covarianceFrom(const RegistrationResult& r, bool degraded) const;

  // The parameters bound to the members below (one declaration each; cfear_odometry.cpp).
  static const ParamBinding<CfearOdometry>& binding();

  Context* context_ = nullptr;
  // Configuration (from the schema; the initial values are the parameters' defaults).
  features::KStrongestOptions kstrongest_;
  surface::SurfacePointOptions surface_;
  std::unique_ptr<CfearRegistration> registration_;
  KeyframePolicy keyframe_policy_;
  int window_keyframes_ = 4;
  int speed_median_scans_ = 1;
  bool motion_compensation_ = true;
  int compensation_passes_ = 2;
  double scan_period_s_ = 0.25;
  Eigen::Isometry3d T_base_radar_ = Eigen::Isometry3d::Identity();
  std::string base_frame_id_ = "base_link";
  double registration_sigma_m_ = 0.1;
  double degraded_position_sigma_m_ = 1.0;
  double degraded_yaw_sigma_rad_ = degToRad(5.0);
  double prior_position_sigma_m_ = 0.0;  // 0: no motion prior inside the registration
  double prior_yaw_sigma_rad_ = 0.0;
  double max_imu_gap_s_ = 0.1;
  Eigen::Matrix3d R_base_imu_ = Eigen::Matrix3d::Identity();

  // State.
  bool have_pose_ = false;
  StampNs last_stamp_ns_ = 0;
  Eigen::Isometry3d T_world_last_ = Eigen::Isometry3d::Identity();
  PlanarTwist twist_;
  bool have_twist_ = false;
  double distance_travelled_m_ = 0.0;
  std::deque<WindowKeyframe> window_;
  std::int64_t next_keyframe_id_ = 0;
  Eigen::Isometry3d T_world_last_keyframe_ = Eigen::Isometry3d::Identity();
  struct GyroSample {
    StampNs stamp_ns = 0;
    double yaw_rate_radps = 0.0;  // base frame
  };
  std::deque<GyroSample> gyro_;           // since shortly before the last scan
  std::deque<double> recent_speeds_mps_;  // the last speed_median_scans_ registrations' forward speeds
  bool imu_seen_ = false;
};

}  // namespace rslam::cfear
