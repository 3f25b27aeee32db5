#include "rslam/doppler/doppler_imu_odometry.hpp"

#include <rslam/geometry.hpp>
#include <rslam/keyframe_params.hpp>
#include <rslam/surface_points/surface_params.hpp>

#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace rslam::doppler {

namespace {

// Decorrelates the per-scan RANSAC seeds of consecutive scans.
constexpr std::uint64_t mixSeed(std::uint64_t x) { return splitmix64(x); }

// Roll/pitch part of R = Rz(yaw)·Ry(pitch)·Rx(roll): Rz(yaw)ᵀ·R.
Eigen::Quaterniond levellingOf(const Eigen::Matrix3d& R_world_base) {
  const double yaw = std::atan2(R_world_base(1, 0), R_world_base(0, 0));
  return Eigen::Quaterniond(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_world_base)
      .normalized();
}

}  // namespace

void DopplerImuOdometry::bindDetectionFilter(ParamBinding<DopplerImuOdometry>& b) {
  b.add(
       "doppler_sign", [](auto& o) -> auto& { return o.ego_options_.doppler_sign; }, "",
       "+1 when the cloud's doppler_mps is positive for points moving away (the SDK convention), "
       "-1 for a sensor with the opposite convention.")
      .range(-1, 1);
  b.add(
      "min_power_db", [](auto& o) -> auto& { return o.ego_options_.min_power_db; }, "dB",
      "Points with a weaker return are ignored by the ego-velocity estimator.");
  b.addAngle(
       "max_azimuth_deg", [](auto& o) -> auto& { return o.ego_options_.max_azimuth_rad; },
       "Points farther off boresight in azimuth are ignored.")
      .range(0.0, 180.0);
  b.addAngle(
       "max_elevation_deg", [](auto& o) -> auto& { return o.ego_options_.max_elevation_rad; },
       "Points farther off the horizontal plane are ignored.")
      .range(0.0, 90.0);
  b.addAngle(
       "boresight_azimuth_deg", [](auto& o) -> auto& { return o.ego_options_.boresight_azimuth_rad; },
       "Azimuth of the sensor's boresight in the cloud frame (90 for a y-forward frame such as the "
       "raw Sensrad Hugin).")
      .range(-180.0, 180.0);
  b.add(
       "min_range_m", [](auto& o) -> auto& { return o.ego_options_.min_range_m; }, "m",
       "Closer points are ignored (near-field clutter).")
      .range(0.0, 1e4);
  b.add(
       "max_range_m", [](auto& o) -> auto& { return o.ego_options_.max_range_m; }, "m", "Farther points are ignored.")
      .range(0.01, 1e5);
}

void DopplerImuOdometry::bindRansac(ParamBinding<DopplerImuOdometry>& b) {
  b.add(
       "ransac_inlier_threshold_mps", [](auto& o) -> auto& { return o.ego_options_.inlier_threshold_mps; }, "m/s",
       "A point is static (inlier) when its Doppler differs from the model by less than this.")
      .range(1e-3, 100.0);
  b.add(
       "ransac_outlier_probability", [](auto& o) -> auto& { return o.ego_options_.outlier_probability; }, "",
       "Prior outlier fraction; sets the minimum RANSAC iteration count.")
      .range(0.0, 0.99);
  b.add(
       "ransac_success_probability", [](auto& o) -> auto& { return o.ego_options_.success_probability; }, "",
       "Probability of drawing at least one outlier-free sample; sets the adaptive iteration count.")
      .range(0.5, 0.999999);
  b.add(
       "ransac_max_iterations", [](auto& o) -> auto& { return o.ego_options_.max_iterations; }, "",
       "Cap on RANSAC hypotheses per scan (bounds run time).")
      .range(1, 1e6);
  b.add(
       "ransac_min_inliers", [](auto& o) -> auto& { return o.ego_options_.min_inliers; }, "",
       "Fewer inliers than this mark the scan degraded (no consensus).")
      .range(3, 1e9);
  b.add(
       "ransac_min_inlier_fraction", [](auto& o) -> auto& { return o.ego_options_.min_inlier_fraction; }, "",
       "A consensus must also hold this fraction of the filtered points, else the scan is degraded.")
      .range(0.0, 1.0);
  b.add(
      "motion_prior", [](auto& o) -> auto& { return o.motion_prior_; }, "",
      "Prefer, when RANSAC's winner is outside the gate, the consensus around the last good velocity "
      "(if it holds enough inliers): a close object moving slowly relative to the radar (a person "
      "walking just ahead) can outvote the static world and imply an impossible velocity jump.");
  b.add(
       "motion_prior_gate_mps", [](auto& o) -> auto& { return o.motion_prior_gate_mps_; }, "m/s",
       "Gate of the motion prior around the last good velocity, plus motion_prior_max_accel_mps2 x time since it.")
      .range(1e-3, 100.0);
  b.add(
       "motion_prior_max_accel_mps2", [](auto& o) -> auto& { return o.motion_prior_max_accel_mps2_; }, "m/s^2",
       "Acceleration the platform may have between scans (widens the motion-prior gate with time).")
      .range(0.0, 1000.0);
  b.add(
       "nonholonomic_max_off_axis_mps", [](auto& o) -> auto& { return o.nonholonomic_max_off_axis_mps_; }, "m/s",
       "A wheeled platform moves along its base x axis: a Doppler velocity whose base-frame part across that axis "
       "(sideways and vertical, after the lever arm) exceeds this is not the static world — RANSAC hypotheses beyond "
       "it are not counted, and a consensus beyond it marks the scan degraded (counter "
       "nonholonomic_rejected_scans). 0: off (any platform, e.g. hand-carried).")
      .range(0.0, 100.0);
  b.add(
       "zero_velocity_threshold_mps", [](auto& o) -> auto& { return o.ego_options_.zero_velocity_threshold_mps; },
       "m/s", "Median |Doppler| below this means standing still: velocity zero, all points inliers.")
      .range(0.0, 100.0);
  b.add(
       "min_velocity_sigma_mps", [](auto& o) -> auto& { return o.ego_options_.min_sigma_mps; }, "m/s",
       "Floor of the Doppler residual standard deviation used for the velocity covariance.")
      .range(1e-6, 100.0);
}

