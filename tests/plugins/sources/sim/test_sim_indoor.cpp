// The indoor world and the hand-carried route (issue #20 item 3): the floor's geometry seen by
// rays (corridor walls at the corridor's half-width, door openings that let rays into the rooms),
// a walked path that keeps clear of every wall and piece of furniture, the walking gait in the
// ground truth and the IMU (a bob of about a centimetre at the step frequency, 1.5-2.2 Hz), stops,
// determinism per seed, the outdoor worlds' vehicle left alone, the sequence cache's key, the TI
// profile's yield, elevations and SNR indoors against the real bag's, and
// configs/radar4d/ti_indoor_sim.yaml run end to end on a shortened walk.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/sim/imu.hpp"
#include "rslam/sim/params.hpp"
#include "rslam/sim/raycaster.hpp"
#include "rslam/sim/sequence_cache.hpp"
#include "rslam/sim/simulator.hpp"

using namespace rslam::sim;

namespace {

SimConfig indoorConfig(std::int64_t seed, std::map<std::string, rslam::ParamValue> overrides = {}) {
  rslam::Params p = simDefaultParams();
  p.set("world", std::string("indoor"));
  p.set("seed", seed);
  p.set("moving_objects", std::int64_t{0});  // static geometry only, unless a test asks
  p.set("radar_profile", std::string("ti_iwr6843"));
  p.set("radar_mount_xyz_m", std::vector<double>{0.05, 0.0, 0.0});
  p.set("imu_mount_xyz_m", std::vector<double>{0.0, 0.0, 0.0});
  for (auto& [k, v] : overrides) {
    if (!p.has(k)) throw std::logic_error("unknown parameter " + k);
    p.set(k, v);
  }
  return simConfigFromParams(p, 0);
}

// Defaults of the indoor floor (WorldConfig): 20 x 12 m, 2 m corridors, 4 m deep far rooms.
constexpr double kW = 20.0, kD = 12.0, kCorridor = 2.0, kRoomDepth = 4.0, kHalfWall = 0.075;

// The bands an indoor TI scan's statistics lie in (seed 201; the real bag's and the measured
// values in the test): points per scan about the real 41, the share of points near the horizon.
constexpr double kBandPointsLo = 28, kBandPointsHi = 50, kBandHorizonShare = 0.7;

float castOne(const RayCaster& caster, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  std::vector<RayHit> hits;
  caster.cast(origin.cast<float>(), {dir.normalized().cast<float>()}, 0.0f, 100.0f, hits);
  return hits[0].hit ? hits[0].range_m : 1e9f;
}

// Samples of a signal at a fixed rate: the frequency of the largest DFT magnitude in [lo, hi] Hz.
double dominantFrequencyHz(const std::vector<double>& x, double rate_hz, double lo_hz, double hi_hz) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  const double n = static_cast<double>(x.size());
  double best_f = 0.0, best = -1.0;
  for (double f = lo_hz; f <= hi_hz; f += 0.01) {
    std::complex<double> sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      sum += (x[i] - mean) * std::polar(1.0, -2.0 * kPi * f * static_cast<double>(i) / rate_hz);
    if (std::abs(sum) / n > best) best = std::abs(sum) / n, best_f = f;
  }
  return best_f;
}

}  // namespace

