#include "rslam/cfear/cfear_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rslam/geometry.hpp"
#include "rslam/keyframe_params.hpp"
#include "rslam/message.hpp"
#include "rslam/surface_points/surface_params.hpp"

namespace rslam::cfear {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

}  // namespace

Eigen::Isometry3d integrateTwist(const PlanarTwist& twist, double dt_s) {
  const double theta = twist.yaw_rate_radps * dt_s;
  const double ux = twist.vx_mps * dt_s, uy = twist.vy_mps * dt_s;
  double x = ux, y = uy;
  if (std::abs(theta) > 1e-6) {
    const double s = std::sin(theta), c = std::cos(theta);
    x = (s * ux - (1.0 - c) * uy) / theta;
    y = ((1.0 - c) * ux + s * uy) / theta;
  } else if (theta != 0.0) {
    // 1 - cos θ as 2 sin²(θ/2): the difference is 0 in double for tiny θ (see twistBetween).
    const double s = std::sin(theta), sh = std::sin(0.5 * theta);
    const double omc = 2.0 * sh * sh;
    x = (s * ux - omc * uy) / theta;
    y = (omc * ux + s * uy) / theta;
  }
  return Pose2{x, y, theta}.toIsometry3();
}

PlanarTwist twistBetween(const Eigen::Isometry3d& T_a_b, double dt_s) {
  if (!(dt_s > 0.0)) return {};
  const Pose2 d = Pose2::fromIsometry3(T_a_b);
  double ux = d.x_m, uy = d.y_m;
  const double theta = d.yaw_rad;
  if (std::abs(theta) > 1e-6) {
    // Inverse of the SE(2) left Jacobian V = (1/θ)[[s, -(1-c)], [1-c, s]].
    const double s = std::sin(theta), c = std::cos(theta);
    const double k = theta / (2.0 * (1.0 - c));
    ux = k * (s * d.x_m + (1.0 - c) * d.y_m);
    uy = k * (-(1.0 - c) * d.x_m + s * d.y_m);
  } else if (theta != 0.0) {
    // The same inverse as [[a, θ/2], [-θ/2, a]], a = (θ/2)/tan(θ/2): for tiny θ the form above
    // divides by 1 - cos θ, which is 0 in double below θ ≈ 1.5e-8 (infinite, then NaN, velocity:
    // a simulated mine run lost its odometry that way) and inexact well above it.
    const double half = 0.5 * theta;
    const double a = half / std::tan(half);
    ux = a * d.x_m + half * d.y_m;
    uy = -half * d.x_m + a * d.y_m;
  }
  return {ux / dt_s, uy / dt_s, theta / dt_s};
}

void compensateMotion(RadarCloud& cloud, const std::vector<float>& time_offset_s, const PlanarTwist& twist) {
  if (time_offset_s.size() != cloud.size())
    throw std::invalid_argument("compensateMotion: " + std::to_string(time_offset_s.size()) + " time offsets for " +
                                std::to_string(cloud.size()) + " points");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Isometry3d T = integrateTwist(twist, time_offset_s[i]);
    cloud.xyz_m[i] = (T * cloud.xyz_m[i].cast<double>()).cast<float>();
  }
}