void DopplerImuOdometry::bindOrientation(ParamBinding<DopplerImuOdometry>& b) {
  b.addChoice(
      "orientation_source", [](auto& o) -> auto& { return o.orientation_options_.source; },
      std::vector<std::pair<std::string, OrientationSource>>{
          {"auto", OrientationSource::Auto}, {"ahrs", OrientationSource::Ahrs}, {"gyro", OrientationSource::Gyro}},
      "auto: the IMU's AHRS orientation if its first sample has one, else gyro integration; "
      "ahrs or gyro force one.");
  b.add(
       "max_imu_gap_s", [](auto& o) -> auto& { return o.orientation_options_.max_gap_s; }, "s",
       "IMU samples further apart than this around a scan count as missing: the orientation is held.")
      .range(1e-4, 100.0);
  b.add(
       "levelling_samples", [](auto& o) -> auto& { return o.orientation_options_.levelling_samples; }, "",
       "Gyro mode: accelerometer samples averaged at the start for the initial roll and pitch.")
      .range(1, 1e9);
  b.add(
      "zero_initial_yaw", [](auto& o) -> auto& { return o.orientation_options_.zero_initial_yaw; }, "",
      "Rotate the world frame about z so that the trajectory starts with zero yaw (AHRS yaw is arbitrary).");
  b.add(
      "compensate_lever_arm", [](auto& o) -> auto& { return o.compensate_lever_arm_; }, "",
      "Subtract the rotation-induced radar velocity (gyro × lever arm of T_base_radar) from the "
      "ego-velocity.");
}

void DopplerImuOdometry::bindKeyframesAndOutput(ParamBinding<DopplerImuOdometry>& b) {
  bindKeyframeParams(
      b, [](auto& o) -> auto& { return o.keyframe_policy_; });
  b.addAngle(
       "rotation_sigma_deg_per_sqrt_s", [](auto& o) -> auto& { return o.rotation_sigma_rad_per_sqrt_s_; },
       "Orientation random walk used for the rotation part of the pose and keyframe covariances.", "deg/sqrt(s)")
      .range(0.0, 100.0);
  b.add(
       "degraded_velocity_sigma_mps", [](auto& o) -> auto& { return o.degraded_velocity_sigma_mps_; }, "m/s",
       "Velocity standard deviation assumed on a degraded scan (velocity held from the previous scan).")
      .range(1e-3, 1e3);
  b.add(
      "base_frame_id", [](auto& o) -> auto& { return o.base_frame_id_; }, "",
      "frame_id of the emitted inlier clouds (base frame).");
  b.add(
      "surface_points", [](auto& o) -> auto& { return o.surface_points_enabled_; }, "",
      "Attach CFEAR oriented surface points of the inlier cloud to each keyframe (normals towards the radar).");
  surface::bindSurfaceParams(
      b, [](auto& o) -> auto& { return o.surface_options_; });
  b.add(
      "surface_intensity_min", [](auto& o) -> auto& { return o.surface_options_.intensity_min; }, "dB",
      "Power that gets zero weight in the surface points.");
}