TEST(SimIndoor, CorridorRaysHitTheWallsFloorAndCeilingWhereTheFloorPlanPutsThem) {
  Simulator sim(indoorConfig(3));
  ASSERT_EQ(sim.world().kind, WorldKind::Indoor);
  RayCaster caster(sim.world());
  const double h = 0.5 * kCorridor, z = 1.3;
  // In the south corridor (its centre line is y = 1): the outer wall and the central block's wall
  // 1 m either side (less a wall fixture's 0.2 m at most), the floor 1.3 m below, the ceiling 1.5 m
  // above, and down the corridor the east wall 17-19 m ahead (or a fixture on the way).
  for (double x : {3.3, 8.1, 12.7, 16.4}) {
    const Eigen::Vector3d o(x, h, z);
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d dir(0.0, side, 0.0);
      const float r = castOne(caster, o, dir);
      EXPECT_LE(r, h - kHalfWall + 1e-3) << "x " << x;
      EXPECT_GE(r, h - kHalfWall - 0.21) << "x " << x;
    }
    EXPECT_NEAR(castOne(caster, o, -Eigen::Vector3d::UnitZ()), z, 1e-3);
    EXPECT_NEAR(castOne(caster, o, Eigen::Vector3d::UnitZ()), 2.8 - z, 1e-3);
    EXPECT_NEAR(castOne(caster, o, Eigen::Vector3d(1.0, 0.0, 0.02)), kW - kHalfWall - x, 0.02);
  }
}

TEST(SimIndoor, DoorOpeningsLetRaysIntoTheRooms) {
  Simulator sim(indoorConfig(3));
  RayCaster caster(sim.world());
  // Along the far corridor's centre line, rays towards the far rooms: a door lets them in (they
  // end beyond the wall, in the room), anywhere else the wall stops them at the half-width.
  const double y_far = kD - kRoomDepth, yc = y_far - 0.5 * kCorridor;
  std::vector<std::pair<double, double>> openings;  // [first, last] x seen through
  bool open = false;
  for (double x = 0.5; x < kW - 0.5; x += 0.02) {
    const float r = castOne(caster, Eigen::Vector3d(x, yc, 1.3), Eigen::Vector3d::UnitY());
    const bool through = r > 0.5 * kCorridor + 0.5;
    if (through && !open) openings.emplace_back(x, x);
    if (through) openings.back().second = x;
    if (!through) {  // the wall, or a fixture on it (at most 0.2 m deep)
      EXPECT_LE(r, 0.5 * kCorridor - kHalfWall + 1e-3) << "x " << x;
      EXPECT_GE(r, 0.5 * kCorridor - kHalfWall - 0.21) << "x " << x;
    }
    open = through;
  }
  // Four rooms 5 m wide, a 1.2 m door in the middle of each.
  ASSERT_EQ(openings.size(), 4u);
  for (std::size_t k = 0; k < openings.size(); ++k) {
    EXPECT_NEAR(openings[k].second - openings[k].first, 1.2, 0.05);
    EXPECT_NEAR(0.5 * (openings[k].first + openings[k].second), 2.5 + 5.0 * static_cast<double>(k), 0.03);
  }
  // Above the door (2.1 m) the lintel closes the wall.
  EXPECT_NEAR(castOne(caster, Eigen::Vector3d(7.5, yc, 2.4), Eigen::Vector3d::UnitY()), 0.5 * kCorridor - kHalfWall,
              1e-3);
}

TEST(SimIndoor, TheWalkedPathKeepsClearOfWallsAndFurniture) {
  for (std::int64_t seed : {3, 4, 5}) {
    Simulator sim(indoorConfig(seed));
    RayCaster caster(sim.world());
    const Trajectory& tr = sim.trajectory();
    std::vector<Eigen::Vector3f> dirs;
    for (int k = 0; k < 72; ++k)
      dirs.emplace_back(static_cast<float>(std::cos(k * kPi / 36)), static_cast<float>(std::sin(k * kPi / 36)), 0.0f);
    double closest = 1e9;
    for (double t = 0.0; t < tr.duration_s(); t += 0.1) {
      const Eigen::Vector3d p = tr.pose(t).translation();
      // The person's body and the rig: at the knees, the hips, the rig and the head.
      for (double z : {0.3, 0.9, p.z(), 1.7}) {
        std::vector<RayHit> hits;
        caster.cast(Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(z)), dirs,
                    0.0f, 50.0f, hits);
        for (const auto& hit : hits) {
          ASSERT_TRUE(hit.hit) << "a horizontal ray left the building at t " << t;
          closest = std::min<double>(closest, hit.range_m);
        }
      }
    }
    EXPECT_GE(closest, 0.3) << "seed " << seed;
    RecordProperty("closest_m_seed_" + std::to_string(seed), std::to_string(closest));
    // ... and it walks in the corridors: the path spans the floor's length.
    EXPECT_GT(tr.length_m(), 100.0);
    EXPECT_LT(tr.length_m(), 130.0);
  }
}