// Every parameter but the extrinsic (a parsed list) and the registration's (shared with
// registration.cfear, rslam/registration/cfear_registration.hpp) is bound once to the member it
// sets; the default is the member's initial value.
const ParamBinding<CfearOdometry>& CfearOdometry::binding() {
  static const ParamBinding<CfearOdometry> bound = [] {
    ParamBinding<CfearOdometry> b;
    // k-strongest
    b.add(
         "k", [](auto& o) -> auto& { return o.kstrongest_.k; }, "", "Strongest bins kept per azimuth (CFEAR-3: 40).")
        .range(1, 100000);
    b.add(
        "z_min", [](auto& o) -> auto& { return o.kstrongest_.z_min; }, "",
        "Least bin power kept, in the image's unit.");
    b.add(
         "min_distance_m", [](auto& o) -> auto& { return o.kstrongest_.min_distance_m; }, "m",
         "Bins closer than this are dropped.")
        .min(0.0);
    b.add(
         "max_distance_m", [](auto& o) -> auto& { return o.kstrongest_.max_distance_m; }, "m",
         "Bins farther than this are dropped (0: no limit).")
        .min(0.0);
    surface::bindSurfaceParams(
        b, [](auto& o) -> auto& { return o.surface_; });
    // odometry
    b.add(
         "speed_median_scans", [](auto& o) -> auto& { return o.speed_median_scans_; }, "",
         "The forward speed of the constant-velocity prediction is the median over this many last scans' (1: the "
         "last scan's, CFEAR).")
        .range(1, 1000);
    b.add(
         "window_keyframes", [](auto& o) -> auto& { return o.window_keyframes_; }, "",
         "Keyframes the scan registers against (CFEAR-1: 1, -2: 3, -3: 4).")
        .range(1, 1000);
    bindKeyframeParams(
        b, [](auto& o) -> auto& { return o.keyframe_policy_; });
    b.add(
        "motion_compensation", [](auto& o) -> auto& { return o.motion_compensation_; }, "",
        "Move every azimuth to the scan stamp with the velocity estimate (a scan takes ~0.25 s).");
    b.add(
         "compensation_passes", [](auto& o) -> auto& { return o.compensation_passes_; }, "",
         "Registrations per scan: 1 = CFEAR (compensate with the previous velocity); 2 = re-compensate with the "
         "velocity the first registration implies and register again (stable through turns).")
        .range(1, 5);
    b.add(
         "scan_period_s", [](auto& o) -> auto& { return o.scan_period_s_; }, "s",
         "Revolution time, used for the azimuth capture times when rows carry no stamps and for the first "
         "prediction.")
        .min(1e-4);
    b.add(
        "base_frame_id", [](auto& o) -> auto& { return o.base_frame_id_; }, "",
        "frame_id of the emitted clouds (base frame).");
    b.add(
         "registration_sigma_m", [](auto& o) -> auto& { return o.registration_sigma_m_; }, "m",
         "Pose covariance = sigma^2 x inverse registration information (unit-noise J^T J of the residuals).")
        .min(1e-9);
    b.add(
         "motion_prior_position_sigma_m", [](auto& o) -> auto& { return o.prior_position_sigma_m_; }, "m",
         "Standard deviation of the constant-velocity prediction's position per scan, used as a prior inside the "
         "registration (weighed against data residuals of noise registration_sigma_m); 0: no prior (CFEAR).")
        .min(0.0);
    b.addAngle(
         "motion_prior_yaw_sigma_deg", [](auto& o) -> auto& { return o.prior_yaw_sigma_rad_; },
         "... and of its yaw per scan; 0: no prior on yaw. Both 0: the registration alone decides (CFEAR).")
        .range(0.0, 180.0);
    b.add(
         "degraded_position_sigma_m", [](auto& o) -> auto& { return o.degraded_position_sigma_m_; }, "m",
         "Position standard deviation reported for a degraded scan.")
        .min(0.0);
    b.addAngle(
         "degraded_yaw_sigma_deg", [](auto& o) -> auto& { return o.degraded_yaw_sigma_rad_; },
         "Yaw standard deviation reported for a degraded scan.")
        .min(0.0);
    b.add(
         "max_imu_gap_s", [](auto& o) -> auto& { return o.max_imu_gap_s_; }, "s",
         "imu input connected: gyro samples further apart than this (or this far from a scan stamp) give no gyro "
         "yaw; that scan's prediction falls back to the constant velocity (counted as scans_without_gyro).")
        .range(1e-4, 100.0);
    return b;
  }();
  return bound;
}