void DopplerImuOdometry::bindCalibration(ParamBinding<DopplerImuOdometry>& b) {
  b.add(
      "calibrate_mount_yaw", [](auto& o) -> auto& { return o.calibration_options_.mount_yaw; }, "",
      "Estimate the radar's mounting yaw online from the non-holonomic constraint (the base does not "
      "slip sideways: a wheeled or tracked vehicle, not a hand-held sensor); applied to the ego-velocity "
      "and the clouds. calibration.csv and the counters calibration_* have the estimates.");
  b.add(
      "calibrate_scale", [](auto& o) -> auto& { return o.calibration_options_.scale; }, "",
      "Estimate the Doppler velocity scale online by registering the surface points of keyframes "
      "calibration_pair_distance_m apart (metric displacement; needs surface_points).");
  b.addAngle(
       "calibration_mount_yaw_prior_sigma_deg",
       [](auto& o) -> auto& { return o.calibration_options_.mount_yaw_prior_sigma_rad; },
       "Prior sigma of the mounting yaw about the configured mount (T_base_radar); 0 = no prior (the estimate "
       "is the data's alone from the first usable scan; before it the mount stays as configured).")
      .range(0.0, 45.0);
  b.add(
       "calibration_scale_prior_sigma", [](auto& o) -> auto& { return o.calibration_options_.scale_prior_sigma; }, "",
       "Prior sigma of the Doppler scale about 1.")
      .range(1e-6, 1.0);
  b.add(
       "calibration_lateral_sigma_mps", [](auto& o) -> auto& { return o.calibration_options_.lateral_sigma_mps; },
       "m/s", "Sigma of one scan's lateral base velocity (noise and slip) in the mounting-yaw estimate.")
      .range(1e-4, 10.0);
  b.add(
       "calibration_min_speed_mps", [](auto& o) -> auto& { return o.calibration_options_.min_speed_mps; }, "m/s",
       "Scans slower than this do not enter the mounting-yaw estimate.")
      .range(0.0, 100.0);
  b.addAngle(
       "calibration_max_yaw_rate_deg_per_s", [](auto& o) -> auto& { return o.calibration_options_.max_yaw_rate_radps; },
       "Scans turning faster than this do not enter the mounting-yaw estimate (slip, lever-arm error); 0 = no limit.",
       "deg/s")
      .range(0.0, 1000.0);
  b.addAngle(
       "calibration_max_yaw_residual_deg", [](auto& o) -> auto& { return o.calibration_options_.max_yaw_residual_rad; },
       "0 = off. Otherwise, after 50 usable scans, a scan whose mounting yaw differs from the estimate by more "
       "than this is an outlier (a velocity caught by a mover, a slipping turn) and not used (counter "
       "calibration_rejected_yaw_scans).")
      .range(0.0, 45.0);
  b.add(
       "calibration_registration_sigma_m", [](auto& o) -> auto& { return o.calibration_options_.registration_sigma_m; },
       "m", "Sigma of one registration's horizontal translation in the scale estimate.")
      .range(1e-4, 10.0);
  b.add(
       "calibration_pair_distance_m", [](auto& o) -> auto& { return o.calibration_options_.pair_distance_m; }, "m",
       "Each keyframe is registered onto the newest keyframe at least this far back along the path.")
      .range(0.5, 1000.0);
  b.add(
       "calibration_max_pair_disagreement",
       [](auto& o) -> auto& { return o.calibration_options_.max_pair_disagreement; }, "",
       "A registered pair whose translation differs from the odometry's by more than this fraction of its "
       "length is a failed registration, not a scale error: not used (counter calibration_rejected_pairs).")
      .range(1e-4, 10.0);
  b.add(
       "calibration_min_along_motion_fraction",
       [](auto& o) -> auto& { return o.calibration_options_.min_along_motion_fraction; }, "",
       "0 = off. Otherwise a scale pair is used only when its registration's translation information along the "
       "pair's displacement is at least this fraction of the largest translation eigenvalue (counter "
       "calibration_pairs_weak_along_motion): along a tunnel's axis a registration can slide while every "
       "translation passes the degeneracy criterion, and its length is then the axis' bias, not the scale's.")
      .range(0.0, 1.0);
  b.addChoice(
      "calibration_pair_gate", [](auto& o) -> auto& { return o.calibration_options_.pair_gate; },
      std::vector<std::pair<std::string, PairGate>>{{"estimate", PairGate::estimate}, {"prior", PairGate::prior}},
      "What calibration_max_pair_disagreement measures a scale pair against: the odometry with the current scale "
      "estimate (a wrong early pair can then move the gate off the right pairs for good), or with the prior's "
      "scale 1 (no order of pairs can move the gate; the scale can then be estimated only within that fraction "
      "of 1).");
  b.add(
       "calibration_freeze_after_m", [](auto& o) -> auto& { return o.calibration_options_.freeze_after_m; }, "m",
       "0 = never. Otherwise the estimates stop changing after this distance travelled.")
      .range(0.0, 1e7);
  b.addComponent(
      "calibration_registration", [](auto& o) -> auto& { return o.calibration_registration_spec_; }, Role::Registration,
      "Registers the scale pairs (calibrate_scale), e.g. {plugin: registration.cfear, params: {dof: 3, cost: p2d}}; "
      "pairs whose registration did not converge or left a translation unobservable are not used.");
}

// Every parameter but the two extrinsics (parsed lists) is bound once to the member it sets: the
// default is the member's initial value (the option structs' defaults), and configure() reads
// them all through the same binding (rslam/param_binding.hpp).
const ParamBinding<DopplerImuOdometry>& DopplerImuOdometry::binding() {
  static const ParamBinding<DopplerImuOdometry> bound = [] {
    ParamBinding<DopplerImuOdometry> b;
    // The schema lists the parameters in this order (docs/config-reference.md).
    bindDetectionFilter(b);
    bindRansac(b);
    bindOrientation(b);
    bindKeyframesAndOutput(b);
    bindCalibration(b);
    return b;
  }();
  return bound;
}

ParamSchema DopplerImuOdometry::schema() {
  ParamSchema s;
  const std::vector<double> identity{0, 0, 0, 0, 0, 0, 1};
  s.add("T_base_radar", identity, "m, quaternion",
        "Radar pose in the base frame [x, y, z, qx, qy, qz, qw]; rotates the ego-velocity (and the "
        "inlier cloud) into the base frame. Identity when the clouds are already in the base frame.");
  s.add("T_base_imu", identity, "m, quaternion",
        "IMU pose in the base frame [x, y, z, qx, qy, qz, qw] (Mine-and-Forest: rotated 90 deg "
        "clockwise about z); converts the IMU orientation and rates to the base frame.");
  binding().declare(s, DopplerImuOdometry{});
  return s;
}

