// Doppler ego-velocity: recovery with outliers under both sign conventions, the documented
// statuses for bad input, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rslam/doppler/ego_velocity.hpp"

using rslam::RadarCloud;
using namespace rslam::doppler;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct SyntheticScan {
  RadarCloud cloud;
  std::vector<bool> is_static;
};

// Points spread over the default field of view; static ones carry the exact Doppler of sensor
// velocity v_s plus noise, outliers a random Doppler (movers, ghosts). `sign` flips the reported
// convention as a sensor with approaching-positive Doppler would.
SyntheticScan makeScan(const Eigen::Vector3d& v_s, int n, double outlier_fraction, std::uint64_t seed,
                       double noise_mps = 0.02, int sign = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> az(-50 * kDeg, 50 * kDeg), el(-20 * kDeg, 20 * kDeg), range(2.0, 80.0),
      u01(0.0, 1.0), wild(-15.0, 15.0);
  std::normal_distribution<double> noise(0.0, noise_mps);
  SyntheticScan s;
  for (int i = 0; i < n; ++i) {
    const double a = az(rng), e = el(rng), r = range(rng);
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const bool stat = u01(rng) >= outlier_fraction;
    const double vr = stat ? -d.dot(v_s) + noise(rng) : wild(rng);
    s.cloud.push_back((r * d).cast<float>(), static_cast<float>(sign * vr), 20.0f);
    s.is_static.push_back(stat);
  }
  return s;
}

}  // namespace

TEST(EgoVelocity, RecoversVelocityWithFortyPercentOutliers) {
  const Eigen::Vector3d v_true(3.0, -0.8, 0.3);
  const auto scan = makeScan(v_true, 600, 0.4, 11);
  const auto r = estimateEgoVelocity(scan.cloud, EgoVelocityOptions{});
  ASSERT_EQ(r.status, EgoVelocityStatus::Ok);
  // z is the weakly observed axis (±20° elevation); the covariance must say so and cover the error.
  EXPECT_LT((r.velocity_mps - v_true).head<2>().norm(), 0.02);
  EXPECT_LT((r.velocity_mps - v_true).norm(), 0.05);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(r.velocity_mps(i) - v_true(i)), 4.0 * std::sqrt(r.covariance(i, i)));
  EXPECT_GT(r.covariance(2, 2), r.covariance(0, 0));
  EXPECT_TRUE(r.covariance.allFinite());
  EXPECT_GT(r.covariance.determinant(), 0.0);
  // The noise (0.02) plus the few outliers that fall inside the ±0.5 m/s band by chance.
  EXPECT_GT(r.sigma_mps, 0.015);
  EXPECT_LT(r.sigma_mps, 0.1);
  // Nearly every static point is an inlier; outliers only by chance (Doppler within ±0.5 m/s).
  std::size_t static_inliers = 0, outlier_inliers = 0, statics = 0;
  for (bool s : scan.is_static) statics += s;
  for (auto i : r.inliers) (scan.is_static[i] ? static_inliers : outlier_inliers)++;
  EXPECT_GE(static_inliers, statics - 2);
  EXPECT_LT(outlier_inliers, 0.1 * (600 - statics));
}

TEST(EgoVelocity, OppositeSignConvention) {
  const Eigen::Vector3d v_true(-1.5, 2.0, 0.0);
  const auto scan = makeScan(v_true, 500, 0.4, 12, 0.02, -1);
  EgoVelocityOptions o;
  o.doppler_sign = -1;
  const auto r = estimateEgoVelocity(scan.cloud, o);
  ASSERT_EQ(r.status, EgoVelocityStatus::Ok);
  EXPECT_LT((r.velocity_mps - v_true).norm(), 0.02);
  // Read with the wrong convention the same scan gives the opposite velocity.
  const auto wrong = estimateEgoVelocity(scan.cloud, EgoVelocityOptions{});
  ASSERT_EQ(wrong.status, EgoVelocityStatus::Ok);
  EXPECT_LT((wrong.velocity_mps + v_true).norm(), 0.02);
}