ParamSchema CfearOdometry::schema() {
  ParamSchema s;
  binding().declare(s, CfearOdometry{});
  // registration (the parameters of registration.cfear; dof is 2 here)
  cfear::addRegistrationParams(s);
  s.add("T_base_radar", std::vector<double>{0, 0, 0, 0, 0, 0, 1}, "m, quaternion",
        "Radar pose in the base frame [x, y, z, qx, qy, qz, qw] (planar use: yaw and x, y only matter).");
  s.add("T_base_imu", std::vector<double>{0, 0, 0, 0, 0, 0, 1}, "m, quaternion",
        "imu input connected: IMU pose in the base frame [x, y, z, qx, qy, qz, qw]; its rotation turns the gyro "
        "into the base frame (the yaw rate is the base z component).");
  return s;
}

void CfearOdometry::configure(const Params& p, Context& context) {
  context_ = &context;
  kstrongest_ = features::KStrongestOptions{};
  surface_ = surface::SurfacePointOptions{};
  binding().readInto(p, *this);
  features::validate(kstrongest_);
  surface_.intensity_min = kstrongest_.z_min;  // CFEAR: weights max(I − z_min, 0)
  surface::validate(surface_);

  const RegistrationOptions o = cfear::registrationOptionsFromParams(p, 2);
  registration_ = std::make_unique<CfearRegistration>(o);
  T_base_radar_ = poseFromList(p.get<std::vector<double>>("T_base_radar"), "T_base_radar");
  R_base_imu_ = poseFromList(p.get<std::vector<double>>("T_base_imu"), "T_base_imu").linear();
}

std::vector<PortSpec> CfearOdometry::inputs() const {
  return {{"scan", DataKind::PolarScan, "spinning-radar polar image (per-row azimuths and stamps)"},
          {"imu", DataKind::Imu, "optional gyro: the prediction's yaw between scans (see motion_prior_yaw_sigma_deg)",
           true}};
}

std::vector<PortSpec> CfearOdometry::outputs() const {
  return {
      {"pose", DataKind::Pose, "base pose per scan at the scan stamp (world <- base)"},
      {"keyframe", DataKind::Keyframe, "keyframes with the compensated k-strongest cloud and surface points (base)"},
      {"inliers", DataKind::RadarCloud, "the compensated k-strongest cloud of every scan (base frame)"}};
}

void CfearOdometry::process(std::size_t input_port, const Message& msg, Emitter& out) {
  if (input_port == kImuIn) {
    const auto* sample = msg.get<ImuSample>();
    if (!sample) throw std::invalid_argument("odometry.cfear: expected an imu message on input 'imu'");
    imu_seen_ = true;
    if (!sample->gyro_radps.allFinite() || (!gyro_.empty() && sample->stamp_ns <= gyro_.back().stamp_ns)) {
      context_->count("imu_samples_dropped");  // non-finite, repeated or out of order
      return;
    }
    gyro_.push_back({sample->stamp_ns, (R_base_imu_ * sample->gyro_radps).z()});
    // Keep what the next prediction needs: from the last scan stamp (minus the gap) on.
    const StampNs keep_from = last_stamp_ns_ - secondsToNs(max_imu_gap_s_);
    while (gyro_.size() > 2 && gyro_[1].stamp_ns <= keep_from) gyro_.pop_front();
    return;
  }
  const auto* scan = msg.get<PolarScan>();
  if (!scan) throw std::invalid_argument("odometry.cfear: expected a polar_scan message");
  if (!registration_) throw std::logic_error("odometry.cfear: process() before configure()");
  processScan(*scan, out);
}

