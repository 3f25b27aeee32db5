// OnlineCalibration on constructed observations with known truth: a radar mounted 0.5 deg off in
// yaw whose Doppler reads 0.5 % fast (the simulator's defaults), the non-holonomic vehicle's
// velocities and registered keyframe pairs, with noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rslam/doppler/online_calibration.hpp"

using rslam::doppler::CalibrationOptions;
using rslam::doppler::OnlineCalibration;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kTrueYaw = 0.5 * kDeg;  // true mount yaw minus the configured one
constexpr double kTrueScale = 1.005;

CalibrationOptions both() {
  CalibrationOptions o;
  o.mount_yaw = o.scale = true;
  o.mount_yaw_prior_sigma_rad = 2.0 * kDeg;
  o.max_yaw_rate_radps = 5.0 * kDeg;
  return o;
}

// What the radar reports for a true radar-frame velocity v: (1 + e)·Rz(δ)ᵀ·v.
Eigen::Vector3d measured(const Eigen::Vector3d& v) {
  return kTrueScale * (Eigen::AngleAxisd(-kTrueYaw, Eigen::Vector3d::UnitZ()) * v);
}
}  // namespace

TEST(OnlineCalibration, WithoutObservationsEveryStateStaysAtItsPrior) {
  const OnlineCalibration c(both());
  EXPECT_EQ(c.scale(), 1.0);
  EXPECT_EQ(c.mountYawRad(), 0.0);
  EXPECT_NEAR(c.scaleSigma(), 0.02, 1e-12);
  EXPECT_NEAR(c.mountYawSigmaRad(), 2.0 * kDeg, 1e-12);
  EXPECT_EQ(c.correct(Eigen::Vector3d(1, 2, 3)), Eigen::Vector3d(1, 2, 3));
}

