// odometry.cfear driven directly on the synthetic spinning-radar sequence of synthetic_polar.hpp
// (walls and poles, 4 m/s, a 36° turn, real per-azimuth motion distortion). The harness (Context,
// Emitter) is scaffolding; the node is the real plugin class.
#include <gtest/gtest.h>

#include <rslam/testing.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "rslam/cfear/cfear_odometry.hpp"
#include "synthetic_polar.hpp"

using namespace rslam;
using rslam::cfear::CfearOdometry;
using namespace rslam::testing::polar;

namespace {

using TestContext = rslam::testing::TestContext;
using RecordingEmitter = rslam::testing::RecordingEmitter;

Params defaults(const std::map<std::string, ParamValue>& overrides = {}) {
  return rslam::testing::defaultParams<CfearOdometry>(overrides);
}

struct Run {
  std::vector<PoseEstimate> poses;
  std::vector<Keyframe> keyframes;
  std::size_t inlier_clouds = 0;
  TestContext ctx;
};

std::unique_ptr<Run> runOdometry(const std::map<std::string, ParamValue>& overrides = {}) {
  auto run = std::make_unique<Run>();
  CfearOdometry odom;
  odom.configure(defaults(overrides), run->ctx);
  RecordingEmitter out;
  for (const auto& scan : sequence()) odom.process(0, makeMessage(scan.stamp_ns, scan), out);
  for (const auto& m : out.by_port[CfearOdometry::kPoseOut]) run->poses.push_back(*m.get<PoseEstimate>());
  for (const auto& m : out.by_port[CfearOdometry::kKeyframeOut]) run->keyframes.push_back(*m.get<Keyframe>());
  run->inlier_clouds = out.by_port[CfearOdometry::kInliersOut].size();
  return run;
}

struct Errors {
  double max_translation_m = 0.0, max_yaw_deg = 0.0, final_translation_m = 0.0, path_length_m = 0.0;
};

Errors errorsOf(const std::vector<PoseEstimate>& poses) {
  const Truth& gt_path = truth();
  Errors e;
  for (const auto& p : poses) {
    const Eigen::Isometry3d gt = gt_path.pose(nsToSeconds(p.stamp_ns));
    const double dt = (gt.translation() - p.T_world_base.translation()).norm();
    const double dyaw =
        std::abs(std::remainder(Pose2::fromIsometry3(gt).yaw_rad - Pose2::fromIsometry3(p.T_world_base).yaw_rad,
                                2.0 * kPi)) /
        kDeg;
    e.max_translation_m = std::max(e.max_translation_m, dt);
    e.max_yaw_deg = std::max(e.max_yaw_deg, dyaw);
    e.final_translation_m = dt;
  }
  e.path_length_m = gt_path.v * nsToSeconds(poses.back().stamp_ns);
  return e;
}

TEST(CfearOdometry, TracksSyntheticDrive) {
  const auto run = runOdometry();
  ASSERT_EQ(run->poses.size(), sequence().size());
  EXPECT_EQ(run->inlier_clouds, sequence().size());
  EXPECT_EQ(run->ctx.counter("degraded_scans"), 0.0);
  const Errors e = errorsOf(run->poses);
  std::printf("CFEAR odometry: path %.1f m, max error %.3f m / %.3f deg, final %.3f m\n", e.path_length_m,
              e.max_translation_m, e.max_yaw_deg, e.final_translation_m);
  // Measured 0.27 m / 0.96°: the yaw lags while the yaw rate ramps (12°/s²), which a
  // constant-velocity compensation cannot follow; straight driving alone stays within 4 cm.
  EXPECT_LT(e.max_translation_m, 0.4);  // 1.3 % of the 31 m drive
  EXPECT_LT(e.max_yaw_deg, 1.3);
  EXPECT_LT(e.final_translation_m, 0.35);
  for (const auto& p : run->poses) {
    EXPECT_FALSE(p.degraded);
    EXPECT_TRUE(p.covariance.allFinite());
    EXPECT_GT(p.covariance(0, 0), 0.0);
  }
  // The velocity estimate ends near the truth (4 m/s forward, straight).
  EXPECT_NEAR(run->poses.back().velocity_base_mps.x(), 4.0, 0.2);
  EXPECT_NEAR(run->poses.back().velocity_base_mps.y(), 0.0, 0.2);
}

TEST(CfearOdometry, KeyframesFollowThePolicyAndChain) {
  const auto run = runOdometry();
  const auto& kfs = run->keyframes;
  ASSERT_GE(kfs.size(), 10u);  // 31 m at > 1.5 m per keyframe: at least ~15 expected
  EXPECT_EQ(run->ctx.counter("keyframes"), static_cast<double>(kfs.size()));
  for (std::size_t i = 0; i < kfs.size(); ++i) {
    EXPECT_EQ(kfs[i].id, static_cast<std::int64_t>(i));
    ASSERT_TRUE(kfs[i].cloud);
    EXPECT_GT(kfs[i].cloud->size(), 100u);
    EXPECT_EQ(kfs[i].cloud->frame_id, "base_link");
    EXPECT_GT(kfs[i].surface_points.size(), 30u);
    if (i == 0) continue;
    const Eigen::Isometry3d chained = kfs[i - 1].T_world_base * kfs[i].T_prev_this;
    EXPECT_TRUE(chained.isApprox(kfs[i].T_world_base, 1e-9));
    const Eigen::Isometry3d d = kfs[i].T_prev_this;
    const bool moved = d.translation().norm() > 1.5 || Eigen::AngleAxisd(d.linear()).angle() > 5.0 * kDeg;
    EXPECT_TRUE(moved) << "keyframe " << i;
    EXPECT_GT(kfs[i].distance_travelled_m, kfs[i - 1].distance_travelled_m);
  }
}

TEST(CfearOdometry, MotionCompensationReducesError) {
  const auto with = runOdometry();
  const auto without = runOdometry({{"motion_compensation", false}});
  const Errors a = errorsOf(with->poses), b = errorsOf(without->poses);
  std::printf("max error with compensation %.3f m, without %.3f m\n", a.max_translation_m, b.max_translation_m);
  EXPECT_LT(a.max_translation_m, b.max_translation_m);
}

TEST(CfearOdometry, OtherCostsAndWindowsTrackToo) {
  struct Case {
    std::string cost;
    std::int64_t window, passes;
    double max_m, max_deg;
  };
  // CFEAR-1 (one keyframe) and CFEAR's single compensation pass are expected to be worse; they
  // must still track (measured 0.97 m / 3.0° and ~0.3 m / ~1°).
  for (const auto& c : {Case{"p2d", 4, 2, 0.4, 1.3}, Case{"p2p", 4, 2, 0.45, 1.3}, Case{"p2l", 1, 2, 1.5, 4.0},
                        Case{"p2l", 4, 1, 0.6, 2.0}}) {
    const auto run = runOdometry({{"cost", c.cost}, {"window_keyframes", c.window}, {"compensation_passes", c.passes}});
    const Errors e = errorsOf(run->poses);
    std::printf("%s window %lld passes %lld: max error %.3f m / %.3f deg\n", c.cost.c_str(),
                static_cast<long long>(c.window), static_cast<long long>(c.passes), e.max_translation_m, e.max_yaw_deg);
    EXPECT_LT(e.max_translation_m, c.max_m) << c.cost << " window " << c.window;
    EXPECT_LT(e.max_yaw_deg, c.max_deg) << c.cost << " window " << c.window;
  }
}

TEST(CfearOdometry, Deterministic) {
  const auto a = runOdometry(), b = runOdometry();
  ASSERT_EQ(a->poses.size(), b->poses.size());
  for (std::size_t i = 0; i < a->poses.size(); ++i) {
    EXPECT_EQ(a->poses[i].T_world_base.matrix(), b->poses[i].T_world_base.matrix());
    EXPECT_EQ(a->poses[i].covariance, b->poses[i].covariance);
  }
}

TEST(CfearOdometry, EmptyScansAreDegradedNotFatal) {
  TestContext ctx;
  CfearOdometry odom;
  odom.configure(defaults(), ctx);
  RecordingEmitter out;
  for (int i = 0; i < 3; ++i) {
    PolarScan s;
    s.stamp_ns = secondsToNs(0.25 * i);
    s.range_resolution_m = 0.175;
    s.bins = 50;
    for (int r = 0; r < 40; ++r) s.azimuth_rad.push_back(2.0 * kPi * r / 40);
    s.power.assign(40 * 50, 10.0f);  // nothing above z_min
    odom.process(0, makeMessage(s.stamp_ns, s), out);
  }
  ASSERT_EQ(out.by_port[CfearOdometry::kPoseOut].size(), 3u);
  EXPECT_EQ(ctx.counter("degraded_scans"), 2.0);
  for (const auto& m : out.by_port[CfearOdometry::kPoseOut]) {
    EXPECT_TRUE(m.get<PoseEstimate>()->T_world_base.matrix().allFinite());
    EXPECT_TRUE(m.get<PoseEstimate>()->covariance.allFinite());
  }
  EXPECT_THROW(odom.process(0, makeMessage<RadarCloud>(0, RadarCloud{}), out), std::invalid_argument);
}

TEST(CfearOdometry, TwistIntegrationRoundTrips) {
  const cfear::PlanarTwist w{3.0, -0.5, 0.4};
  const Eigen::Isometry3d T = cfear::integrateTwist(w, 0.5);
  const cfear::PlanarTwist back = cfear::twistBetween(T, 0.5);
  EXPECT_NEAR(back.vx_mps, 3.0, 1e-12);
  EXPECT_NEAR(back.vy_mps, -0.5, 1e-12);
  EXPECT_NEAR(back.yaw_rate_radps, 0.4, 1e-12);
  // Tiny rotations (a scan whose yaw barely changed): 1 - cos θ is 0 in double below θ ≈ 1.5e-8,
  // and the velocity must still be the translation over the time, finite (a simulated mine run's
  // odometry once turned NaN here for good).
  for (const double yaw_rate : {0.0, 1e-12, 4e-9, 2e-8, 1e-7, 3e-6, -2e-8}) {
    const cfear::PlanarTwist tiny{2.0, 0.1, yaw_rate};
    const cfear::PlanarTwist got = cfear::twistBetween(cfear::integrateTwist(tiny, 0.25), 0.25);
    EXPECT_NEAR(got.vx_mps, 2.0, 1e-9) << yaw_rate;
    EXPECT_NEAR(got.vy_mps, 0.1, 1e-9) << yaw_rate;
    EXPECT_NEAR(got.yaw_rate_radps, yaw_rate, 1e-12) << yaw_rate;
  }
  // Composition: Exp(ξ a) Exp(ξ b) = Exp(ξ (a + b)).
  EXPECT_TRUE((cfear::integrateTwist(w, 0.2) * cfear::integrateTwist(w, 0.3)).isApprox(T, 1e-12));

  // A static point seen at time τ from the moving base lands where the base at τ = 0 sees it.
  RadarCloud c;
  const Eigen::Vector3d world_point(10.0, 2.0, 0.0);
  const Eigen::Isometry3d T_0_tau = cfear::integrateTwist(w, 0.2);
  c.push_back((T_0_tau.inverse() * world_point).cast<float>(), 0, 0);
  cfear::compensateMotion(c, {0.2f}, w);
  EXPECT_LT((c.xyz_m[0].cast<double>() - world_point).norm(), 1e-5);
}

}  // namespace

