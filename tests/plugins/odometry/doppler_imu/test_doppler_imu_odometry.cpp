// The odometry.doppler_imu node driven directly with a synthetic drive (straight, a 50° turn,
// straight) seen by an off-centre, rotated radar (static points with exact Doppler plus movers)
// and an IMU mounted rotated by -90° about z. The harness (Context, Emitter, the stamp-ordered
// merge) is test scaffolding; the node is the real plugin class.
#include <gtest/gtest.h>

#include <rslam/testing.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "rslam/doppler/doppler_imu_odometry.hpp"

using namespace rslam;
using rslam::doppler::DopplerImuOdometry;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

using TestContext = rslam::testing::TestContext;
using RecordingEmitter = rslam::testing::RecordingEmitter;

Params defaults(const std::map<std::string, ParamValue>& overrides = {}) {
  return rslam::testing::defaultParams<DopplerImuOdometry>(overrides);
}

std::vector<double> toList(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {T.translation().x(), T.translation().y(), T.translation().z(), q.x(), q.y(), q.z(), q.w()};
}

// Ground truth of the drive: 2 m/s forward; yaw rate 10°/s between 3 s and 8 s.
struct Truth {
  double speed_mps = 2.0;
  double turn_start_s = 3.0, turn_end_s = 8.0;
  double yaw_rate_radps = 10.0 * kDeg;

  double yawRate(double t) const { return (t > turn_start_s && t <= turn_end_s) ? yaw_rate_radps : 0.0; }
  double yaw(double t) const { return yaw_rate_radps * std::clamp(t - turn_start_s, 0.0, turn_end_s - turn_start_s); }
  Eigen::Vector3d position(double t) const {
    const double v = speed_mps, w = yaw_rate_radps;
    if (t <= turn_start_s) return {v * t, 0.0, 0.0};
    const double tau = std::min(t, turn_end_s) - turn_start_s;
    Eigen::Vector3d p(v * turn_start_s + v / w * std::sin(w * tau), v / w * (1.0 - std::cos(w * tau)), 0.0);
    if (t > turn_end_s) p += v * (t - turn_end_s) * Eigen::Vector3d(std::cos(yaw(t)), std::sin(yaw(t)), 0.0);
    return p;
  }
  Eigen::Quaterniond orientation(double t) const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw(t), Eigen::Vector3d::UnitZ()));
  }
};