TEST(SimIndoor, WalkingBobsAtTheStepFrequencyAndSwaysAndStops) {
  Simulator sim(indoorConfig(3));
  const Trajectory& tr = sim.trajectory();
  ASSERT_TRUE(tr.handCarried());
  const double rate_hz = 50.0;
  std::vector<double> z_walk, roll_walk, pitch_walk;
  double still_s = 0.0, vmax = 0.0, vsum = 0.0;
  int moving = 0;
  std::vector<double> z_run;  // one uninterrupted stretch of walking, for the spectrum
  std::vector<double> z_longest;
  for (double t = 0.0; t < tr.duration_s(); t += 1.0 / rate_hz) {
    const FrameKinematics k = tr.kinematics(t);
    const double v = k.velocity_world_mps.head<2>().norm();
    const Eigen::Matrix3d R = k.T_world_frame.linear();
    if (v < 0.01) still_s += 1.0 / rate_hz;
    if (v > 0.9) {
      z_walk.push_back(k.T_world_frame.translation().z());
      roll_walk.push_back(std::atan2(R(2, 1), R(2, 2)));
      pitch_walk.push_back(-std::asin(R(2, 0)));
      z_run.push_back(z_walk.back());
      vmax = std::max(vmax, v);
      vsum += v;
      ++moving;
    } else {
      if (z_run.size() > z_longest.size()) z_longest = z_run;
      z_run.clear();
    }
  }
  auto stddev = [](const std::vector<double>& x) {
    double m = 0.0, s = 0.0;
    for (double v : x) m += v;
    m /= static_cast<double>(x.size());
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size()));
  };
  // 1.5 cm amplitude (±25 %): a standard deviation of about 1.1 cm around the 1.3 m carry height.
  EXPECT_NEAR(stddev(z_walk), 0.011, 0.004);
  EXPECT_GT(stddev(roll_walk), 1.0 * kDegToRad);  // 3.5 deg amplitude, once per stride
  EXPECT_LT(stddev(roll_walk), 4.0 * kDegToRad);
  EXPECT_GT(stddev(pitch_walk), 1.0 * kDegToRad);  // 3 deg per step, plus the hand's 3 deg wander
  EXPECT_LT(stddev(pitch_walk), 5.0 * kDegToRad);
  // One bob per 0.65 m step at 1.0-1.4 m/s: 1.5-2.2 Hz, 1.85 Hz at the nominal speed (the real TI
  // bag's accelerometer: 1.79 Hz).
  ASSERT_GT(z_longest.size(), 10 * rate_hz) << "no 10 s of uninterrupted walking";
  EXPECT_NEAR(dominantFrequencyHz(z_longest, rate_hz, 0.3, 5.0), 1.85, 0.35);
  // Walking speeds (the lateral sway adds a few cm/s), and stops: several seconds standing still
  // besides the 2 s at each end.
  EXPECT_LT(vmax, 1.55);
  EXPECT_GT(vsum / moving, 1.0);
  EXPECT_GT(still_s, 4.0 + 10.0);

  // The IMU sees the bob: its vertical specific force swings by metres per second squared while
  // walking (A (2 pi f)^2 = 2 m/s^2 at 1.85 Hz), and is gravity alone while standing at the start.
  ImuModel imu(sim.config().imu, tr, 7);
  std::vector<double> fz_walk, fz_still;
  for (std::size_t j = 0; j * 0.005 < tr.duration_s(); ++j) {
    const double t = static_cast<double>(j) * 0.005;
    ImuTruth truth;
    const rslam::ImuSample s = imu.next(static_cast<rslam::StampNs>(j) * 5000000, t, &truth);
    const double v = tr.kinematics(t).velocity_world_mps.norm();
    if (v > 0.9) fz_walk.push_back(s.accel_mps2.z());
    if (t < 1.5) fz_still.push_back(s.accel_mps2.z());
  }
  EXPECT_GT(stddev(fz_walk), 0.7);
  EXPECT_LT(stddev(fz_still), 0.05);
}