void DopplerImuOdometry::configure(const Params& p, Context& context) {
  context_ = &context;
  T_base_radar_ = poseFromList(p.get<std::vector<double>>("T_base_radar"), "T_base_radar");
  T_base_imu_ = poseFromList(p.get<std::vector<double>>("T_base_imu"), "T_base_imu");
  ego_options_ = EgoVelocityOptions{};
  orientation_options_ = OrientationTrackerOptions{};
  surface_options_ = surface::SurfacePointOptions{};
  binding().readInto(p, *this);
  estimator_ = EgoVelocityEstimator(ego_options_);  // validates: e.g. doppler_sign 0, min >= max range
  orientation_options_.q_base_imu = Eigen::Quaterniond(T_base_imu_.linear());
  max_imu_gap_ns_ = secondsToNs(orientation_options_.max_gap_s);
  surface::validate(surface_options_);

  // A configure() call starts a fresh run.
  orientation_ = OrientationTracker(orientation_options_);
  pending_.clear();
  scan_index_ = 0;
  have_pose_ = false;
  last_stamp_ns_ = 0;
  q_world_base_ = Eigen::Quaterniond::Identity();
  position_world_m_.setZero();
  velocity_base_mps_.setZero();
  velocity_world_mps_.setZero();
  have_good_velocity_ = false;
  good_velocity_stamp_ns_ = 0;
  good_velocity_radar_mps_.setZero();
  position_covariance_world_.setZero();
  rotation_variance_rad2_ = 0.0;
  distance_travelled_m_ = 0.0;
  have_keyframe_ = false;
  next_keyframe_id_ = 0;
  T_world_keyframe_.setIdentity();
  covariance_since_keyframe_.setZero();

  calibration_ = OnlineCalibration(calibration_options_);
  calibration_registration_.reset();
  if (calibration_options_.scale) {
    if (!surface_points_enabled_)
      throw std::invalid_argument("calibrate_scale registers keyframe surface points: it needs surface_points: true");
    calibration_registration_ =
        context.create<Registration>(calibration_registration_spec_.plugin, calibration_registration_spec_.params_yaml);
  }
  unscaled_position_world_m_.setZero();
  lever_position_world_m_.setZero();
  unscaled_velocity_world_mps_.setZero();
  lever_velocity_world_mps_.setZero();
  unscaled_velocity_base_mps_.setZero();
  lever_velocity_base_mps_.setZero();
  pair_keyframes_.clear();
  calibration_csv_ = std::ofstream();
  if (calibrating() && !context.runDirectory().empty()) {
    const std::string path = context.runDirectory() + "/calibration.csv";
    calibration_csv_.open(path);
    if (!calibration_csv_) throw std::runtime_error("cannot write " + path);
    calibration_csv_ << "stamp_s,distance_m,scale,scale_sigma,mount_yaw_deg,mount_yaw_sigma_deg,yaw_observations,"
                        "scale_pairs,rejected_scale_pairs\n";
    calibration_csv_.flush();
  }
  calibration_pairs_csv_ = std::ofstream();
  if (calibration_options_.scale && !context.runDirectory().empty()) {
    const std::string path = context.runDirectory() + "/calibration_pairs.csv";
    calibration_pairs_csv_.open(path);
    if (!calibration_pairs_csv_) throw std::runtime_error("cannot write " + path);
    calibration_pairs_csv_ << "stamp_s,distance_m,anchor_distance_m,doppler_length_m,registered_length_m,pair_scale,"
                              "scale_before,converged,unobservable_translation,along_motion_fraction,"
                              "correspondences,outcome,anchor_stamp_s,odometry_yaw_deg,registered_yaw_deg,"
                              "unobservable_rotation\n";
    calibration_pairs_csv_.flush();
  }
}

std::vector<PortSpec> DopplerImuOdometry::inputs() const {
  return {
      {"radar", DataKind::RadarCloud, "4D radar scans (sensor frame, see T_base_radar) with Doppler", false},
      {"imu", DataKind::Imu,
       "IMU samples (IMU frame, see T_base_imu), with or without AHRS orientation; without it the "
       "orientation stays at identity",
       true},
  };
}

std::vector<PortSpec> DopplerImuOdometry::outputs() const {
  return {
      {"pose", DataKind::Pose, "one pose per scan (world ← base) with body velocity and a degraded flag", false},
      {"keyframe", DataKind::Keyframe,
       "keyframes every keyframe_distance_m / keyframe_rotation_deg with the inlier cloud (base frame)", false},
      {"inliers", DataKind::RadarCloud, "RANSAC inliers (the static world) of each non-degraded scan, base frame",
       false},
  };
}

void DopplerImuOdometry::process(std::size_t input_port, const Message& msg, Emitter& out) {
  if (input_port == kImuIn) {
    if (const auto* sample = msg.get<ImuSample>()) orientation_.add(*sample);
    processReadyScans(msg.stamp_ns, false, out);
  } else if (input_port == kRadarIn) {
    auto cloud = msg.share<RadarCloud>();
    processReadyScans(msg.stamp_ns, false, out);
    if (!cloud) return;
    pending_.push_back({msg.stamp_ns, std::move(cloud)});
    processReadyScans(msg.stamp_ns, false, out);
  }
}

void DopplerImuOdometry::finish(Emitter& out) {
  processReadyScans(0, true, out);
  if (!calibrating()) return;
  // The final estimates, once each (counters of this node in metrics.json).
  Context& ctx = *context_;
  ctx.count("calibration_scale", calibration_.scale());
  ctx.count("calibration_scale_sigma", calibration_.scaleSigma());
  ctx.count("calibration_mount_yaw_deg", radToDeg(calibration_.mountYawRad()));
  ctx.count("calibration_mount_yaw_sigma_deg", radToDeg(calibration_.mountYawSigmaRad()));
  ctx.count("calibration_yaw_observations", static_cast<double>(calibration_.yawObservations()));
  ctx.count("calibration_scale_pairs", static_cast<double>(calibration_.scalePairs()));
  ctx.count("calibration_rejected_pairs", static_cast<double>(calibration_.rejectedScalePairs()));
  ctx.count("calibration_rejected_yaw_scans", static_cast<double>(calibration_.rejectedYawScans()));
}