TEST(EgoVelocity, ForwardMotionMeansApproachingPoints) {
  // The SDK convention: a point straight ahead of a sensor moving forward approaches (v_r < 0).
  RadarCloud c;
  for (int i = 0; i < 50; ++i) {
    const double a = (-40 + 80.0 * i / 49) * kDeg, e = ((i % 5) - 2) * 8 * kDeg;
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    c.push_back((10.0 * d).cast<float>(), static_cast<float>(-2.0 * d.x()), 30.f);
  }
  const auto r = estimateEgoVelocity(c, EgoVelocityOptions{});
  ASSERT_EQ(r.status, EgoVelocityStatus::Ok);
  EXPECT_NEAR(r.velocity_mps.x(), 2.0, 1e-4);
  EXPECT_NEAR(r.velocity_mps.y(), 0.0, 1e-4);
  EXPECT_EQ(r.inliers.size(), 50u);
}

TEST(EgoVelocity, TooFewPoints) {
  auto scan = makeScan(Eigen::Vector3d(1, 0, 0), 2, 0.0, 1);
  auto r = estimateEgoVelocity(scan.cloud, EgoVelocityOptions{});
  EXPECT_EQ(r.status, EgoVelocityStatus::TooFewPoints);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.velocity_mps.allFinite());
  EXPECT_TRUE(r.inliers.empty());

  r = estimateEgoVelocity(RadarCloud{}, EgoVelocityOptions{});
  EXPECT_EQ(r.status, EgoVelocityStatus::TooFewPoints);

  // Many points, but all removed by the pre-filters (weak, behind, too close, NaN).
  RadarCloud c;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 20; ++i) {
    c.push_back(Eigen::Vector3f(10.f, 0.f, 0.f), -1.f, 5.f);    // weak
    c.push_back(Eigen::Vector3f(-10.f, 1.f, 0.f), -1.f, 20.f);  // behind
    c.push_back(Eigen::Vector3f(0.5f, 0.f, 0.f), -1.f, 20.f);   // closer than 1 m
    c.push_back(Eigen::Vector3f(nan, 0.f, 0.f), -1.f, 20.f);    // NaN point
    c.push_back(Eigen::Vector3f(10.f, 0.f, 0.f), nan, 20.f);    // NaN Doppler
    c.push_back(Eigen::Vector3f(10.f, 0.f, 10.f), -1.f, 20.f);  // 45° elevation
    c.push_back(Eigen::Vector3f(10.f, 20.f, 0.f), -1.f, nan);   // NaN power, 63° azimuth
  }
  r = estimateEgoVelocity(c, EgoVelocityOptions{});
  EXPECT_EQ(r.status, EgoVelocityStatus::TooFewPoints);
  EXPECT_EQ(r.valid_points, 0u);
  EXPECT_TRUE(r.velocity_mps.allFinite());
  EXPECT_TRUE(r.covariance.allFinite());
}

TEST(EgoVelocity, AllOutliersGiveNoConsensus) {
  const auto scan = makeScan(Eigen::Vector3d(2, 0, 0), 300, 1.0, 5);
  const auto r = estimateEgoVelocity(scan.cloud, EgoVelocityOptions{});
  EXPECT_EQ(r.status, EgoVelocityStatus::NoConsensus);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.velocity_mps.allFinite());
  EXPECT_TRUE(r.covariance.allFinite());
  EXPECT_TRUE(r.inliers.empty());
  EXPECT_EQ(r.iterations, EgoVelocityOptions{}.max_iterations);
}

TEST(EgoVelocity, DegenerateGeometryGivesNoConsensus) {
  // All points on one ray: the velocity across it is unobservable.
  RadarCloud c;
  for (int i = 0; i < 30; ++i) c.push_back(Eigen::Vector3f(2.f + i, 0.f, 0.f), -1.f, 20.f);
  const auto r = estimateEgoVelocity(c, EgoVelocityOptions{});
  EXPECT_EQ(r.status, EgoVelocityStatus::NoConsensus);
  EXPECT_TRUE(r.velocity_mps.allFinite());
}

