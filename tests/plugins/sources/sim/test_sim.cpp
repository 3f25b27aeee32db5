// Tests of the radar + IMU simulator (rslam_sim): determinism, route geometry, point density,
// Doppler physics, IMU consistency, mine revisits, invariance to a rotation of the world, stream
// order and the parameter schema.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rslam/sim/params.hpp"
#include "rslam/sim/simulator.hpp"
#include "rslam/sim/spinning.hpp"

using namespace rslam::sim;

namespace {

SimConfig configFor(const std::string& world, std::int64_t seed,
                    std::map<std::string, rslam::ParamValue> overrides = {}) {
  rslam::Params p = simDefaultParams();
  p.set("world", world);
  p.set("seed", seed);
  for (auto& [k, v] : overrides) {
    if (!p.has(k)) throw std::logic_error("unknown parameter " + k);
    p.set(k, v);
  }
  return simConfigFromParams(p, 0);
}

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
double wrapPi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// One simulator per world for the read-only tests (the forest takes a few seconds to build).
Simulator& shared(const std::string& world) {
  static std::map<std::string, std::unique_ptr<Simulator>> cache;
  auto& s = cache[world];
  if (!s) s = std::make_unique<Simulator>(configFor(world, 11));
  return *s;
}

}  // namespace

TEST(SimDeterminism, SameSeedSameScansOtherSeedDiffers) {
  Simulator a(configFor("small", 5)), b(configFor("small", 5)), c(configFor("small", 6));
  for (std::size_t k : {0u, 1u, 2u, 40u}) {
    const auto ca = a.radarScan(k), cb = b.radarScan(k);
    ASSERT_EQ(ca.size(), cb.size());
    for (std::size_t i = 0; i < ca.size(); ++i) {
      ASSERT_EQ(ca.xyz_m[i], cb.xyz_m[i]);
      ASSERT_EQ(ca.doppler_mps[i], cb.doppler_mps[i]);
      ASSERT_EQ(ca.power_db[i], cb.power_db[i]);
    }
    EXPECT_EQ(ca.extra.at("range"), cb.extra.at("range"));
  }
  // A scan does not depend on which scans were simulated before it.
  Simulator d(configFor("small", 5));
  EXPECT_EQ(d.radarScan(40).xyz_m, a.radarScan(40).xyz_m);

  const auto c0 = c.radarScan(40), a0 = a.radarScan(40);
  bool differs = c0.size() != a0.size();
  for (std::size_t i = 0; !differs && i < a0.size(); ++i) differs = c0.xyz_m[i] != a0.xyz_m[i];
  EXPECT_TRUE(differs);
  EXPECT_NE(a.world().mesh.vertices.size() == c.world().mesh.vertices.size() &&
                a.world().mesh.vertices == c.world().mesh.vertices,
            true);

  // The message stream (IMU included) is identical too.
  rslam::Message ma, mb;
  std::size_t pa = 0, pb = 0;
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(a.next(ma, pa));
    ASSERT_TRUE(b.next(mb, pb));
    ASSERT_EQ(pa, pb);
    ASSERT_EQ(ma.stamp_ns, mb.stamp_ns);
    if (const auto* ia = ma.get<rslam::ImuSample>()) {
      const auto* ib = mb.get<rslam::ImuSample>();
      ASSERT_EQ(ia->gyro_radps, ib->gyro_radps);
      ASSERT_EQ(ia->accel_mps2, ib->accel_mps2);
      ASSERT_TRUE(ia->orientation->coeffs() == ib->orientation->coeffs());
    }
  }
}