Eigen::Isometry3d DopplerImuOdometry::calibratedMount() const {
  if (!calibration_options_.mount_yaw) return T_base_radar_;
  Eigen::Isometry3d T = T_base_radar_;
  T.linear() = T_base_radar_.linear() * Eigen::AngleAxisd(calibration_.mountYawRad(), Eigen::Vector3d::UnitZ());
  return T;
}

// A scale pair: this keyframe registered onto the newest earlier keyframe at least
// calibration_pair_distance_m back; the Doppler's displacement between them, in the older one's
// frame, split into the part 1/k scales and the lever arm's.
void DopplerImuOdometry::addScalePair(const Keyframe& kf) {
  PairKeyframe now;
  now.T_world_base = kf.T_world_base;
  now.unscaled_position_world_m = unscaled_position_world_m_;
  now.lever_position_world_m = lever_position_world_m_;
  now.distance_travelled_m = kf.distance_travelled_m;
  now.stamp_ns = kf.stamp_ns;
  now.input = AlignmentInput{kf.surface_points, kf.cloud};
  const PairKeyframe* anchor = nullptr;
  for (auto it = pair_keyframes_.rbegin(); it != pair_keyframes_.rend(); ++it)
    if (now.distance_travelled_m - it->distance_travelled_m >= calibration_options_.pair_distance_m) {
      anchor = &*it;
      break;
    }
  if (anchor && !calibration_.frozen(now.distance_travelled_m)) {
    Context& ctx = *context_;
    const Eigen::Isometry3d guess = anchor->T_world_base.inverse() * now.T_world_base;
    const RegistrationResult reg = calibration_registration_->align(now.input, anchor->input, guess);
    ctx.count("calibration_registrations");
    bool usable = reg.converged && reg.T_target_source.matrix().allFinite() &&
                  (!reg.conditioning.analysed || reg.conditioning.unobservable_translation == 0);
    // The information along the pair's own displacement, as a fraction of the largest: the
    // eigen-decomposition's fractions weighted by how much of the direction each eigenvector holds.
    double along = std::numeric_limits<double>::quiet_NaN();
    if (reg.conditioning.analysed) {
      const Eigen::Vector3d t = reg.T_target_source.translation();
      const Eigen::Vector3d d = t.norm() > 1e-6 ? Eigen::Vector3d(t.normalized()) : Eigen::Vector3d::UnitX();
      const Conditioning& c = reg.conditioning;
      along = 0.0;
      for (int i = 0; i < 3; ++i)
        if (std::isfinite(c.translation_eigenvalues(i)))
          along += c.translation_eigenvalues(i) * std::pow(c.translation_eigenvectors.col(i).dot(d), 2);
    }
    if (usable && calibration_options_.min_along_motion_fraction > 0.0 && reg.conditioning.analysed) {
      if (along < calibration_options_.min_along_motion_fraction) {
        usable = false;
        ctx.count("calibration_pairs_weak_along_motion");
      }
    }
    const Eigen::Matrix3d R_anchor_world = anchor->T_world_base.linear().transpose();
    const Eigen::Vector3d a = R_anchor_world * (now.unscaled_position_world_m - anchor->unscaled_position_world_m),
                          b = R_anchor_world * (now.lever_position_world_m - anchor->lever_position_world_m),
                          t = reg.T_target_source.translation();
    const double scale_before = calibration_.scale();
    const char* outcome = !reg.converged || !reg.T_target_source.matrix().allFinite() ? "not_converged"
                          : !usable && reg.conditioning.analysed && reg.conditioning.unobservable_translation > 0
                              ? "unobservable"
                          : !usable ? "weak_along_motion"
                                    : "used";
    if (usable) {
      const std::size_t refused = calibration_.rejectedScalePairs();
      if (!calibration_.addPair(a, b, t, now.distance_travelled_m))
        outcome = calibration_.rejectedScalePairs() > refused ? "disagreement" : "degenerate";  // e.g. no motion
    } else {
      ctx.count("calibration_unusable_registrations");
    }
    if (calibration_pairs_csv_.is_open()) {
      // The scale this pair alone implies: k = |a|² / a·(t + b) in the horizontal plane.
      const double moment = a.head<2>().dot((t + b).head<2>());
      calibration_pairs_csv_
          << std::setprecision(10) << nsToSeconds(kf.stamp_ns) << "," << now.distance_travelled_m << ","
          << anchor->distance_travelled_m << "," << a.head<2>().norm() << "," << t.head<2>().norm() << ","
          << (std::abs(moment) > 1e-9 ? a.head<2>().squaredNorm() / moment : std::numeric_limits<double>::quiet_NaN())
          << "," << scale_before << "," << (reg.converged ? 1 : 0) << "," << reg.conditioning.unobservable_translation
          << "," << along << "," << reg.correspondences << "," << outcome << "," << nsToSeconds(anchor->stamp_ns) << ","
          << radToDeg(std::atan2(guess.linear()(1, 0), guess.linear()(0, 0))) << ","
          << radToDeg(std::atan2(reg.T_target_source.linear()(1, 0), reg.T_target_source.linear()(0, 0))) << ","
          << reg.conditioning.unobservable_rotation << "\n";
      calibration_pairs_csv_.flush();  // a run that fails later keeps what it had
    }
  }
  pair_keyframes_.push_back(std::move(now));
  // Keep the keyframes a later pair can still use: the newest one at least pair_distance_m back
  // from the newest and everything after it.
  while (pair_keyframes_.size() > 1 &&
         pair_keyframes_.back().distance_travelled_m - pair_keyframes_[1].distance_travelled_m >=
             calibration_options_.pair_distance_m)
    pair_keyframes_.pop_front();
}