TEST(EgoVelocity, StandingStill) {
  // Static world at rest plus a few movers: the median |v_r| is ~0.
  auto scan = makeScan(Eigen::Vector3d::Zero(), 200, 0.3, 9, 0.01);
  const auto r = estimateEgoVelocity(scan.cloud, EgoVelocityOptions{});
  EXPECT_EQ(r.status, EgoVelocityStatus::ZeroVelocity);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.velocity_mps, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.inliers.size(), r.valid_points);
  EXPECT_TRUE(r.covariance.allFinite());
}

TEST(EgoVelocity, DeterministicForASeed) {
  const auto scan = makeScan(Eigen::Vector3d(4, 1, 0), 400, 0.45, 21, 0.1);
  EgoVelocityOptions o;
  o.seed = 1234;
  const auto a = estimateEgoVelocity(scan.cloud, o);
  const auto b = estimateEgoVelocity(scan.cloud, o);
  ASSERT_EQ(a.status, EgoVelocityStatus::Ok);
  EXPECT_EQ(a.velocity_mps, b.velocity_mps);  // bit-identical
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.iterations, b.iterations);
  o.seed = 99;
  const auto c = estimateEgoVelocity(scan.cloud, o);
  ASSERT_EQ(c.status, EgoVelocityStatus::Ok);
  EXPECT_LT((c.velocity_mps - a.velocity_mps).norm(), 0.05);  // another stream, same answer
}

TEST(EgoVelocity, AdaptiveIterationCount) {
  // Prior of 5 % outliers: 2.7 → 3 hypotheses; 40 % outliers: 22.
  EXPECT_EQ(ransacIterations(0.95, 0.995, 3, 100), 3);
  EXPECT_EQ(ransacIterations(0.6, 0.995, 3, 100), 22);
  EXPECT_EQ(ransacIterations(0.01, 0.995, 3, 100), 100);
  EXPECT_EQ(ransacIterations(1.0, 0.995, 3, 100), 1);
  const auto clean = makeScan(Eigen::Vector3d(1, 0, 0), 300, 0.0, 3);
  EXPECT_LE(estimateEgoVelocity(clean.cloud, EgoVelocityOptions{}).iterations, 3);
  const auto dirty = makeScan(Eigen::Vector3d(1, 0, 0), 300, 0.4, 3);
  const auto r = estimateEgoVelocity(dirty.cloud, EgoVelocityOptions{});
  EXPECT_GE(r.iterations, 15);
  EXPECT_LE(r.iterations, 40);
}

TEST(EgoVelocity, BoresightOffsetForYForwardSensors) {
  // A y-forward sensor (raw Hugin): every point has x ≈ 0, y > 0; with the default boresight the
  // azimuth filter removes them all, with boresight 90° they pass.
  RadarCloud c;
  for (int i = 0; i < 40; ++i) {
    const double a = (-30 + 1.5 * i) * kDeg + 90 * kDeg, e = ((i % 5) - 2) * 8 * kDeg;
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    c.push_back((10.0 * d).cast<float>(), static_cast<float>(-1.0 * d.y()), 30.f);
  }
  EXPECT_EQ(estimateEgoVelocity(c, EgoVelocityOptions{}).status, EgoVelocityStatus::TooFewPoints);
  EgoVelocityOptions o;
  o.boresight_azimuth_rad = 90 * kDeg;
  const auto r = estimateEgoVelocity(c, o);
  ASSERT_EQ(r.status, EgoVelocityStatus::Ok);
  EXPECT_NEAR(r.velocity_mps.y(), 1.0, 1e-4);
}

TEST(EgoVelocity, InvalidInputThrows) {
  EgoVelocityOptions o;
  o.doppler_sign = 0;
  EXPECT_THROW(estimateEgoVelocity(RadarCloud{}, o), std::invalid_argument);
  RadarCloud c;
  c.push_back(Eigen::Vector3f(1, 0, 0), 0.f, 20.f);
  c.power_db.clear();
  EXPECT_THROW(estimateEgoVelocity(c, EgoVelocityOptions{}), std::invalid_argument);
}