std::optional<double> CfearOdometry::gyroYawBetween(StampNs t0_ns, StampNs t1_ns) const {
  if (gyro_.empty() || t1_ns < t0_ns) return std::nullopt;
  const StampNs gap_ns = secondsToNs(max_imu_gap_s_);
  if (gyro_.front().stamp_ns - t0_ns > gap_ns || t1_ns - gyro_.back().stamp_ns > gap_ns) return std::nullopt;
  auto rateAt = [](const GyroSample& a, const GyroSample& b, StampNs t) {
    const double f = static_cast<double>(t - a.stamp_ns) / static_cast<double>(b.stamp_ns - a.stamp_ns);
    return a.yaw_rate_radps + f * (b.yaw_rate_radps - a.yaw_rate_radps);
  };
  double yaw_rad = 0.0;
  // Flat ends: before the first sample and after the last one.
  if (gyro_.front().stamp_ns > t0_ns)
    yaw_rad += gyro_.front().yaw_rate_radps * nsToSeconds(std::min(gyro_.front().stamp_ns, t1_ns) - t0_ns);
  if (gyro_.back().stamp_ns < t1_ns)
    yaw_rad += gyro_.back().yaw_rate_radps * nsToSeconds(t1_ns - std::max(gyro_.back().stamp_ns, t0_ns));
  for (std::size_t i = 0; i + 1 < gyro_.size(); ++i) {
    const GyroSample& a = gyro_[i];
    const GyroSample& b = gyro_[i + 1];
    const StampNs lo = std::max(a.stamp_ns, t0_ns), hi = std::min(b.stamp_ns, t1_ns);
    if (hi <= lo) continue;
    if (b.stamp_ns - a.stamp_ns > gap_ns) return std::nullopt;
    yaw_rad += 0.5 * (rateAt(a, b, lo) + rateAt(a, b, hi)) * nsToSeconds(hi - lo);  // exact for a linear rate
  }
  return yaw_rad;
}

Mat6 CfearOdometry::covarianceFrom(const RegistrationResult& r, bool degraded) const {
  if (!degraded) {
    // Along what the registration could not observe (a tunnel's axis) the pose is the motion
    // prior's: give those directions the prior's uncertainty instead of the registration's none.
    Mat6 H = r.information;
    const double sigma2 = registration_sigma_m_ * registration_sigma_m_;
    const Conditioning& c = r.conditioning;
    // Coupled: a step α along direction w (dual u, uᵀw = 1) moves a typical point by α ℓ metres,
    // ℓ = 1/√trace(H_tt) by the normalisation; the prior gives α the standard deviation σ_p / ℓ.
    const double ell2 = c.coupled ? 1.0 / std::max(c.translation_trace, 1e-12) : 0.0;
    for (int k = 0; c.coupled && k < c.unobservable_coupled; ++k) {
      const Eigen::Matrix<double, 6, 1> u = c.coupled_duals.col(k);
      H += sigma2 * ell2 / (degraded_position_sigma_m_ * degraded_position_sigma_m_) * u * u.transpose();
    }
    for (int i = 0; !c.coupled && i < r.conditioning.unobservable_translation; ++i) {
      Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
      v.head<3>() = r.conditioning.translation_eigenvectors.col(i);
      H += sigma2 / (degraded_position_sigma_m_ * degraded_position_sigma_m_) * v * v.transpose();
    }
    for (int i = 0; !c.coupled && i < r.conditioning.unobservable_rotation; ++i) {
      Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
      v.tail<3>() = r.conditioning.rotation_eigenvectors.col(i);
      H += sigma2 / (degraded_yaw_sigma_rad_ * degraded_yaw_sigma_rad_) * v * v.transpose();
    }
    if (r.conditioning.degenerate()) context_->count("degenerate_scans");
    Eigen::LDLT<Mat6> ldlt(H);
    if (ldlt.info() == Eigen::Success && ldlt.isPositive()) {
      const Mat6 cov = registration_sigma_m_ * registration_sigma_m_ * ldlt.solve(Mat6::Identity());
      if (cov.allFinite() && (cov.diagonal().array() > 0.0).all()) return 0.5 * (cov + cov.transpose());
    }
  }
  Mat6 cov = Mat6::Zero();
  const double p2 = degraded_position_sigma_m_ * degraded_position_sigma_m_;
  const double y2 = degraded_yaw_sigma_rad_ * degraded_yaw_sigma_rad_;
  cov.diagonal() << p2, p2, 1e-6, 1e-6, 1e-6, y2;  // planar: z, roll, pitch held at 0
  return cov;
}