void DopplerImuOdometry::writeCalibrationRow(const Keyframe& kf) {
  calibration_csv_ << std::setprecision(10) << nsToSeconds(kf.stamp_ns) << "," << kf.distance_travelled_m << ","
                   << calibration_.scale() << "," << calibration_.scaleSigma() << ","
                   << radToDeg(calibration_.mountYawRad()) << "," << radToDeg(calibration_.mountYawSigmaRad()) << ","
                   << calibration_.yawObservations() << "," << calibration_.scalePairs() << ","
                   << calibration_.rejectedScalePairs() << "\n";
  calibration_csv_.flush();  // a run that fails later keeps what it had
}

void DopplerImuOdometry::processReadyScans(StampNs now_ns, bool flush, Emitter& out) {
  while (!pending_.empty()) {
    const PendingScan& scan = pending_.front();
    // Inputs arrive in stamp order, so once anything later than stamp + gap has arrived no IMU
    // sample that could bracket the scan is still to come.
    const bool imu_passed = !orientation_.empty() && orientation_.latestStamp() >= scan.stamp_ns;
    const bool window_closed = now_ns > scan.stamp_ns + max_imu_gap_ns_;
    if (!(flush || imu_passed || window_closed)) break;
    processScan(scan, out);
    pending_.pop_front();
  }
  if (!flush) orientation_.pruneBefore(pending_.empty() ? now_ns : std::min(now_ns, pending_.front().stamp_ns));
}

bool DopplerImuOdometry::updateOrientation(StampNs t_ns, Eigen::Vector3d& gyro_base_radps) {
  Context& ctx = *context_;
  const OrientationQuery q = orientation_.query(t_ns);
  bool rate_known = false;
  if (q.status == OrientationStatus::Ok && q.q_world_base.coeffs().allFinite()) {
    q_world_base_ = q.q_world_base;
    gyro_base_radps = q.gyro_base_radps;
    rate_known = true;
  } else if (q.status == OrientationStatus::Gap) {
    ctx.count("imu_gap_scans");
    // A gap is worth a word: a turn during it is missing from the pose. Once per gap, bounded.
    constexpr int kMaxGapWarnings = 10;
    if (!in_imu_gap_ && imu_gap_warnings_ < kMaxGapWarnings) {
      ++imu_gap_warnings_;
      ctx.log(LogLevel::Warn, "IMU gap at the scan of t=" + std::to_string(nsToSeconds(t_ns)) +
                                  " s: no IMU sample within max_imu_gap_s (" +
                                  std::to_string(nsToSeconds(max_imu_gap_ns_)) +
                                  " s); the orientation is held from the previous scan until the IMU returns (a turn "
                                  "during the gap is missing; counter imu_gap_scans" +
                                  (imu_gap_warnings_ == kMaxGapWarnings ? ", further gaps only counted)" : ")"));
    }
    in_imu_gap_ = true;
  } else {
    ctx.count("scans_without_imu");
    if (!warned_without_imu_) {
      warned_without_imu_ = true;
      ctx.log(LogLevel::Warn, "scan at t=" + std::to_string(nsToSeconds(t_ns)) +
                                  " s has no IMU orientation (no IMU sample yet, or none usable): the orientation is "
                                  "held (counter scans_without_imu has the total)");
    }
  }
  if (q.status == OrientationStatus::Ok) in_imu_gap_ = false;
  return rate_known;
}

EgoVelocityResult DopplerImuOdometry::egoVelocityOf(const PendingScan& scan, bool rate_known,
                                                    const Eigen::Vector3d& gyro_base_radps) {
  Context& ctx = *context_;
  const StampNs t_ns = scan.stamp_ns;
  const std::uint64_t seed = mixSeed(ctx.seed() + scan_index_);
  ++scan_index_;
  // Motion prior: the last good velocity in the radar frame (what RANSAC estimates), the gate
  // widened by the acceleration the platform may have had since.
  VelocityPrior prior;
  const bool use_prior = motion_prior_ && have_good_velocity_ && t_ns >= good_velocity_stamp_ns_;
  if (use_prior) {
    prior.velocity_mps = good_velocity_radar_mps_;
    prior.gate_mps =
        motion_prior_gate_mps_ + motion_prior_max_accel_mps2_ * nsToSeconds(t_ns - good_velocity_stamp_ns_);
  }
  // Non-holonomic constraint in the radar frame: forward is the base x axis seen through the
  // (calibrated) mount, and the lever arm adds ω × t_base_radar to what the radar sees.
  VelocityConstraint constraint;
  const bool use_constraint = nonholonomic_max_off_axis_mps_ > 0.0;
  if (use_constraint) {
    const Eigen::Isometry3d T = calibratedMount();
    const Eigen::Matrix3d R_radar_base = T.linear().transpose();
    constraint.axis = R_radar_base * Eigen::Vector3d::UnitX();
    constraint.offset_mps = compensate_lever_arm_ && rate_known
                                ? Eigen::Vector3d(R_radar_base * gyro_base_radps.cross(T.translation()))
                                : Eigen::Vector3d::Zero();
    constraint.max_off_axis_mps = nonholonomic_max_off_axis_mps_;
  }
  EgoVelocityResult ego;
  try {
    ego = estimator_.estimate(*scan.cloud, seed, use_prior ? &prior : nullptr, use_constraint ? &constraint : nullptr);
    if (ego.constraint_violated) ctx.count("nonholonomic_rejected_scans");
  } catch (const std::invalid_argument& e) {
    ctx.count("invalid_scans");
    ctx.log(LogLevel::Warn, std::string("scan skipped: ") + e.what());
    ego = EgoVelocityResult{};
  }
  return ego;
}