namespace {
// The static world (35 % of the points, all over the field of view) and a large object moving
// with u, filling a 30° x 20° patch straight ahead with the rest: alone, RANSAC follows the object.
RadarCloud makeSceneWithCloseMover(const Eigen::Vector3d& v_s, const Eigen::Vector3d& u, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> az(-50 * kDeg, 50 * kDeg), el(-20 * kDeg, 20 * kDeg), range(2.0, 40.0),
      mover_az(-15 * kDeg, 15 * kDeg), mover_el(-10 * kDeg, 10 * kDeg);
  std::normal_distribution<double> noise(0.0, 0.05);
  RadarCloud cloud;
  const auto add = [&](double a, double e, double r, const Eigen::Vector3d& v_rel) {
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    cloud.push_back((r * d).cast<float>(), static_cast<float>(-d.dot(v_rel) + noise(rng)), 20.0f);
  };
  for (int i = 0; i < 350; ++i) add(az(rng), el(rng), range(rng), v_s);
  for (int i = 0; i < 650; ++i) add(mover_az(rng), mover_el(rng), 2.0, v_s - u);
  return cloud;
}
}  // namespace

TEST(EgoVelocity, MotionPriorRejectsAConsensusOnACloseMover) {
  const Eigen::Vector3d v_s(1.5, 0.0, 0.0), u(1.3, 0.2, 0.0);
  const RadarCloud cloud = makeSceneWithCloseMover(v_s, u, 5);
  EgoVelocityEstimator estimator{EgoVelocityOptions{}};
  // Without a prior the mover outvotes the static world.
  const auto plain = estimator.estimate(cloud, 3);
  ASSERT_EQ(plain.status, EgoVelocityStatus::Ok);
  EXPECT_GT((plain.velocity_mps - v_s).norm(), 0.5);
  EXPECT_FALSE(plain.prior_overrode_consensus);
  // The last good velocity, a little off, with a gate far narrower than the jump to the mover.
  VelocityPrior prior;
  prior.velocity_mps = v_s + Eigen::Vector3d(0.05, -0.03, 0.0);
  prior.gate_mps = 0.4;
  const auto guided = estimator.estimate(cloud, 3, &prior);
  ASSERT_EQ(guided.status, EgoVelocityStatus::Ok);
  EXPECT_TRUE(guided.prior_overrode_consensus);
  EXPECT_LT((guided.velocity_mps - v_s).head<2>().norm(), 0.05);
  EXPECT_GE(guided.inliers.size(), 300u);
  EXPECT_LE(guided.inliers.size(), 420u);  // the static points, not the mover's
}

TEST(EgoVelocity, MotionPriorKeepsAConsensusInsideTheGate) {
  const Eigen::Vector3d v_true(3.0, -0.8, 0.3);
  const auto scan = makeScan(v_true, 600, 0.4, 11);
  EgoVelocityEstimator estimator{EgoVelocityOptions{}};
  VelocityPrior prior;
  prior.velocity_mps = v_true + Eigen::Vector3d(0.1, 0.1, 0.0);
  prior.gate_mps = 0.4;
  const auto plain = estimator.estimate(scan.cloud, 7);
  const auto guided = estimator.estimate(scan.cloud, 7, &prior);
  ASSERT_EQ(guided.status, EgoVelocityStatus::Ok);
  EXPECT_FALSE(guided.prior_overrode_consensus);
  EXPECT_FALSE(guided.prior_gate_empty);
  EXPECT_EQ(guided.velocity_mps, plain.velocity_mps);
  EXPECT_EQ(guided.inliers, plain.inliers);
}

TEST(EgoVelocity, StaleMotionPriorFallsBackToTheConsensus) {
  // A prior 2 m/s off (e.g. after a long degraded stretch) finds no acceptable consensus in its
  // gate: the unconstrained estimate is used, not a lock-in on the stale prediction.
  const Eigen::Vector3d v_true(3.0, -0.8, 0.3);
  const auto scan = makeScan(v_true, 600, 0.4, 11);
  EgoVelocityEstimator estimator{EgoVelocityOptions{}};
  VelocityPrior prior;
  prior.velocity_mps = v_true + Eigen::Vector3d(-2.0, 0.0, 0.0);
  prior.gate_mps = 0.4;
  const auto guided = estimator.estimate(scan.cloud, 7, &prior);
  ASSERT_EQ(guided.status, EgoVelocityStatus::Ok);
  EXPECT_TRUE(guided.prior_gate_empty);
  EXPECT_FALSE(guided.prior_overrode_consensus);
  EXPECT_LT((guided.velocity_mps - v_true).head<2>().norm(), 0.02);
}