#include "rslam/framework/registry.hpp"

namespace {

// The optional gyro (imu input): the yaw increment between two stamps is the integral of the
// piecewise-linear base-frame yaw rate, exact for a ramp; the IMU's mounting turns the rate; a
// gap longer than max_imu_gap_s gives nothing.
namespace {
ImuSample gyroSample(StampNs t_ns, const Eigen::Vector3d& gyro_radps) {
  ImuSample s;
  s.stamp_ns = t_ns;
  s.gyro_radps = gyro_radps;
  return s;
}
}  // namespace

TEST(CfearOdometry, GyroYawIsTheIntegralOfTheRate) {
  TestContext ctx;
  RecordingEmitter out;
  CfearOdometry odom;
  // IMU upside down (180° about x): its z rate is minus the base's.
  odom.configure(defaults({{"T_base_imu", std::vector<double>{0, 0, 0, 1, 0, 0, 0}}, {"max_imu_gap_s", 0.05}}), ctx);
  const double a = 0.2, b = 0.05;  // base yaw rate a + b t [rad/s]
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    odom.process(CfearOdometry::kImuIn, makeMessage(secondsToNs(t), gyroSample(secondsToNs(t), {0, 0, -(a + b * t)})),
                 out);
  }
  const auto integral = [&](double t0, double t1) { return a * (t1 - t0) + 0.5 * b * (t1 * t1 - t0 * t0); };
  const auto yaw = odom.gyroYawBetween(secondsToNs(0.333), secondsToNs(1.777));
  ASSERT_TRUE(yaw.has_value());
  EXPECT_NEAR(*yaw, integral(0.333, 1.777), 1e-12);
  // Held flat for up to max_imu_gap_s past the last sample, nothing beyond.
  const auto tail = odom.gyroYawBetween(secondsToNs(1.99), secondsToNs(2.03));
  ASSERT_TRUE(tail.has_value());
  EXPECT_NEAR(*tail, integral(1.99, 2.0) + (a + b * 2.0) * 0.03, 1e-12);
  EXPECT_FALSE(odom.gyroYawBetween(secondsToNs(1.9), secondsToNs(2.1)).has_value());
  // A gap in the samples: nothing across it.
  odom.process(CfearOdometry::kImuIn, makeMessage(secondsToNs(2.5), gyroSample(secondsToNs(2.5), {0, 0, 0})), out);
  EXPECT_FALSE(odom.gyroYawBetween(secondsToNs(1.9), secondsToNs(2.5)).has_value());
  // Out-of-order and non-finite samples are dropped and counted, not integrated.
  odom.process(CfearOdometry::kImuIn, makeMessage(secondsToNs(2.4), gyroSample(secondsToNs(2.4), {0, 0, 9})), out);
  odom.process(CfearOdometry::kImuIn, makeMessage(secondsToNs(2.6), gyroSample(secondsToNs(2.6), {0, 0, NAN})), out);
  EXPECT_EQ(ctx.counter("imu_samples_dropped"), 2.0);
}