DopplerImuOdometry::BaseVelocity DopplerImuOdometry::baseVelocityOf(const EgoVelocityResult& ego, StampNs t_ns,
                                                                    bool rate_known,
                                                                    const Eigen::Vector3d& gyro_base_radps) {
  Context& ctx = *context_;
  const Eigen::Matrix3d R_base_radar = T_base_radar_.linear();
  BaseVelocity v;
  v.degraded = !ego.ok();
  v.velocity_mps = velocity_base_mps_;
  v.covariance = Eigen::Matrix3d::Identity() * (degraded_velocity_sigma_mps_ * degraded_velocity_sigma_mps_);
  v.unscaled_mps = unscaled_velocity_base_mps_;
  v.lever_mps = lever_velocity_base_mps_;
  if (!v.degraded) {
    // v_radar = v_base + ω × t_base_radar (all in base), so the base velocity subtracts the
    // rotation-induced part seen by an off-centre radar.
    v.lever_mps = compensate_lever_arm_ && rate_known ? gyro_base_radps.cross(T_base_radar_.translation())
                                                      : Eigen::Vector3d::Zero();
    Eigen::Vector3d radar_mps = ego.velocity_mps;
    double scale = 1.0;
    if (calibrating()) {
      calibration_.addScan(ego.velocity_mps, R_base_radar, v.lever_mps, gyro_base_radps.z(), distance_travelled_m_);
      // Rz(δ̂)·v_est without 1/k̂ (the unscaled velocity the scale pairs rescale), then 1/k̂.
      scale = calibration_.scale();
      radar_mps = calibration_.correct(ego.velocity_mps) * scale;
    }
    v.unscaled_mps = R_base_radar * radar_mps;
    v.velocity_mps = v.unscaled_mps / scale - v.lever_mps;
    const double s2 = 1.0 / (scale * scale);
    v.covariance = s2 * R_base_radar * ego.covariance * R_base_radar.transpose();
    if (ego.status == EgoVelocityStatus::ZeroVelocity) ctx.count("zero_velocity_scans");
    if (ego.prior_overrode_consensus) ctx.count("motion_prior_overrides");
    if (ego.velocity_mps.allFinite()) {
      have_good_velocity_ = true;
      good_velocity_stamp_ns_ = t_ns;
      good_velocity_radar_mps_ = ego.velocity_mps;
    }
  }
  if (!v.velocity_mps.allFinite() || !v.covariance.allFinite()) {
    v.degraded = true;
    v.velocity_mps = velocity_base_mps_.allFinite() ? velocity_base_mps_ : Eigen::Vector3d::Zero();
    v.unscaled_mps = v.velocity_mps * calibration_.scale();
    v.lever_mps.setZero();
    v.covariance = Eigen::Matrix3d::Identity() * (degraded_velocity_sigma_mps_ * degraded_velocity_sigma_mps_);
  }
  if (v.degraded) ctx.count("degraded_scans");
  return v;
}

void DopplerImuOdometry::integrate(StampNs t_ns, const Eigen::Matrix3d& R_world_base, const BaseVelocity& v,
                                   const Eigen::Vector3d& velocity_world_mps) {
  if (have_pose_) {
    // Out-of-order or duplicate stamps integrate nothing rather than moving backwards.
    const double dt_s = std::max(0.0, nsToSeconds(t_ns - last_stamp_ns_));
    const Eigen::Vector3d step_m = 0.5 * (velocity_world_mps_ + velocity_world_mps) * dt_s;
    const Eigen::Vector3d unscaled_world_mps = R_world_base * v.unscaled_mps,
                          lever_world_mps = R_world_base * v.lever_mps;
    unscaled_position_world_m_ += 0.5 * (unscaled_velocity_world_mps_ + unscaled_world_mps) * dt_s;
    lever_position_world_m_ += 0.5 * (lever_velocity_world_mps_ + lever_world_mps) * dt_s;
    position_world_m_ += step_m;
    distance_travelled_m_ += step_m.norm();
    const Eigen::Matrix3d cov_world = R_world_base * v.covariance * R_world_base.transpose();
    position_covariance_world_ += dt_s * dt_s * cov_world;
    const double rotation_var = rotation_sigma_rad_per_sqrt_s_ * rotation_sigma_rad_per_sqrt_s_ * dt_s;
    rotation_variance_rad2_ += rotation_var;
    const Eigen::Matrix3d R_kf_world = T_world_keyframe_.linear().transpose();
    covariance_since_keyframe_.topLeftCorner<3, 3>() += dt_s * dt_s * R_kf_world * cov_world * R_kf_world.transpose();
    covariance_since_keyframe_.bottomRightCorner<3, 3>() += rotation_var * Eigen::Matrix3d::Identity();
  }
  have_pose_ = true;
  last_stamp_ns_ = t_ns;
  velocity_base_mps_ = v.velocity_mps;
  velocity_world_mps_ = velocity_world_mps;
  unscaled_velocity_base_mps_ = v.unscaled_mps;
  lever_velocity_base_mps_ = v.lever_mps;
  unscaled_velocity_world_mps_ = R_world_base * v.unscaled_mps;
  lever_velocity_world_mps_ = R_world_base * v.lever_mps;
}