TEST(SimRoute, SmallLoopCloses) {
  Simulator& sim = shared("small");
  const auto& tr = sim.trajectory();
  const Eigen::Vector3d start = tr.pose(0).translation(), end = tr.pose(tr.duration_s()).translation();
  EXPECT_LT((start - end).norm(), 1.0);
  // Two laps of the 100 m loop; the driver cuts the curves a little.
  EXPECT_NEAR(tr.length_m(), 200.0, 10.0);
  // Halfway through, the vehicle is back at the start (end of lap 1), and in between it is not.
  double min_mid = 1e9, max_far = 0;
  for (double t = 0; t < tr.duration_s(); t += 0.5) {
    const double s = tr.distanceAt(t), d = (tr.pose(t).translation() - start).norm();
    if (std::abs(s - tr.length_m() / 2) < 3.0) min_mid = std::min(min_mid, d);
    max_far = std::max(max_far, d);
  }
  EXPECT_LT(min_mid, 3.5);
  EXPECT_GT(max_far, 20.0);
  // Speeds of a ground robot: 1-2 m/s cruise, never faster than the limit.
  double vmax = 0, vsum = 0;
  int n = 0;
  for (double t = 5; t < tr.duration_s() - 5; t += 1.0) {
    const double v = tr.kinematics(t).velocity_world_mps.norm();
    vmax = std::max(vmax, v);
    vsum += v;
    ++n;
  }
  EXPECT_LE(vmax, 2.0 + 1e-3);
  EXPECT_GT(vsum / n, 1.0);
}

TEST(SimRoute, ForestAndMineLengths) {
  EXPECT_NEAR(shared("forest").trajectory().length_m(), 1800.0, 60.0);
  const double mine = shared("mine").trajectory().length_m();
  EXPECT_GT(mine, 1000.0);
  EXPECT_LT(mine, 2200.0);
}

TEST(SimRadar, ForestPointsPerScanInBand) {
  Simulator& sim = shared("forest");
  std::vector<double> counts, outliers;
  const std::size_t n = sim.radarScanCount();
  for (std::size_t k = 25; k < n; k += n / 40) {
    ScanTruth truth;
    const auto c = sim.radarScan(k, &truth);
    c.checkConsistent();
    counts.push_back(static_cast<double>(c.size()));
    const auto bad =
        std::count_if(truth.labels.begin(), truth.labels.end(), [](PointLabel l) { return l != PointLabel::Static; });
    outliers.push_back(static_cast<double>(bad) / static_cast<double>(c.size()));
    // Field of view and range.
    for (std::size_t i = 0; i < c.size(); i += 97) {
      const Eigen::Vector3f p = c.xyz_m[i];
      EXPECT_LT(p.norm(), 50.0 + 1.0);
      EXPECT_NEAR(c.extra.at("range")[i], p.norm(), 1e-3);
    }
  }
  const double med = median(counts);
  EXPECT_GE(med, 5000.0);
  EXPECT_LE(med, 10000.0);
  const double med_out = median(outliers);
  EXPECT_GE(med_out, 0.10);
  EXPECT_LE(med_out, 0.20);
}

TEST(SimRadar, GroundAsStrongAsOtherTargets) {
  Simulator& sim = shared("forest");
  std::vector<double> ground, other;
  for (std::size_t k = 100; k < sim.radarScanCount(); k += 500) {
    ScanTruth truth;
    const auto c = sim.radarScan(k, &truth);
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (truth.labels[i] != PointLabel::Static) continue;
      (truth.materials[i] == Material::Ground ? ground : other).push_back(c.power_db[i]);
    }
  }
  ASSERT_GT(ground.size(), 1000u);
  ASSERT_GT(other.size(), 1000u);
  // A power threshold cannot separate the ground from the trees.
  EXPECT_LT(std::abs(median(ground) - median(other)), 4.0);
}

// Least-squares ego velocity from static points: doppler_i = -(1 + scale) d_i · v.
TEST(SimRadar, StaticDopplerMatchesSensorVelocity) {
  for (const double sign : {1.0, -1.0}) {
    Simulator sim(configFor("small", 3, {{"radar_doppler_sign", sign}}));
    int checked = 0;
    for (std::size_t k : {200u, 420u, 777u}) {
      ScanTruth truth;
      const auto c = sim.radarScan(k, &truth);
      Eigen::MatrixXd A(c.size(), 3);
      Eigen::VectorXd b(c.size());
      int m = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (truth.labels[i] != PointLabel::Static) continue;
        A.row(m) = -c.xyz_m[i].cast<double>().normalized().transpose();
        b(m) = sign * c.doppler_mps[i];
        ++m;
      }
      ASSERT_GT(m, 1000);
      const Eigen::Vector3d v = A.topRows(m).colPivHouseholderQr().solve(b.head(m));
      const Eigen::Vector3d v_true = truth.velocity_sensor_mps;
      ASSERT_GT(v_true.norm(), 0.5) << "scan " << k << " is not moving";
      // Within the noise (0.1 m/s per point over thousands of points) plus the 0.5 % scale error.
      EXPECT_LT((v - (1.0 + sim.config().radar.doppler_scale_error) * v_true).norm(), 0.03)
          << v.transpose() << " vs " << v_true.transpose();
      EXPECT_NEAR(v.norm() / v_true.norm(), 1.005, 0.01);
      ++checked;
    }
    EXPECT_EQ(checked, 3);
  }
}