// The synthetic drive's true yaw rate as gyro: the prediction's yaw through the 36° turn is the
// gyro's, and with a yaw prior the registration follows the measured heading; every scan after
// the first had a gyro yaw.
TEST(CfearOdometry, GyroAidedOdometryTracksTheTurn) {
  const Truth& gt = truth();
  auto runWithGyro = [&](double yaw_sigma_deg) {
    auto run = std::make_unique<::Run>();
    CfearOdometry odom;
    odom.configure(defaults({{"motion_prior_yaw_sigma_deg", yaw_sigma_deg}}), run->ctx);
    RecordingEmitter out;
    const double dt = 0.005;
    double t_imu = 0.0;
    for (const auto& scan : sequence()) {
      for (; t_imu <= nsToSeconds(scan.stamp_ns) + 1e-9; t_imu += dt) {
        const double rate = gt.yawRate(t_imu);
        odom.process(CfearOdometry::kImuIn,
                     makeMessage(secondsToNs(t_imu), gyroSample(secondsToNs(t_imu), {0, 0, rate})), out);
      }
      odom.process(CfearOdometry::kScanIn, makeMessage(scan.stamp_ns, scan), out);
    }
    for (const auto& m : out.by_port[CfearOdometry::kPoseOut]) run->poses.push_back(*m.get<PoseEstimate>());
    return run;
  };
  const auto plain = runOdometry();
  const auto gyro = runWithGyro(0.05);
  ASSERT_EQ(gyro->poses.size(), sequence().size());
  EXPECT_EQ(gyro->ctx.counter("scans_with_gyro"), static_cast<double>(sequence().size() - 1));
  EXPECT_EQ(gyro->ctx.counter("scans_without_gyro"), 0.0);
  const Errors a = errorsOf(plain->poses), b = errorsOf(gyro->poses);
  std::printf("max yaw error without gyro %.3f deg, with %.3f deg; max translation %.3f / %.3f m\n", a.max_yaw_deg,
              b.max_yaw_deg, a.max_translation_m, b.max_translation_m);
  EXPECT_LT(b.max_yaw_deg, a.max_yaw_deg);
  EXPECT_LT(b.max_translation_m, 0.4);
}