void DopplerImuOdometry::addKeyframe(StampNs t_ns, const Eigen::Isometry3d& T_world_base,
                                     const Eigen::Matrix3d& R_world_base, const std::shared_ptr<RadarCloud>& inliers,
                                     Emitter& out) {
  Keyframe kf;
  kf.id = next_keyframe_id_++;
  kf.stamp_ns = t_ns;
  kf.T_world_base = T_world_base;
  if (have_keyframe_) {
    kf.T_prev_this = T_world_keyframe_.inverse() * T_world_base;
    // A small floor keeps the covariance invertible when the segment is very short.
    kf.covariance_prev_this = covariance_since_keyframe_ + 1e-12 * Eigen::Matrix<double, 6, 6>::Identity();
  }
  kf.distance_travelled_m = distance_travelled_m_;
  // The scale of the motion since the previous keyframe: addScalePair below may change it for the next.
  kf.velocity_scale = calibration_options_.scale ? calibration_.scale() : 1.0;
  kf.levelling = levellingOf(R_world_base);
  kf.cloud = inliers;
  if (surface_points_enabled_)
    kf.surface_points = surface::computeSurfacePoints3d(*inliers, T_base_radar_.translation(), surface_options_);
  if (calibration_options_.scale) addScalePair(kf);
  if (calibration_csv_.is_open()) writeCalibrationRow(kf);
  out.emit(kKeyframeOut, makeMessage(t_ns, std::move(kf)));
  context_->count("keyframes");
  have_keyframe_ = true;
  T_world_keyframe_ = T_world_base;
  covariance_since_keyframe_.setZero();
}

void DopplerImuOdometry::processScan(const PendingScan& scan, Emitter& out) {
  const StampNs t_ns = scan.stamp_ns;
  context_->count("scans");

  // Orientation at the scan: interpolated from the IMU, or held from the previous scan.
  Eigen::Vector3d gyro_base_radps = Eigen::Vector3d::Zero();
  const bool rate_known = updateOrientation(t_ns, gyro_base_radps);

  const EgoVelocityResult ego = egoVelocityOf(scan, rate_known, gyro_base_radps);
  const BaseVelocity v = baseVelocityOf(ego, t_ns, rate_known, gyro_base_radps);

  const Eigen::Matrix3d R_world_base = q_world_base_.toRotationMatrix();
  const Eigen::Vector3d velocity_world_mps = R_world_base * v.velocity_mps;
  integrate(t_ns, R_world_base, v, velocity_world_mps);

  PoseEstimate pose;
  pose.stamp_ns = t_ns;
  pose.T_world_base.linear() = R_world_base;
  pose.T_world_base.translation() = position_world_m_;
  pose.covariance.setZero();
  pose.covariance.topLeftCorner<3, 3>() = R_world_base.transpose() * position_covariance_world_ * R_world_base;
  pose.covariance.bottomRightCorner<3, 3>() = rotation_variance_rad2_ * Eigen::Matrix3d::Identity();
  pose.velocity_base_mps = v.velocity_mps;
  pose.degraded = v.degraded;
  out.emit(kPoseOut, makeMessage(t_ns, pose));

  if (v.degraded) return;  // no trustworthy inlier set: no inlier cloud, no keyframe from this scan
  auto inliers = inlierCloudInBase(*scan.cloud, ego);
  out.emit(kInliersOut, makeMessage<RadarCloud>(t_ns, std::shared_ptr<const RadarCloud>(inliers)));
  // A keyframe due on a degraded scan is taken on the next good one.
  if (!have_keyframe_ || keyframe_policy_.isNewKeyframe(T_world_keyframe_, pose.T_world_base))
    addKeyframe(t_ns, pose.T_world_base, R_world_base, inliers, out);
}

std::shared_ptr<RadarCloud> DopplerImuOdometry::inlierCloudInBase(const RadarCloud& cloud,
                                                                  const EgoVelocityResult& ego) const {
  auto out = std::make_shared<RadarCloud>();
  out->stamp_ns = cloud.stamp_ns;
  out->frame_id = base_frame_id_;
  out->reserve(ego.inliers.size());
  const Eigen::Isometry3f T = calibratedMount().cast<float>();
  // Emitted clouds follow the SDK Doppler convention whatever the sensor's was.
  const float sign = static_cast<float>(ego_options_.doppler_sign);
  for (auto i : ego.inliers) out->push_back(T * cloud.xyz_m[i], sign * cloud.doppler_mps[i], cloud.power_db[i]);
  for (const auto& [name, values] : cloud.extra) {
    if (values.size() != cloud.size()) continue;  // inconsistent field: dropped, not guessed
    auto& dst = out->extra[name];
    dst.reserve(ego.inliers.size());
    for (auto i : ego.inliers) dst.push_back(values[i]);
  }
  return out;
}

}  // namespace rslam::doppler