TEST(SimRadar, OutliersAreInconsistentAndMoversCarryVelocity) {
  Simulator& sim = shared("mine");
  double ghost_res = 0, static_res = 0;
  int ng = 0, ns = 0;
  for (std::size_t k = 300; k < sim.radarScanCount(); k += 1500) {
    ScanTruth truth;
    const auto c = sim.radarScan(k, &truth);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double pred = -c.xyz_m[i].cast<double>().normalized().dot(truth.velocity_sensor_mps);
      const double r = std::abs(c.doppler_mps[i] - pred);
      if (truth.labels[i] == PointLabel::Ghost) {
        ghost_res += r;
        ++ng;
      }
      if (truth.labels[i] == PointLabel::Static) {
        static_res += r;
        ++ns;
      }
    }
  }
  ASSERT_GT(ng, 100);
  EXPECT_LT(static_res / ns, 0.15);
  EXPECT_GT(ghost_res / ng, 2.0 * static_res / ns);
}

TEST(SimImu, GyroIntegratesToGroundTruthYaw) {
  Simulator& sim = shared("small");
  ImuModel imu(sim.config().imu, sim.trajectory(), 99);
  const double rate = sim.config().imu.rate_hz, dt = 1.0 / rate;
  const auto T_bi = imu.T_base_imu();
  const double t0 = 20.0, window = 10.0;
  // Fast-forward to t0 (the bias processes are sequential).
  std::size_t j = 0;
  for (; j < static_cast<std::size_t>(t0 * rate); ++j) imu.next(0, j * dt);
  Eigen::Matrix3d R = (sim.trajectory().pose(j * dt) * T_bi).linear();
  const double yaw0 = yawOf(R);
  for (std::size_t n = 0; n < static_cast<std::size_t>(window * rate); ++n, ++j) {
    const auto s = imu.next(0, j * dt);
    const Eigen::Vector3d w = s.gyro_radps * dt;
    if (w.norm() > 0) R = R * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  }
  const Eigen::Matrix3d R_true = (sim.trajectory().pose(j * dt) * T_bi).linear();
  const double true_change = wrapPi(yawOf(R_true) - yaw0);
  ASSERT_GT(std::abs(true_change), 5.0 * kDegToRad) << "window without turning";
  // Bound: 3 sigma of the in-run bias (18 deg/h) over the window plus 3 sigma of the white noise.
  const auto& c = sim.config().imu;
  const double bound = 3.0 * c.gyro_bias_stability_deg_per_h / 3600.0 * window +
                       3.0 * c.gyro_noise_density_dps_per_sqrt_hz * std::sqrt(window) + 0.05;
  EXPECT_LT(std::abs(wrapPi(yawOf(R) - yawOf(R_true))) / kDegToRad, bound);
}