CfearOdometry::Frame CfearOdometry::buildFrame(const RadarCloud& raw_base, const PlanarTwist* twist) const {
  auto cloud = std::make_shared<RadarCloud>(raw_base);
  if (twist) compensateMotion(*cloud, raw_base.extra.at("time_offset_s"), *twist);
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> intensity;
  pts.reserve(cloud->size());
  intensity.reserve(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    pts.emplace_back(cloud->xyz_m[i].x(), cloud->xyz_m[i].y());
    intensity.push_back(cloud->power_db[i]);
  }
  Frame f;
  const Eigen::Vector2d radar_origin = T_base_radar_.translation().head<2>();
  for (const auto& sp : surface::computeSurfacePoints2d(pts, intensity, radar_origin, surface_))
    f.surface_points.push_back(surface::toSurfacePoint3(sp));
  f.cloud = std::move(cloud);
  return f;
}

void CfearOdometry::compensatePendingKeyframes(Emitter& out) {
  for (auto& kf : window_) {
    if (!kf.raw_base) continue;
    Frame f = buildFrame(*kf.raw_base, &twist_);
    kf.target = registration_->prepareTarget(f.surface_points, kf.T_world_base);
    kf.raw_base.reset();
    if (kf.pending) {
      kf.pending->cloud = f.cloud;
      kf.pending->surface_points = std::move(f.surface_points);
      out.emit(kKeyframeOut, makeMessage(kf.pending->stamp_ns, std::shared_ptr<const Keyframe>(kf.pending)));
      kf.pending.reset();
    }
  }
}

void CfearOdometry::finish(Emitter& out) {
  for (auto& kf : window_)
    if (kf.pending) {
      out.emit(kKeyframeOut, makeMessage(kf.pending->stamp_ns, std::shared_ptr<const Keyframe>(kf.pending)));
      kf.pending.reset();
    }
}

RadarCloud CfearOdometry::kStrongestInBase(const PolarScan& scan, double dt_s) const {
  RadarCloud raw = features::kStrongest(scan, kstrongest_, base_frame_id_);
  if (scan.azimuth_stamp_ns.empty() && scan.rows() > 0) {
    // No per-row stamps: each azimuth at its fraction of the revolution.
    const double period = (have_pose_ && dt_s > 0.0) ? dt_s : scan_period_s_;
    auto& offset = raw.extra["time_offset_s"];
    const auto& row = raw.extra["azimuth_index"];
    for (std::size_t i = 0; i < offset.size(); ++i) offset[i] = static_cast<float>(period * row[i] / scan.rows());
  }
  for (auto& p : raw.xyz_m) p = (T_base_radar_ * p.cast<double>()).cast<float>();
  return raw;
}

PlanarTwist CfearOdometry::predictedTwist(StampNs stamp_ns, double dt_s) const {
  PlanarTwist predicted = twist_;
  if (imu_seen_ && dt_s > 0.0) {
    if (const std::optional<double> yaw_rad = gyroYawBetween(last_stamp_ns_, stamp_ns)) {
      predicted.yaw_rate_radps = *yaw_rad / dt_s;
      context_->count("scans_with_gyro");
    } else {
      context_->count("scans_without_gyro");
    }
  }
  return predicted;
}