// One scan seen from 1.5 m ahead (what a registration that snaps to a wrong minimum along a tunnel
// reports) on a straight 4 m/s drive through the random walls and poles: with the last scan's speed
// (CFEAR) the next prediction carries the snap; with the median of the last 8 it does not.
TEST(CfearOdometry, SpeedMedianKeepsOneSnappedScanOutOfThePrediction) {
  const auto world = makeWorld();
  auto speedsAfterEachScan = [&](int median_scans) {
    TestContext ctx;
    RecordingEmitter out;
    CfearOdometry odom;
    odom.configure(defaults({{"speed_median_scans", median_scans}}), ctx);
    std::vector<double> vx;
    for (int k = 0; k < 20; ++k) {
      const double offset_m = k == 12 ? 1.5 : 0.0;
      const PolarScan scan = renderAlong(world, Radar{}, 0.25 * k, 700 + k, [&](double t) {
        return Pose2{4.0 * t + offset_m, 0.0, 0.0}.toIsometry3();
      });
      odom.process(CfearOdometry::kScanIn, makeMessage(scan.stamp_ns, scan), out);
      vx.push_back(odom.twist().vx_mps);
    }
    return vx;
  };
  const std::vector<double> last = speedsAfterEachScan(1), median = speedsAfterEachScan(8);
  std::printf("speed after the snapped scan: last scan's %.2f m/s, median of 8 %.2f m/s (true 4)\n", last[12],
              median[12]);
  EXPECT_GT(std::abs(last[12] - 4.0), 1.0);  // the snap is in the last scan's speed ...
  for (std::size_t k = 4; k < median.size(); ++k)
    EXPECT_NEAR(median[k], 4.0, 0.25) << "scan " << k;  // ... not in the median
  EXPECT_NEAR(last[8], 4.0, 0.25);                      // and both agree away from it
}