TEST(OnlineCalibration, WithoutAYawPriorTheMountIsAsConfiguredUntilTheFirstUsableScan) {
  CalibrationOptions o = both();
  o.mount_yaw_prior_sigma_rad = 0.0;  // the node's default
  OnlineCalibration c(o);
  EXPECT_EQ(c.mountYawRad(), 0.0);
  EXPECT_TRUE(std::isinf(c.mountYawSigmaRad()));
  EXPECT_TRUE(
      c.addScan(measured(Eigen::Vector3d(3, 0, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 1.0));
  EXPECT_NEAR(c.mountYawRad(), kTrueYaw, 1e-12);                        // one noise-free scan says it all
  EXPECT_NEAR(c.mountYawSigmaRad(), 0.05 / (3.0 * kTrueScale), 1e-12);  // σ_lateral / forward speed
}

TEST(OnlineCalibration, NonHolonomicScansFindTheMountYawAndIgnoreSlowOrTurningOnes) {
  OnlineCalibration c(both());
  std::mt19937 rng(7);
  std::normal_distribution<double> lateral_noise(0.0, 0.05);
  std::uniform_real_distribution<double> speed(1.5, 6.0);
  for (int i = 0; i < 20000; ++i) {
    // The base moves along its x axis (plus noise and a little slip); the radar sits at the base.
    const Eigen::Vector3d v(speed(rng), lateral_noise(rng), 0.0);
    EXPECT_TRUE(c.addScan(measured(v), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, i));
  }
  // σ of one scan 0.05 m/s over ~3.75 m/s: 0.76 deg, 20 000 scans: 0.005 deg.
  EXPECT_LT(c.mountYawSigmaRad(), 0.006 * kDeg);
  EXPECT_NEAR(c.mountYawRad(), kTrueYaw, 4.0 * c.mountYawSigmaRad());
  EXPECT_EQ(c.yawObservations(), 20000u);
  // Corrected, the velocity has no lateral part left (and the scale is untouched: no pairs yet).
  const Eigen::Vector3d corrected = c.correct(measured(Eigen::Vector3d(4.0, 0.0, 0.0)));
  EXPECT_NEAR(corrected.y(), 0.0, 4.0 * 4.0 * c.mountYawSigmaRad());
  // Too slow, turning too fast, or not finite: not used.
  EXPECT_FALSE(c.addScan(measured(Eigen::Vector3d(0.5, 0.3, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                         0.0, 1.0));
  EXPECT_FALSE(c.addScan(measured(Eigen::Vector3d(3, 1, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                         10.0 * kDeg, 1.0));
  EXPECT_FALSE(c.addScan(Eigen::Vector3d(NAN, 0, 0), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 1.0));
  EXPECT_EQ(c.yawObservations(), 20000u);
}

TEST(OnlineCalibration, TheLeverArmIsNotMistakenForAMountYaw) {
  // Radar 1.5 m ahead of the base: in a turn it moves sideways by ω × r, which the odometry
  // subtracts; given that, turning scans find the same yaw.
  OnlineCalibration c(both());
  const Eigen::Vector3d r(1.5, 0.0, 0.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d omega(0, 0, (i % 2 ? 1.0 : -3.0) * kDeg);
    const Eigen::Vector3d lever = omega.cross(r);
    const Eigen::Vector3d v_radar = Eigen::Vector3d(3.0, 0.0, 0.0) + lever;
    c.addScan(measured(v_radar), Eigen::Matrix3d::Identity(), lever, omega.z(), i);
  }
  // Left uncompensated, the lever arm would read as 0.5-1.5 deg of yaw; compensated, what is left
  // (0.002 deg) is the scale error not yet estimated, which scales the velocity the lever arm is
  // compared with.
  EXPECT_NEAR(c.mountYawRad(), kTrueYaw, 0.005 * kDeg);
}

TEST(OnlineCalibration, ARadarMountedSidewaysFindsItsYawToo) {
  // Radar looking left (configured mount yaw 90 deg), 3 deg off: the estimate is about the radar's z.
  CalibrationOptions o = both();
  o.mount_yaw_prior_sigma_rad = 10.0 * kDeg;
  OnlineCalibration c(o);
  const Eigen::Matrix3d R_br = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double yaw = 3.0 * kDeg;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d v_radar_nominal = R_br.transpose() * Eigen::Vector3d(2.0 + 0.01 * i, 0.0, 0.0);
    const Eigen::Vector3d v_est = kTrueScale * (Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * v_radar_nominal);
    c.addScan(v_est, R_br, Eigen::Vector3d::Zero(), 0.0, i);
  }
  EXPECT_NEAR(c.mountYawRad(), yaw, 1e-3 * kDeg);  // noise free: off only by the prior's pull
}

TEST(OnlineCalibration, RegisteredPairsFindTheScaleAndRejectFailedRegistrations) {
  OnlineCalibration c(both());
  std::mt19937 rng(3);
  std::normal_distribution<double> reg_noise(0.0, 0.03);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  for (int i = 0; i < 200; ++i) {
    const double h = heading(rng);
    const Eigen::Vector3d t(10.0 * std::cos(h), 10.0 * std::sin(h), 0.0);  // true pair displacement
    const Eigen::Vector3d lever(0.02, -0.01, 0.0);                         // lever-arm part (not scaled)
    // The Doppler's displacement: (1 + e)·(t + lever) without 1/k; the odometry's is that / k − lever.
    const Eigen::Vector3d unscaled = kTrueScale * (t + lever);
    const Eigen::Vector3d registered = t + Eigen::Vector3d(reg_noise(rng), reg_noise(rng), 0.0);
    EXPECT_TRUE(c.addPair(unscaled, lever, registered, 10.0 * i));
  }
  EXPECT_NEAR(c.scale(), kTrueScale, 2e-4);
  EXPECT_LT(c.scaleSigma(), 5e-4);
  // A registration 20 % short is a failure, not a scale error.
  EXPECT_FALSE(c.addPair(Eigen::Vector3d(10.05, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(8.0, 0, 0), 2000.0));
  EXPECT_EQ(c.rejectedScalePairs(), 1u);
  EXPECT_EQ(c.scalePairs(), 200u);
}

TEST(OnlineCalibration, FrozenAfterTheConfiguredDistance) {
  CalibrationOptions o = both();
  o.freeze_after_m = 100.0;
  OnlineCalibration c(o);
  EXPECT_TRUE(
      c.addScan(measured(Eigen::Vector3d(3, 0, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 50.0));
  const double yaw = c.mountYawRad();
  EXPECT_FALSE(
      c.addScan(measured(Eigen::Vector3d(3, 0, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 150.0));
  EXPECT_FALSE(c.addPair(Eigen::Vector3d(10.05, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 0, 0), 150.0));
  EXPECT_EQ(c.mountYawRad(), yaw);
  EXPECT_EQ(c.scale(), 1.0);
}

TEST(OnlineCalibration, StatesThatAreOffAreNotEstimated) {
  CalibrationOptions o = both();
  o.scale = false;
  OnlineCalibration c(o);
  EXPECT_FALSE(c.addPair(Eigen::Vector3d(10.05, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 0, 0), 1.0));
  o = both();
  o.mount_yaw = false;
  OnlineCalibration d(o);
  EXPECT_FALSE(
      d.addScan(measured(Eigen::Vector3d(3, 0, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 1.0));
}

TEST(OnlineCalibration, AResidualGateKeepsAnOutlierScanFromMovingTheYaw) {
  CalibrationOptions o = both();
  o.max_yaw_residual_rad = 3.0 * kDeg;
  OnlineCalibration gated(o), open(both());
  for (int i = 0; i < 100; ++i)
    for (OnlineCalibration* c : {&gated, &open})
      c->addScan(measured(Eigen::Vector3d(3, 0, 0)), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, i);
  // A fast scan whose velocity points 20 deg sideways (a mover outvoted the static world).
  const Eigen::Vector3d wild =
      measured(Eigen::AngleAxisd(20.0 * kDeg, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(8, 0, 0));
  const double before = gated.mountYawRad();
  EXPECT_FALSE(gated.addScan(wild, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 100.0));
  EXPECT_TRUE(open.addScan(wild, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.0, 100.0));
  EXPECT_EQ(gated.rejectedYawScans(), 1u);
  EXPECT_EQ(gated.mountYawRad(), before);
  EXPECT_GT(std::abs(open.mountYawRad() - before), 0.1 * kDeg);  // ungated, one scan moved it
}

// The simulated mine's scale pairs (seed 290's calibration_pairs.csv): most registrations agree
// with the true scale to a few tenths of a percent, a quarter come out 5-30 % short (a tunnel
// registration sliding along its axis), and here the first ones are 4-7.5 % short. The gate about
// the current estimate locks onto them; the gate about the prior cannot move.
TEST(OnlineCalibration, AGateAboutThePriorIsNotLockedByWrongFirstPairs) {
  CalibrationOptions o = both();
  o.mount_yaw = false;
  OnlineCalibration about_estimate(o);
  o.pair_gate = rslam::doppler::PairGate::prior;
  OnlineCalibration about_prior(o);
  std::mt19937 rng(7);
  std::normal_distribution<double> reg_noise(0.0, 0.03);
  std::uniform_real_distribution<double> shortfall(0.05, 0.3);
  const auto pair = [&](double short_fraction, double distance_m) {
    const Eigen::Vector3d t(10.0, 0.0, 0.0);
    const Eigen::Vector3d unscaled = kTrueScale * t;
    const Eigen::Vector3d registered =
        (1.0 - short_fraction) * t + Eigen::Vector3d(reg_noise(rng), reg_noise(rng), 0.0);
    about_estimate.addPair(unscaled, Eigen::Vector3d::Zero(), registered, distance_m);
    about_prior.addPair(unscaled, Eigen::Vector3d::Zero(), registered, distance_m);
  };
  // Each within the gate of the estimate before it: 4 % short, then 5.5, 6.5 and 7.5 %.
  pair(0.04, 10.0);
  for (int i = 0; i < 3; ++i) pair(0.055 + 0.01 * i, 20.0 + 10.0 * i);
  for (int i = 0; i < 200; ++i) pair(i % 4 == 0 ? shortfall(rng) : 0.0, 50.0 + 10.0 * i);
  EXPECT_GT(about_estimate.scale(), 1.05);  // locked: the right pairs are > 5 % off its estimate
  EXPECT_NEAR(about_prior.scale(), kTrueScale, 1e-3);
  EXPECT_GT(about_prior.scalePairs(), 145u);  // the 150 right ones and the first (4 % short)
  EXPECT_LT(about_prior.scalePairs(), 155u);
  // Across the motion the scale predicts nothing: a pair 1 m sideways of a 10 m displacement is a
  // failed registration whatever the scale.
  const std::size_t rejected = about_prior.rejectedScalePairs();
  EXPECT_FALSE(
      about_prior.addPair(Eigen::Vector3d(10.05, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 1, 0), 3000.0));
  EXPECT_EQ(about_prior.rejectedScalePairs(), rejected + 1);
}