TEST(SimIndoor, SameSeedSameWalkOtherSeedDiffers) {
  Simulator a(indoorConfig(8, {{"moving_objects", std::int64_t{2}}})),
      b(indoorConfig(8, {{"moving_objects", std::int64_t{2}}})),
      c(indoorConfig(9, {{"moving_objects", std::int64_t{2}}}));
  EXPECT_EQ(a.world().mesh.vertices, b.world().mesh.vertices);
  EXPECT_EQ(a.trajectory().duration_s(), b.trajectory().duration_s());
  bool differs = a.trajectory().duration_s() != c.trajectory().duration_s();
  for (double t = 0.0; t < a.trajectory().duration_s(); t += 0.37) {
    const Eigen::Isometry3d pa = a.trajectory().pose(t), pb = b.trajectory().pose(t), pc = c.trajectory().pose(t);
    ASSERT_EQ(pa.matrix(), pb.matrix()) << "t " << t;
    differs = differs || (pa.translation() - pc.translation()).norm() > 1e-6;
  }
  EXPECT_TRUE(differs);
  for (std::size_t k : {0u, 50u, 333u}) {
    const auto sa = a.radarScan(k), sb = b.radarScan(k);
    ASSERT_EQ(sa.xyz_m, sb.xyz_m);
    ASSERT_EQ(sa.doppler_mps, sb.doppler_mps);
  }
}

TEST(SimIndoor, OutdoorWorldsKeepTheirVehicleAndAnyWorldCanBeWalked) {
  // auto: wheeled outside the indoor world; the indoor world's own default is hand-carried.
  {
    rslam::Params p = simDefaultParams();
    p.set("world", std::string("small"));
    p.set("seed", std::int64_t{3});
    Simulator sim(simConfigFromParams(p, 0));
    EXPECT_FALSE(sim.trajectory().handCarried());
    p.set("vehicle", std::string("hand_carried"));
    Simulator walked(simConfigFromParams(p, 0));
    EXPECT_TRUE(walked.trajectory().handCarried());
    EXPECT_NEAR(walked.trajectory().pose(0.0).translation().z() - sim.trajectory().pose(0.0).translation().z(), 1.3,
                0.1);
  }
  Simulator wheeled(indoorConfig(3, {{"vehicle", std::string("wheeled")}}));
  EXPECT_FALSE(wheeled.trajectory().handCarried());
  EXPECT_NEAR(wheeled.trajectory().pose(0.0).translation().z(), 0.0, 1e-9);
}