// A steady turn: 2 m/s on a circle at 25°/s for 10 s (250°), walls all around. Compensated with the
// registered velocity (either number of passes), the odometry turns the true angle; uncompensated it
// turns ~1.6 % short. (Session 17 measured the simulated mine's junction turns ~1 % short with
// compensation; this pins that the compensation itself is not biased in a turn.)
TEST(CfearOdometry, SteadyTurnIsNotShortenedByCompensation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-30.0, 30.0), len(3.0, 9.0), ang(0.0, kPi);
  const double v = 2.0, w = 25.0 * kDeg, R = v / w, duration_s = 10.0;
  const auto pose_at = [&](double t) {
    const double th = w * std::max(t, 0.0);
    const double x = t <= 0.0 ? v * t : R * std::sin(th), y = t <= 0.0 ? 0.0 : R * (1.0 - std::cos(th));
    return Pose2{x, y, th}.toIsometry3();
  };
  std::vector<Segment> world;
  while (world.size() < 120) {
    const Eigen::Vector2d c(u(rng), u(rng) + R);
    const double L = len(rng), a = ang(rng);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    if (std::abs((c - Eigen::Vector2d(0, R)).norm() - R) < 4.0) continue;  // clear of the circle
    world.push_back({c - 0.5 * L * d, c + 0.5 * L * d});
  }
  std::vector<PolarScan> scans;
  for (int k = 0; k <= 40; ++k) scans.push_back(renderAlong(world, Radar{}, 0.25 * k, 900 + k, pose_at));
  const auto turnedRatio = [&](bool compensation, int passes) {
    TestContext ctx;
    RecordingEmitter out;
    CfearOdometry odom;
    odom.configure(defaults({{"motion_compensation", compensation}, {"compensation_passes", passes}}), ctx);
    for (const auto& scan : scans) odom.process(CfearOdometry::kScanIn, makeMessage(scan.stamp_ns, scan), out);
    double yaw = 0.0, prev = 0.0;
    for (const auto& m : out.by_port[CfearOdometry::kPoseOut]) {
      const double y = Pose2::fromIsometry3(m.get<PoseEstimate>()->T_world_base).yaw_rad;
      yaw += std::remainder(y - prev, 2.0 * kPi);
      prev = y;
    }
    return yaw / (w * duration_s);
  };
  const double off = turnedRatio(false, 1), one = turnedRatio(true, 1), two = turnedRatio(true, 2);
  std::printf("turned / true: uncompensated %.5f, one pass %.5f, two passes %.5f\n", off, one, two);
  // Measured 0.98409 / 1.00004 / 0.99979.
  EXPECT_NEAR(one, 1.0, 1e-3);
  EXPECT_NEAR(two, 1.0, 1e-3);
  EXPECT_LT(off, 0.99);
}

TEST(CfearOdometryPlugin, LoadsWithPortsAndSchema) {
  PluginRegistry reg({RSLAM_PLUGIN_DIR});
  const auto& d = reg.find("odometry.cfear");
  EXPECT_EQ(d.role, Role::Odometry);
  for (const char* key : {"k", "z_min", "min_distance_m", "window_keyframes", "cost", "keyframe_distance_m",
                          "keyframe_rotation_deg", "motion_compensation", "compensation_passes"})
    EXPECT_NE(d.schema.find(key), nullptr) << key;
  auto node = std::dynamic_pointer_cast<Odometry>(reg.create("odometry.cfear"));
  ASSERT_TRUE(node);
  // The polar scan, and the optional gyro (a pipeline without an IMU leaves it unconnected).
  ASSERT_EQ(node->inputs().size(), 2u);
  EXPECT_EQ(node->inputs()[0].kind, DataKind::PolarScan);
  EXPECT_FALSE(node->inputs()[0].optional);
  EXPECT_EQ(node->inputs()[1].kind, DataKind::Imu);
  EXPECT_TRUE(node->inputs()[1].optional);
  const auto outs = node->outputs();
  ASSERT_EQ(outs.size(), 3u);
  EXPECT_EQ(outs[0].kind, DataKind::Pose);
  EXPECT_EQ(outs[1].kind, DataKind::Keyframe);
  EXPECT_EQ(outs[2].kind, DataKind::RadarCloud);
}

}  // namespace