// Compensating with the previous scan's velocity and re-estimating the velocity from the result
// is a feedback loop: a registration of a scan distorted by a velocity error δ lands about δ·T/2
// off (the mean distortion), which makes the next velocity error −δ/2 − ... : the error recursion
// has a root at −1 (marginally stable; measured: the yaw rate oscillates and grows through a
// 12°/s turn). A second pass — re-compensate with the velocity this scan's own registration
// implies, register again from there — turns the recursion into e_k = e_{k−1}/3.
CfearOdometry::ScanRegistration CfearOdometry::registerScan(StampNs stamp_ns, double dt_s, const RadarCloud& raw,
                                                            Frame& frame) {
  ScanRegistration s;
  Eigen::Isometry3d guess = T_world_last_ * integrateTwist(predictedTwist(stamp_ns, dt_s), dt_s);
  // The prediction as a prior inside every pass (not the pass's guess): the second pass starts
  // from the first's result but is still pulled towards what the motion model expects.
  MotionPrior prior;
  prior.T_common_source = guess;
  if (prior_position_sigma_m_ > 0.0)
    prior.sqrt_information(0, 0) = prior.sqrt_information(1, 1) = registration_sigma_m_ / prior_position_sigma_m_;
  if (prior_yaw_sigma_rad_ > 0.0) prior.sqrt_information(5, 5) = registration_sigma_m_ / prior_yaw_sigma_rad_;
  // Without a velocity yet the prediction is "no motion", which is no knowledge at all.
  const bool use_prior = have_twist_ && (prior_position_sigma_m_ > 0.0 || prior_yaw_sigma_rad_ > 0.0);
  std::vector<std::shared_ptr<const TargetSet>> targets;
  bool window_pending = false;
  for (const auto& kf : window_) {
    targets.push_back(kf.target);
    window_pending = window_pending || kf.raw_base;
  }
  for (int pass = 0; pass < compensation_passes_; ++pass) {
    if (pass > 0) {
      // Against a keyframe that is itself still uncompensated, the uncompensated first pass is
      // the consistent one (both smeared alike); compensating only the scan would bias it.
      if (!motion_compensation_ || !(dt_s > 0.0) || window_pending) break;
      const PlanarTwist implied = twistBetween(T_world_last_.inverse() * s.T_world_base, dt_s);
      frame = buildFrame(raw, &implied);
      guess = s.T_world_base;
    }
    RegistrationResult r =
        registration_->alignToTargets(frame.surface_points, targets, guess, use_prior ? &prior : nullptr).result;
    if (r.converged && !r.T_target_source.matrix().allFinite()) {
      r.converged = false;  // never let a non-finite pose into the trajectory and the velocity
      context_->count("nonfinite_registrations");
    }
    if (!r.converged) {
      if (pass == 0) s.degraded = true;
      break;  // a failed refinement keeps the previous pass
    }
    s.reg = r;
    s.T_world_base = r.T_target_source;
  }
  if (s.degraded) {
    s.T_world_base = guess;
    context_->count("degraded_scans");
  }
  return s;
}

// Constant velocity: the twist of this scan's motion (held through degraded scans).
void CfearOdometry::updateTwist(const Eigen::Isometry3d& T_world_base, double dt_s) {
  const PlanarTwist w = twistBetween(T_world_last_.inverse() * T_world_base, dt_s);
  if (std::isfinite(w.vx_mps) && std::isfinite(w.vy_mps) && std::isfinite(w.yaw_rate_radps)) {
    twist_ = w;
    if (speed_median_scans_ > 1) {
      // The forward speed carried into the next prediction is the median of the last scans': one
      // registration that snaps to a wrong minimum along a tunnel (seen in the simulated mine:
      // 1.68 → 0.30 → 5.07 m/s in two scans) then moves neither the next guess nor, through the
      // degeneracy handling, every degenerate scan after it.
      recent_speeds_mps_.push_back(w.vx_mps);
      while (recent_speeds_mps_.size() > static_cast<std::size_t>(speed_median_scans_)) recent_speeds_mps_.pop_front();
      std::vector<double> v(recent_speeds_mps_.begin(), recent_speeds_mps_.end());
      const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
      std::nth_element(v.begin(), mid, v.end());
      twist_.vx_mps = *mid;
    }
    have_twist_ = true;
  } else {
    context_->count("nonfinite_velocities");  // held: a NaN velocity would poison every later scan
  }
}