TEST(SimIndoor, TiProfileYieldsAboutTheRealBagsPointsPerScanElevationsAndSnr) {
  // ti_iwr6843 was fitted to the real TI bag on seeds 101-105 of this walk (docs/simulator.md,
  // "Fitted to the real recording indoors"); held-out seed 201, with its people, 60 s. The real
  // bag: a median of 41 points per scan, 84 % of its points within 20 degrees of the horizon, a
  // median intensity (SNR) of 10.7 dB. Measured here: 35, 88.4 %, 9.6 dB. The profile before the
  // fit gave 68 points, 32.5 % and 31.5 dB (not an SNR), so each band below fails for it.
  Simulator sim(indoorConfig(201, {{"moving_objects", std::int64_t{4}}}));
  std::vector<double> counts, snr;
  std::size_t near_horizon = 0, points = 0;
  const std::size_t scans = std::min<std::size_t>(sim.radarScanCount(), 615);  // 60 s at 10.24 Hz
  for (std::size_t k = 0; k < scans; k += 2) {
    const rslam::RadarCloud cloud = sim.radarScan(k);
    counts.push_back(static_cast<double>(cloud.size()));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = cloud.xyz_m[i].cast<double>();
      if (std::abs(std::asin(p.z() / p.norm())) <= 20.0 * kDegToRad) ++near_horizon;
      snr.push_back(cloud.power_db[i]);
      ++points;
    }
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double share = static_cast<double>(near_horizon) / static_cast<double>(points);
  std::printf("indoor ti_iwr6843 seed 201: median %.0f points per scan, %.3f within 20 deg, median SNR %.1f dB\n",
              median(counts), share, median(snr));
  EXPECT_GE(median(counts), kBandPointsLo);
  EXPECT_LE(median(counts), kBandPointsHi);
  EXPECT_GE(share, kBandHorizonShare);
  EXPECT_GE(median(snr), 8.0);
  EXPECT_LE(median(snr), 14.0);
}

TEST(SimIndoor, TiIndoorConfigRunsEndToEndWithFiniteOdometryAte) {
  const std::string config = std::string(RSLAM_SOURCE_DIR) + "/configs/radar4d/ti_indoor_sim.yaml";
  rslam::ConfigNode root = rslam::loadConfigFile(config);
  rslam::applyOverride(root, "nodes.data.params.duration_s=40");  // a shortened walk: 40 s, like the real bag
  rslam::PluginRegistry registry(rslam::PluginRegistry::defaultSearchPath(rslam::configPluginPaths(root, config)));
  rslam::PipelineSpec spec = rslam::buildPipeline(root, config, registry);
  rslam::RunOptions options;
  options.out_dir =
      (boost::filesystem::temp_directory_path() / boost::filesystem::unique_path("rslam-indoor-%%%%-%%%%")).string();
  options.quiet = true;
  const rslam::RunResult r = rslam::runPipeline(spec, registry, options);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.scans, 400u);  // 10.24 Hz for 40 s
  const YAML::Node m = YAML::LoadFile(options.out_dir + "/metrics.json");
  ASSERT_TRUE(m["odometry"]["ate_m"].IsDefined());
  ASSERT_FALSE(m["odometry"]["ate_m"].IsNull());
  const double ate = m["odometry"]["ate_m"].as<double>();
  EXPECT_TRUE(std::isfinite(ate));
  EXPECT_LT(ate, 2.0);
  boost::filesystem::remove_all(options.out_dir);
}

TEST(SimIndoor, SequenceCacheKeyHoldsTheIndoorAndWalkingParameters) {
  // The key hashes every parameter that changes the stream (sequenceKeyText), so the new ones are
  // in it by construction; this pins that a walk or a floor plan of its own is a sequence of its own.
  const std::string identity = "library 0123\n";
  auto key = [&](std::map<std::string, rslam::ParamValue> overrides) {
    rslam::Params p = simDefaultParams();
    p.set("world", std::string("indoor"));
    for (auto& [k, v] : overrides) p.set(k, v);
    return sequenceKeyText(p, 5, identity);
  };
  const std::string base = key({});
  // Doubles at full precision (canonicalValue), so only keys and exact values are looked for.
  for (const char* k : {"\nworld=\"indoor\"\n", "\nvehicle=\"auto\"\n", "\nindoor_length_m=20\n",
                        "\nwalk_bob_amplitude_m=", "\nwalk_step_length_m=", "\nwalk_roll_sway_deg=3.5\n"})
    EXPECT_NE(base.find(k), std::string::npos) << k << " not in\n" << base;
  EXPECT_NE(key({{"walk_bob_amplitude_m", 0.02}}), base);
  EXPECT_NE(key({{"indoor_door_width_m", 1.0}}), base);
  EXPECT_NE(key({{"vehicle", std::string("hand_carried")}}), base);  // the same walk, but configured otherwise
}