struct Rig {
  Eigen::Isometry3d T_base_radar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_imu = Eigen::Isometry3d::Identity();
  Rig() {
    T_base_radar.translation() = Eigen::Vector3d(1.2, 0.1, 0.6);
    T_base_radar.linear() = Eigen::AngleAxisd(15 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T_base_imu.translation() = Eigen::Vector3d(-0.3, 0.0, 0.2);
    T_base_imu.linear() = Eigen::AngleAxisd(-90 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
};

RadarCloud makeScan(const Truth& truth, const Rig& rig, double t, std::mt19937_64& rng, int n = 250) {
  // Sensor velocity: base velocity plus the rotation-induced part at the radar's lever arm.
  const Eigen::Vector3d v_base(truth.speed_mps, 0, 0), w_base(0, 0, truth.yawRate(t));
  const Eigen::Vector3d v_sensor =
      rig.T_base_radar.linear().transpose() * (v_base + w_base.cross(rig.T_base_radar.translation()));
  std::uniform_real_distribution<double> az(-50 * kDeg, 50 * kDeg), el(-20 * kDeg, 20 * kDeg), range(2, 60), u01(0, 1),
      wild(-10, 10);
  std::normal_distribution<double> noise(0.0, 0.02);
  RadarCloud c;
  c.stamp_ns = secondsToNs(t);
  c.frame_id = "radar";
  for (int i = 0; i < n; ++i) {
    const double a = az(rng), e = el(rng);
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const bool mover = u01(rng) < 0.2;
    const double vr = mover ? wild(rng) : -d.dot(v_sensor) + noise(rng);
    c.push_back((range(rng) * d).cast<float>(), static_cast<float>(vr), 25.f);
  }
  c.extra["snr_db"] = std::vector<float>(c.size(), 12.f);
  return c;
}

ImuSample makeImu(const Truth& truth, const Rig& rig, double t, bool with_orientation) {
  ImuSample s;
  s.stamp_ns = secondsToNs(t);
  const Eigen::Matrix3d R_imu_base = rig.T_base_imu.linear().transpose();
  s.gyro_radps = R_imu_base * Eigen::Vector3d(0, 0, truth.yawRate(t));
  const Eigen::Quaterniond q_world_imu = truth.orientation(t) * Eigen::Quaterniond(rig.T_base_imu.linear());
  s.accel_mps2 = q_world_imu.conjugate() * Eigen::Vector3d(0, 0, 9.81);
  if (with_orientation) s.orientation = q_world_imu;
  return s;
}

struct Scenario {
  double duration_s = 10.0;
  double radar_offset_s = 0.013;  // scans fall between IMU samples
  double imu_start_s = 0.0;
  double imu_gap_begin_s = -1, imu_gap_end_s = -1;
  bool imu_orientation = true;
  int degraded_scan = -1;  // index of a scan replaced by a 2-point cloud
};

struct DriveRun {
  TestContext ctx;
  RecordingEmitter out;
  std::vector<double> scan_times_s;
};

void drive(const Scenario& sc, const Params& params, DriveRun& run) {
  const Truth truth;
  const Rig rig;
  DopplerImuOdometry node;
  node.configure(params, run.ctx);
  ASSERT_EQ(node.inputs().size(), 2u);
  ASSERT_EQ(node.outputs().size(), 3u);
  std::mt19937_64 rng(3);
  std::vector<std::pair<std::size_t, Message>> msgs;
  for (int k = 0;; ++k) {
    const double t = sc.radar_offset_s + 0.1 * k;
    if (t > sc.duration_s) break;
    RadarCloud c = makeScan(truth, rig, t, rng);
    if (k == sc.degraded_scan) {
      c.xyz_m.resize(2);
      c.doppler_mps.resize(2);
      c.power_db.resize(2);
      c.extra.clear();
    }
    run.scan_times_s.push_back(t);
    msgs.emplace_back(DopplerImuOdometry::kRadarIn, makeMessage(secondsToNs(t), std::move(c)));
  }
  for (int k = 0;; ++k) {
    const double t = 0.005 * k;
    if (t > sc.duration_s + 0.05) break;
    if (t < sc.imu_start_s || (t >= sc.imu_gap_begin_s && t < sc.imu_gap_end_s)) continue;
    msgs.emplace_back(DopplerImuOdometry::kImuIn,
                      makeMessage(secondsToNs(t), makeImu(truth, rig, t, sc.imu_orientation)));
  }
  std::stable_sort(msgs.begin(), msgs.end(),
                   [](const auto& a, const auto& b) { return a.second.stamp_ns < b.second.stamp_ns; });
  for (const auto& [port, msg] : msgs) node.process(port, msg, run.out);
  node.finish(run.out);
}

Params rigParams(std::map<std::string, ParamValue> extra = {}) {
  const Rig rig;
  extra["T_base_radar"] = toList(rig.T_base_radar);
  extra["T_base_imu"] = toList(rig.T_base_imu);
  return defaults(extra);
}

std::vector<PoseEstimate> poses(const DriveRun& run) {
  std::vector<PoseEstimate> out;
  auto it = run.out.by_port.find(DopplerImuOdometry::kPoseOut);
  if (it == run.out.by_port.end()) return out;
  for (const auto& m : it->second) out.push_back(*m.get<PoseEstimate>());
  return out;
}

bool finitePose(const PoseEstimate& p) {
  return p.T_world_base.matrix().allFinite() && p.covariance.allFinite() && p.velocity_base_mps.allFinite();
}

// Max position error against the truth, relative to the first scan's pose (odometry starts at 0).
double maxPositionError(const std::vector<PoseEstimate>& ps, const std::vector<double>& times) {
  const Truth truth;
  const Eigen::Vector3d p0 = truth.position(times.front());
  double worst = 0.0;
  for (std::size_t k = 0; k < ps.size(); ++k)
    worst = std::max(worst, (ps[k].T_world_base.translation() - (truth.position(times[k]) - p0)).norm());
  return worst;
}

double yawOf(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

}  // namespace

TEST(DopplerImuOdometry, SchemaDeclaresEveryParameterWithDefaults) {
  const auto s = DopplerImuOdometry::schema();
  for (const char* key : {"T_base_radar", "T_base_imu", "doppler_sign", "keyframe_distance_m", "keyframe_rotation_deg",
                          "max_imu_gap_s", "ransac_inlier_threshold_mps", "min_power_db"})
    EXPECT_NE(s.find(key), nullptr) << key;
  EXPECT_EQ(std::get<double>(s.find("keyframe_distance_m")->default_value), 1.5);
  EXPECT_EQ(std::get<double>(s.find("keyframe_rotation_deg")->default_value), 5.0);
  for (const auto& spec : s.specs()) EXPECT_FALSE(spec.description.empty()) << spec.key;
}

TEST(DopplerImuOdometry, IntegratesConstantVelocityAndTurn) {
  DriveRun run;
  drive(Scenario{}, rigParams(), run);
  const auto ps = poses(run);
  ASSERT_EQ(ps.size(), run.scan_times_s.size());
  for (const auto& p : ps) {
    ASSERT_TRUE(finitePose(p));
    EXPECT_FALSE(p.degraded);
  }
  EXPECT_LT(maxPositionError(ps, run.scan_times_s), 0.05);
  const Truth truth;
  EXPECT_NEAR(yawOf(ps.back().T_world_base), truth.yaw(run.scan_times_s.back()), 1e-3);
  // Body velocity: 2 m/s forward, lever-arm effect removed during the turn.
  // Without the compensation y would be off by ω·1.2 m = 0.21 m/s in the turn. z is the weakly
  // observed axis (±20° elevation), hence its looser bound.
  for (const auto& p : ps) {
    EXPECT_LT((p.velocity_base_mps - Eigen::Vector3d(2, 0, 0)).head<2>().norm(), 0.02);
    EXPECT_LT(std::abs(p.velocity_base_mps.z()), 0.06);
  }
  EXPECT_EQ(run.ctx.counter("degraded_scans"), 0.0);
  EXPECT_EQ(run.ctx.counter("imu_gap_scans"), 0.0);
  // One inlier cloud per scan, in the base frame, with the extra fields carried along.
  const auto& inliers = run.out.by_port[DopplerImuOdometry::kInliersOut];
  ASSERT_EQ(inliers.size(), ps.size());
  const auto* c = inliers.front().get<RadarCloud>();
  EXPECT_EQ(c->frame_id, "base_link");
  EXPECT_GT(c->size(), 150u);
  EXPECT_EQ(c->extra.at("snr_db").size(), c->size());
}

TEST(DopplerImuOdometry, KeyframesEveryDistanceOrRotation) {
  DriveRun run;
  drive(Scenario{}, rigParams(), run);
  const auto ps = poses(run);
  const auto& kfs = run.out.by_port[DopplerImuOdometry::kKeyframeOut];
  // 20 m of path with a 50° turn: roughly 1.6 m apart on straights, 6° apart in the turn.
  ASSERT_GE(kfs.size(), 12u);
  ASSERT_LE(kfs.size(), 20u);
  KeyframePolicy policy;
  std::map<StampNs, std::size_t> scan_of;
  for (std::size_t k = 0; k < ps.size(); ++k) scan_of[ps[k].stamp_ns] = k;
  const Keyframe* prev = nullptr;
  for (std::size_t i = 0; i < kfs.size(); ++i) {
    const auto* kf = kfs[i].get<Keyframe>();
    ASSERT_NE(kf, nullptr);
    EXPECT_EQ(kf->id, static_cast<std::int64_t>(i));
    ASSERT_TRUE(kf->cloud);
    EXPECT_GT(kf->cloud->size(), 150u);
    EXPECT_TRUE(kf->T_world_base.matrix().allFinite());
    EXPECT_TRUE(kf->covariance_prev_this.allFinite());
    EXPECT_NEAR(Eigen::AngleAxisd(kf->levelling).angle(), 0.0, 1e-6);  // flat drive
    const std::size_t k = scan_of.at(kf->stamp_ns);
    EXPECT_TRUE(kf->T_world_base.isApprox(ps[k].T_world_base));
    if (prev) {
      EXPECT_TRUE(kf->T_prev_this.isApprox(prev->T_world_base.inverse() * kf->T_world_base, 1e-9));
      EXPECT_TRUE(policy.isNewKeyframe(prev->T_world_base, kf->T_world_base));
      // Taken at the first scan that crosses the threshold, not later.
      EXPECT_FALSE(policy.isNewKeyframe(prev->T_world_base, ps[k - 1].T_world_base));
      EXPECT_GT(kf->distance_travelled_m, prev->distance_travelled_m);
      EXPECT_GT(kf->covariance_prev_this.determinant(), 0.0);
    }
    prev = kf;
  }
  EXPECT_NEAR(prev->distance_travelled_m, 2.0 * (run.scan_times_s[scan_of.at(prev->stamp_ns)] - run.scan_times_s[0]),
              0.05);
  EXPECT_EQ(run.ctx.counter("keyframes"), static_cast<double>(kfs.size()));
  // Surface points of the inlier clouds (sparse random scenes: some keyframes have a few).
  std::size_t surface_points = 0;
  for (const auto& m : kfs)
    for (const auto& sp : m.get<Keyframe>()->surface_points) {
      EXPECT_TRUE(sp.mean_m.allFinite() && sp.normal.allFinite());
      ++surface_points;
    }
  EXPECT_GT(surface_points, 0u);
}

TEST(DopplerImuOdometry, ImuGapHoldsOrientationAndCounts) {
  Scenario sc;
  sc.imu_gap_begin_s = 4.0;  // in the turn: the held orientation is wrong by up to 5°
  sc.imu_gap_end_s = 4.5;
  DriveRun run;
  drive(sc, rigParams(), run);
  const auto ps = poses(run);
  ASSERT_EQ(ps.size(), run.scan_times_s.size());
  for (const auto& p : ps) ASSERT_TRUE(finitePose(p));
  EXPECT_GE(run.ctx.counter("imu_gap_scans"), 4.0);
  EXPECT_LE(run.ctx.counter("imu_gap_scans"), 6.0);
  // Orientation constant across the gap, then the AHRS orientation again.
  std::vector<double> gap_yaws;
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (run.scan_times_s[k] > 4.0 && run.scan_times_s[k] < 4.45) gap_yaws.push_back(yawOf(ps[k].T_world_base));
  ASSERT_GE(gap_yaws.size(), 4u);
  for (double y : gap_yaws) EXPECT_NEAR(y, gap_yaws.front(), 1e-12);
  const Truth truth;
  EXPECT_NEAR(yawOf(ps.back().T_world_base), truth.yaw(run.scan_times_s.back()), 1e-3);
  EXPECT_LT(maxPositionError(ps, run.scan_times_s), 0.3);
}

TEST(DopplerImuOdometry, DegradedScanHoldsVelocity) {
  Scenario sc;
  sc.degraded_scan = 20;
  DriveRun run;
  drive(sc, rigParams(), run);
  const auto ps = poses(run);
  ASSERT_EQ(ps.size(), run.scan_times_s.size());
  for (const auto& p : ps) ASSERT_TRUE(finitePose(p));
  EXPECT_TRUE(ps[20].degraded);
  EXPECT_FALSE(ps[19].degraded);
  EXPECT_FALSE(ps[21].degraded);
  EXPECT_EQ(run.ctx.counter("degraded_scans"), 1.0);
  EXPECT_LT((ps[20].velocity_base_mps - ps[19].velocity_base_mps).norm(), 1e-12);
  EXPECT_GT(ps[20].covariance(0, 0), ps[19].covariance(0, 0));
  EXPECT_LT(maxPositionError(ps, run.scan_times_s), 0.05);
  // Degraded scans give neither an inlier cloud nor a keyframe.
  EXPECT_EQ(run.out.by_port[DopplerImuOdometry::kInliersOut].size(), ps.size() - 1);
  for (const auto& m : run.out.by_port[DopplerImuOdometry::kKeyframeOut]) EXPECT_NE(m.stamp_ns, ps[20].stamp_ns);
}

TEST(DopplerImuOdometry, ScansBeforeAnyImu) {
  Scenario sc;
  sc.imu_start_s = 0.5;
  DriveRun run;
  drive(sc, rigParams(), run);
  const auto ps = poses(run);
  ASSERT_EQ(ps.size(), run.scan_times_s.size());
  for (const auto& p : ps) ASSERT_TRUE(finitePose(p));
  // Scans at 0.013 .. 0.313 s have no IMU sample within 0.1 s; 0.413 s takes the first one.
  EXPECT_EQ(run.ctx.counter("scans_without_imu"), 4.0);
  EXPECT_LT(maxPositionError(ps, run.scan_times_s), 0.05);
}

TEST(DopplerImuOdometry, NoImuAtAll) {
  Scenario sc;
  sc.imu_start_s = 1e9;
  sc.duration_s = 2.0;
  DriveRun run;
  drive(sc, rigParams(), run);
  const auto ps = poses(run);
  ASSERT_EQ(ps.size(), run.scan_times_s.size());
  for (const auto& p : ps) ASSERT_TRUE(finitePose(p));
  EXPECT_EQ(run.ctx.counter("scans_without_imu"), static_cast<double>(ps.size()));
}

TEST(DopplerImuOdometry, GyroOnlyImuIntegratesRate) {
  Scenario sc;
  sc.imu_orientation = false;
  DriveRun run;
  drive(sc, rigParams(), run);
  const auto ps = poses(run);
  ASSERT_EQ(ps.size(), run.scan_times_s.size());
  for (const auto& p : ps) ASSERT_TRUE(finitePose(p));
  const Truth truth;
  EXPECT_NEAR(yawOf(ps.back().T_world_base), truth.yaw(run.scan_times_s.back()), 2e-3);
  EXPECT_LT(maxPositionError(ps, run.scan_times_s), 0.1);
  // Levelled from the accelerometer: no roll/pitch on a flat drive.
  EXPECT_NEAR(ps.back().T_world_base.linear()(2, 2), 1.0, 1e-6);
}

TEST(DopplerImuOdometry, OppositeDopplerConvention) {
  // The same drive reported by a sensor with approaching-positive Doppler.
  Scenario sc;
  sc.duration_s = 3.0;
  const Truth truth;
  const Rig rig;
  TestContext ctx;
  RecordingEmitter out;
  DopplerImuOdometry node;
  node.configure(rigParams({{"doppler_sign", std::int64_t{-1}}}), ctx);
  std::mt19937_64 rng(3);
  std::vector<std::pair<std::size_t, Message>> msgs;
  std::vector<double> times;
  for (int k = 0; sc.radar_offset_s + 0.1 * k <= sc.duration_s; ++k) {
    const double t = sc.radar_offset_s + 0.1 * k;
    RadarCloud c = makeScan(truth, rig, t, rng);
    for (auto& d : c.doppler_mps) d = -d;
    times.push_back(t);
    msgs.emplace_back(DopplerImuOdometry::kRadarIn, makeMessage(secondsToNs(t), std::move(c)));
  }
  for (int k = 0; 0.005 * k <= sc.duration_s + 0.05; ++k)
    msgs.emplace_back(DopplerImuOdometry::kImuIn,
                      makeMessage(secondsToNs(0.005 * k), makeImu(truth, rig, 0.005 * k, true)));
  std::stable_sort(msgs.begin(), msgs.end(),
                   [](const auto& a, const auto& b) { return a.second.stamp_ns < b.second.stamp_ns; });
  for (const auto& [port, msg] : msgs) node.process(port, msg, out);
  node.finish(out);
  std::vector<PoseEstimate> ps;
  for (const auto& m : out.by_port[DopplerImuOdometry::kPoseOut]) ps.push_back(*m.get<PoseEstimate>());
  ASSERT_EQ(ps.size(), times.size());
  EXPECT_LT(maxPositionError(ps, times), 0.05);
  // Emitted inlier clouds are in the SDK convention: a forward-moving base sees approaching points.
  const auto* c = out.by_port[DopplerImuOdometry::kInliersOut].front().get<RadarCloud>();
  double mean_doppler = 0.0;
  for (float d : c->doppler_mps) mean_doppler += d;
  EXPECT_LT(mean_doppler / static_cast<double>(c->size()), -0.5);
}

TEST(DopplerImuOdometry, RejectsBadTransforms) {
  TestContext ctx;
  DopplerImuOdometry node;
  EXPECT_THROW(node.configure(defaults({{"T_base_radar", std::vector<double>{0, 0, 0}}}), ctx), std::invalid_argument);
  EXPECT_THROW(node.configure(defaults({{"T_base_imu", std::vector<double>{0, 0, 0, 0, 0, 0, 2}}}), ctx),
               std::invalid_argument);
  EXPECT_THROW(node.configure(defaults({{"doppler_sign", std::int64_t{0}}}), ctx), std::invalid_argument);
}

TEST(DopplerImuOdometry, NonholonomicConstraintSeesTheMountAndTheLeverArm) {
  // The rig's radar is yawed 15° (2 m/s forward is 0.52 m/s across the radar's x) and sits 1.2 m
  // ahead of the base (0.21 m/s sideways at the radar in the 10°/s turn). A constraint of 0.1 m/s
  // that got either wrong would reject the straight stretches or the turn; right, it changes nothing.
  DriveRun plain, constrained;
  drive(Scenario{}, rigParams(), plain);
  drive(Scenario{}, rigParams({{"nonholonomic_max_off_axis_mps", 0.1}}), constrained);
  const auto a = poses(plain), b = poses(constrained);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(constrained.ctx.counter("nonholonomic_rejected_scans"), 0.0);
  EXPECT_EQ(constrained.ctx.counter("degraded_scans"), 0.0);
  EXPECT_LT(maxPositionError(b, constrained.scan_times_s), 0.05);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_LT((a[i].velocity_base_mps - b[i].velocity_base_mps).norm(), 1e-3) << "scan " << i;
  // Without the lever arm's compensation the turn's scans are what a sliding vehicle would see.
  DriveRun no_lever;
  drive(Scenario{}, rigParams({{"nonholonomic_max_off_axis_mps", 0.1}, {"compensate_lever_arm", false}}), no_lever);
  EXPECT_GT(no_lever.ctx.counter("nonholonomic_rejected_scans"), 10.0);
}