TEST(SimImu, StandstillAndAhrs) {
  Simulator& sim = shared("forest");
  ImuModel imu(sim.config().imu, sim.trajectory(), 5);
  const double dt = 1.0 / sim.config().imu.rate_hz;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  const int n = static_cast<int>(1.0 / dt);
  for (int j = 0; j < n; ++j) f += imu.next(0, j * dt).accel_mps2 / n;
  EXPECT_NEAR(f.norm(), kGravity_mps2, 0.01);  // at rest: specific force = gravity
  // Over the whole run the AHRS roll/pitch stay good while its yaw drifts.
  double max_tilt_err = 0, final_yaw_err = 0;
  ImuTruth truth;
  const std::size_t total = static_cast<std::size_t>(sim.duration_s() / dt);
  for (std::size_t j = n; j < total; ++j) {
    const auto s = imu.next(0, j * dt, &truth);
    if (j % 200) continue;
    const Eigen::Matrix3d E = s.orientation->toRotationMatrix() * truth.orientation_true.toRotationMatrix().transpose();
    const Eigen::Vector3d z_err = E * Eigen::Vector3d::UnitZ();
    max_tilt_err = std::max(max_tilt_err, std::acos(std::min(1.0, z_err.z())));
    final_yaw_err = yawOf(E);
  }
  EXPECT_LT(max_tilt_err / kDegToRad, 2.5);  // ~0.5 deg sigma
  EXPECT_GT(std::abs(final_yaw_err), 1e-4);  // drifts (unreferenced heading)
  EXPECT_LT(std::abs(final_yaw_err) / kDegToRad, 30.0);
}

TEST(SimMine, OppositeAndSameDirectionRevisits) {
  Simulator& sim = shared("mine");
  const auto& tr = sim.trajectory();
  struct P {
    double t, s, yaw;
    Eigen::Vector3d p;
  };
  std::vector<P> poses;
  for (double t = 0; t < tr.duration_s(); t += 2.0) {
    const auto T = tr.pose(t);
    poses.push_back({t, tr.distanceAt(t), yawOf(T.linear()), T.translation()});
  }
  int opposite = 0, same = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (std::size_t j = i + 1; j < poses.size(); ++j) {
      if (poses[j].s - poses[i].s < 100.0) continue;  // a real revisit, not the same pass
      if ((poses[i].p - poses[j].p).norm() > 3.0) continue;
      const double dyaw = std::abs(wrapPi(poses[i].yaw - poses[j].yaw));
      if (dyaw > 150.0 * kDegToRad) ++opposite;
      if (dyaw < 30.0 * kDegToRad) ++same;
    }
  EXPECT_GT(opposite, 50);  // long stretches driven in reverse
  EXPECT_GT(same, 10);
  // Tunnels 4-6 m wide: the radar sees walls on both sides close by.
  ScanTruth truth;
  const auto c = sim.radarScan(sim.radarScanCount() / 5, &truth);
  int wall = 0;
  for (auto m : truth.materials) wall += m == Material::Wall;
  EXPECT_GT(wall, static_cast<int>(c.size() / 3));
}

TEST(SimInvariance, RotatedWorldGivesSameScans) {
  const std::map<std::string, rslam::ParamValue> quiet = {
      {"radar_range_noise_m", 0.0},     {"radar_azimuth_noise_deg", 0.0}, {"radar_elevation_noise_deg", 0.0},
      {"radar_doppler_noise_mps", 0.0}, {"radar_power_noise_db", 0.0},    {"radar_clutter_fraction", 0.0}};
  auto with = [&](double yaw_deg, bool noise_free) {
    auto o = noise_free ? quiet : std::map<std::string, rslam::ParamValue>{};
    o["world_yaw_deg"] = yaw_deg;
    return configFor("small", 4, o);
  };
  for (const bool noise_free : {true, false}) {
    Simulator a(with(0.0, noise_free)), b(with(37.0, noise_free));
    // Ground truth is rotated by the yaw...
    const auto Ta = a.trajectory().pose(30.0), Tb = b.trajectory().pose(30.0);
    const Eigen::AngleAxisd Rz(37.0 * kDegToRad, Eigen::Vector3d::UnitZ());
    EXPECT_LT((Rz * Ta.translation() - Tb.translation()).norm(), 1e-6);
    // ...and the scans in the sensor frame are the same.
    for (std::size_t k : {100u, 300u}) {
      const auto ca = a.radarScan(k), cb = b.radarScan(k);
      EXPECT_NEAR(static_cast<double>(ca.size()), static_cast<double>(cb.size()), 0.02 * ca.size());
      // Nearest neighbour of each point of a in b (brute force over a subsample).
      std::vector<double> nn, ddop;
      for (std::size_t i = 0; i < ca.size(); i += 7) {
        double best = 1e9;
        std::size_t bj = 0;
        for (std::size_t j = 0; j < cb.size(); ++j) {
          const double d = (ca.xyz_m[i] - cb.xyz_m[j]).squaredNorm();
          if (d < best) {
            best = d;
            bj = j;
          }
        }
        nn.push_back(std::sqrt(best));
        ddop.push_back(std::abs(ca.doppler_mps[i] - cb.doppler_mps[bj]));
      }
      if (noise_free) {
        // Identical up to float rounding, except rays that graze an edge.
        const auto close = std::count_if(nn.begin(), nn.end(), [](double d) { return d < 1e-3; });
        EXPECT_GT(static_cast<double>(close) / nn.size(), 0.97);
        EXPECT_LT(median(ddop), 1e-3);
      } else {
        EXPECT_LT(median(nn), 0.5);
        EXPECT_LT(median(ddop), 0.3);
      }
    }
  }
}