TEST(EgoVelocity, NonholonomicConstraintRejectsASidewaysConsensusAndAPriorLockedOnIt) {
  // A wheeled sensor moving straight ahead and a large object whose consensus implies that the
  // sensor slides sideways at 1.3 m/s (the shape of the mine's failure: two consensus sets, each
  // holding most points of the wide inlier band).
  const Eigen::Vector3d v_s(1.4, 0.0, 0.0), u(1.0, 1.3, 0.0);
  const RadarCloud cloud = makeSceneWithCloseMover(v_s, u, 5);
  EgoVelocityEstimator estimator{EgoVelocityOptions{}};
  const auto plain = estimator.estimate(cloud, 3);
  ASSERT_EQ(plain.status, EgoVelocityStatus::Ok);
  ASSERT_GT(std::abs(plain.velocity_mps.y()), 0.8);  // the object wins without the constraint
  VelocityConstraint forward;                        // x forward, no lever arm, 0.3 m/s of slip
  const auto constrained = estimator.estimate(cloud, 3, nullptr, &forward);
  ASSERT_EQ(constrained.status, EgoVelocityStatus::Ok);
  EXPECT_LT((constrained.velocity_mps - v_s).head<2>().norm(), 0.05);
  EXPECT_GT(constrained.constraint_skipped_hypotheses, 0);
  EXPECT_FALSE(constrained.constraint_violated);
  // A motion prior that has already locked onto the object: the consensus around it is not a
  // velocity the platform can have, so the static world is kept (and the gate reported empty).
  VelocityPrior locked;
  locked.velocity_mps = plain.velocity_mps;
  locked.gate_mps = 0.4;
  const auto without = estimator.estimate(cloud, 3, &locked);
  EXPECT_GT(std::abs(without.velocity_mps.y()), 0.8);  // the lock-in the constraint breaks
  const auto with = estimator.estimate(cloud, 3, &locked, &forward);
  ASSERT_EQ(with.status, EgoVelocityStatus::Ok);
  EXPECT_LT((with.velocity_mps - v_s).head<2>().norm(), 0.05);
  EXPECT_FALSE(with.prior_overrode_consensus);
  EXPECT_TRUE(with.prior_gate_empty);
}

TEST(EgoVelocity, NonholonomicConstraintSubtractsTheLeverArmAndKeepsAnAllowedConsensus) {
  // Turning: the sensor, ahead of the rear axle, sees 0.25 m/s sideways from ω × t. With that
  // offset the true velocity is allowed at 0.1 m/s of slip; without it, it is not.
  const Eigen::Vector3d v_s(3.0, 0.25, 0.0);
  const auto scan = makeScan(v_s, 600, 0.3, 17);
  EgoVelocityEstimator estimator{EgoVelocityOptions{}};
  const auto plain = estimator.estimate(scan.cloud, 7);
  ASSERT_EQ(plain.status, EgoVelocityStatus::Ok);
  VelocityConstraint turning;
  turning.offset_mps = Eigen::Vector3d(0.0, 0.25, 0.0);
  turning.max_off_axis_mps = 0.1;
  const auto allowed = estimator.estimate(scan.cloud, 7, nullptr, &turning);
  ASSERT_EQ(allowed.status, EgoVelocityStatus::Ok);
  EXPECT_FALSE(allowed.constraint_violated);
  EXPECT_LT((allowed.velocity_mps - plain.velocity_mps).norm(), 0.02);
  VelocityConstraint no_lever = turning;
  no_lever.offset_mps.setZero();
  const auto refused = estimator.estimate(scan.cloud, 7, nullptr, &no_lever);
  EXPECT_NE(refused.status, EgoVelocityStatus::Ok);
  EXPECT_TRUE(refused.constraint_violated || refused.status == EgoVelocityStatus::NoConsensus);
}