void CfearOdometry::addKeyframe(const PolarScan& scan, const RadarCloud& raw, const Frame& frame,
                                const ScanRegistration& s, Emitter& out) {
  const bool first = !have_pose_;
  auto kf = std::make_shared<Keyframe>();
  kf->id = next_keyframe_id_++;
  kf->stamp_ns = scan.stamp_ns;
  kf->T_world_base = s.T_world_base;
  kf->T_prev_this = first ? Eigen::Isometry3d::Identity() : T_world_last_keyframe_.inverse() * s.T_world_base;
  kf->covariance_prev_this = first ? Mat6(Mat6::Identity() * 1e-9) : covarianceFrom(s.reg, false);
  kf->distance_travelled_m = distance_travelled_m_;
  kf->cloud = frame.cloud;
  kf->surface_points = frame.surface_points;
  WindowKeyframe w{kf->id, s.T_world_base, registration_->prepareTarget(frame.surface_points, s.T_world_base), nullptr,
                   nullptr};
  const bool wait = motion_compensation_ && !have_twist_;
  if (wait) {
    w.raw_base = std::make_shared<const RadarCloud>(raw);
    w.pending = kf;
  }
  window_.push_back(std::move(w));
  while (window_.size() > static_cast<std::size_t>(window_keyframes_)) {
    if (window_.front().pending) {  // leaving the window uncompensated: emit as it is
      out.emit(kKeyframeOut, makeMessage(window_.front().pending->stamp_ns,
                                         std::shared_ptr<const Keyframe>(window_.front().pending)));
    }
    window_.pop_front();
  }
  T_world_last_keyframe_ = s.T_world_base;
  context_->count("keyframes");
  if (!wait) out.emit(kKeyframeOut, makeMessage(scan.stamp_ns, std::shared_ptr<const Keyframe>(kf)));
}

void CfearOdometry::processScan(const PolarScan& scan, Emitter& out) {
  const double dt_s = have_pose_ ? nsToSeconds(scan.stamp_ns - last_stamp_ns_) : 0.0;
  if (have_pose_ && dt_s < 0.0)
    throw std::invalid_argument("odometry.cfear: scan stamps go backwards (" + std::to_string(dt_s) + " s)");

  // 1. k-strongest (sensor frame) with capture-time offsets per point, then into the base frame.
  const RadarCloud raw = kStrongestInBase(scan, dt_s);

  // 2. Every point to the base pose at the scan stamp (velocity estimate), 2D surface points.
  const bool had_twist = have_twist_;
  Frame frame = buildFrame(raw, (motion_compensation_ && have_twist_) ? &twist_ : nullptr);

  // 3. Pose: the first scan defines the world; later ones register to the keyframe window.
  ScanRegistration s;
  if (have_pose_) {
    s = registerScan(scan.stamp_ns, dt_s, raw, frame);
    if (!s.degraded && dt_s > 0.0) updateTwist(s.T_world_base, dt_s);
    distance_travelled_m_ += (T_world_last_.inverse() * s.T_world_base).translation().norm();
  }
  context_->count("scans");
  if (motion_compensation_ && have_twist_ && !had_twist) {
    // The first velocity estimate: rebuild what had to be built without one.
    compensatePendingKeyframes(out);
  }

  PoseEstimate pose;
  pose.stamp_ns = scan.stamp_ns;
  pose.T_world_base = s.T_world_base;
  pose.covariance = have_pose_ ? covarianceFrom(s.reg, s.degraded) : Mat6(Mat6::Identity() * 1e-9);
  pose.velocity_base_mps = Eigen::Vector3d(twist_.vx_mps, twist_.vy_mps, 0.0);
  pose.degraded = s.degraded;
  out.emit(kPoseOut, makeMessage(scan.stamp_ns, pose));

  // 4. Keyframe: the first scan, then whenever the policy says so (never from a degraded scan:
  // its pose is only a prediction and would poison the window).
  const bool new_keyframe =
      !have_pose_ || (!s.degraded && keyframe_policy_.isNewKeyframe(T_world_last_keyframe_, s.T_world_base));
  // A keyframe is compensated with the final velocity (it serves many later scans); other scans
  // keep the cloud of their last registration pass, which saves one surface-point extraction.
  if (new_keyframe && motion_compensation_ && have_twist_) frame = buildFrame(raw, &twist_);
  if (new_keyframe) addKeyframe(scan, raw, frame, s, out);
  out.emit(kInliersOut, makeMessage(scan.stamp_ns, frame.cloud));

  have_pose_ = true;
  last_stamp_ns_ = scan.stamp_ns;
  T_world_last_ = s.T_world_base;
}

}  // namespace rslam::cfear