TEST(SimStream, OrderedPortsAndProgress) {
  Simulator sim(configFor("small", 2, {{"duration_s", 3.0}, {"spinning", true}}));
  rslam::Message m;
  std::size_t port = 0;
  rslam::StampNs last = 0;
  double last_progress = 0;
  std::map<std::size_t, int> count;
  std::set<rslam::StampNs> gt_stamps;
  while (sim.next(m, port)) {
    EXPECT_GE(m.stamp_ns, last);
    last = m.stamp_ns;
    ++count[port];
    switch (port) {
      case kPortRadar:
        EXPECT_EQ(m.kind(), rslam::DataKind::RadarCloud);
        break;
      case kPortImu:
        EXPECT_EQ(m.kind(), rslam::DataKind::Imu);
        break;
      case kPortGroundTruth:
        EXPECT_EQ(m.kind(), rslam::DataKind::GroundTruth);
        EXPECT_TRUE(gt_stamps.insert(m.stamp_ns).second) << "duplicate ground truth stamp";
        break;
      case kPortPolar: {
        EXPECT_EQ(m.kind(), rslam::DataKind::PolarScan);
        const auto* p = m.get<rslam::PolarScan>();
        EXPECT_EQ(p->rows(), 400);
        EXPECT_EQ(p->bins, 3768);
        EXPECT_GT(p->azimuth_stamp_ns.back(), p->azimuth_stamp_ns.front());  // motion distortion
        // Mostly receiver noise (10 dB = 25 units), with targets well above CFEAR's z_min = 60.
        std::vector<double> pw(p->power.begin(), p->power.end());
        const double max_pw = *std::max_element(pw.begin(), pw.end());
        EXPECT_NEAR(median(pw), 25.0, 6.0);
        EXPECT_GT(max_pw, 80.0);
        std::size_t strong = 0;
        for (int r = 0; r < p->rows(); ++r) {
          int row_strong = 0;
          for (int b = 0; b < p->bins; ++b) row_strong += p->at(r, b) > 60.0f;
          strong += row_strong > 0;
        }
        EXPECT_GT(strong, 200u);  // most azimuths see something
        break;
      }
      default:
        ADD_FAILURE() << "unknown port";
    }
    EXPECT_GE(sim.progress(), last_progress);
    last_progress = sim.progress();
  }
  EXPECT_DOUBLE_EQ(sim.progress(), 1.0);
  EXPECT_EQ(count[kPortRadar], 31);
  EXPECT_EQ(count[kPortImu], 601);
  EXPECT_EQ(count[kPortGroundTruth], 601);  // radar stamps coincide with IMU stamps
  EXPECT_EQ(count[kPortPolar], 12);
}

TEST(SimSchema, EveryParameterDocumentedAndDefaultsValid) {
  const auto schema = simParamSchema();
  EXPECT_GT(schema.specs().size(), 80u);
  for (const auto& s : schema.specs()) {
    EXPECT_FALSE(s.description.empty()) << s.key;
    if (const auto* d = std::get_if<double>(&s.default_value)) {
      if (s.min) {
        EXPECT_GE(*d, *s.min) << s.key;
      }
      if (s.max) {
        EXPECT_LE(*d, *s.max) << s.key;
      }
    }
    if (const auto* i = std::get_if<std::int64_t>(&s.default_value)) {
      if (s.min) {
        EXPECT_GE(static_cast<double>(*i), *s.min) << s.key;
      }
      if (s.max) {
        EXPECT_LE(static_cast<double>(*i), *s.max) << s.key;
      }
    }
  }
  // `seed` at its default derives from the run seed; otherwise the parameter wins.
  auto p = simDefaultParams();
  EXPECT_EQ(simConfigFromParams(p, 1234).seed, 1234u);
  p.set("seed", std::int64_t{5});
  EXPECT_EQ(simConfigFromParams(p, 1234).seed, 5u);
  // Defaults documented in the brief.
  const SimConfig c = simConfigFromParams(simDefaultParams(), 0);
  EXPECT_DOUBLE_EQ(c.radar.max_range_m, 50.0);
  EXPECT_NEAR(c.radar.azimuth_fov_rad, 100.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(c.radar.elevation_fov_rad, 30.0 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(c.imu.rate_hz, 200.0);
  EXPECT_FALSE(c.radar.hugin_frame);
  EXPECT_FALSE(c.spinning.enabled);
  // Mounts: list parameters (degrees for *_rpy_deg) read into SimConfig's vectors, 3 values each.
  EXPECT_EQ(c.radar.mount_xyz_m, SimConfig{}.radar.mount_xyz_m);
  EXPECT_EQ(c.spinning.mount_xyz_m, SimConfig{}.spinning.mount_xyz_m);
  p = simDefaultParams();
  p.set("imu_mount_rpy_deg", std::vector<double>{0.0, 0.0, -90.0});
  EXPECT_NEAR(simConfigFromParams(p, 0).imu.mount_rpy_rad.z(), -kPi / 2.0, 1e-12);
  p.set("spinning_mount_xyz_m", std::vector<double>{1.0, 2.0});
  EXPECT_THROW(simConfigFromParams(p, 0), std::invalid_argument);
}

TEST(SimRadar, HuginFrameIsYForward) {
  Simulator a(configFor("small", 8)), b(configFor("small", 8, {{"hugin_frame", true}}));
  const auto ca = a.radarScan(50), cb = b.radarScan(50);
  ASSERT_EQ(ca.size(), cb.size());
  EXPECT_EQ(cb.frame_id, "hugin_raf_1");
  for (std::size_t i = 0; i < ca.size(); i += 13) {
    EXPECT_FLOAT_EQ(cb.xyz_m[i].y(), ca.xyz_m[i].x());   // y_hugin = x_std
    EXPECT_FLOAT_EQ(cb.xyz_m[i].x(), -ca.xyz_m[i].y());  // x_hugin = -y_std
  }
}

// radar_calibration_errors: drawn — each seed its own Doppler scale and mount yaw errors within the
// documented ranges, the same for the same seed; fixed keeps the configured values.
TEST(SimCalibrationErrors, DrawnPerSeedWithinTheirRangesFixedAsConfigured) {
  const auto drawn = [](int seed) {
    return Simulator(configFor("small", seed, {{"radar_calibration_errors", std::string("drawn")}})).config().radar;
  };
  const RadarConfig a = drawn(201), b = drawn(202), a2 = drawn(201);
  EXPECT_EQ(a.doppler_scale_error, a2.doppler_scale_error);
  EXPECT_EQ(a.yaw_misalignment_rad, a2.yaw_misalignment_rad);
  EXPECT_NE(a.doppler_scale_error, b.doppler_scale_error);
  EXPECT_NE(a.yaw_misalignment_rad, b.yaw_misalignment_rad);
  for (int seed = 201; seed <= 210; ++seed) {
    const RadarConfig r = drawn(seed);
    EXPECT_LE(std::abs(r.doppler_scale_error), 0.01);
    EXPECT_LE(std::abs(r.yaw_misalignment_rad), 1.0 * kDegToRad);
  }
  const RadarConfig fixed = Simulator(configFor("small", 201, {})).config().radar;
  EXPECT_EQ(fixed.doppler_scale_error, 0.005);
  EXPECT_NEAR(fixed.yaw_misalignment_rad, 0.5 * kDegToRad, 1e-15);
}
