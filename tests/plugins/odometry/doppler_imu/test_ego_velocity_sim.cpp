// Ego-velocity accuracy against ground truth on the simulator's 4D radar scans (ghosts, clutter,
// movers, noise, 0.5 % Doppler scale error): the estimator with its published defaults, the
// figure docs/results.md reports for seed 202 (over seeds: build/bin/eval_ego_velocity). Run alone to
// print it:
//   build/tests/test_ego_velocity_sim --gtest_filter=*Forest*
#include <gtest/gtest.h>

#include <rslam/testing/ego_velocity_accuracy.hpp>

#include <cstdio>

namespace {
using Errors = rslam::testing::EgoVelocityErrors;
using rslam::testing::measureEgoVelocity;
}  // namespace

TEST(EgoVelocitySim, ForestErrorAgainstGroundTruthIsWithinTheNoiseBudget) {
  const Errors e = measureEgoVelocity(rslam::sim::WorldKind::Forest, 202, 600);
  std::printf("forest ego-velocity error: rmse %.3f m/s, median %.3f, p95 %.3f over %zu/%zu scans\n", e.rmse_mps,
              e.median_mps, e.p95_mps, e.ok, e.scans);
  EXPECT_GT(e.ok, e.scans * 9 / 10);
  // Doppler noise 0.1 m/s per point and a 0.5 % scale error at 1-2 m/s: a few cm/s per scan.
  EXPECT_LT(e.median_mps, 0.1);
  EXPECT_LT(e.p95_mps, 0.3);
}

TEST(EgoVelocitySim, MineErrorAgainstGroundTruthIsWithinTheNoiseBudget) {
  const Errors e = measureEgoVelocity(rslam::sim::WorldKind::Mine, 202, 600);
  std::printf("mine ego-velocity error: rmse %.3f m/s, median %.3f, p95 %.3f over %zu/%zu scans\n", e.rmse_mps,
              e.median_mps, e.p95_mps, e.ok, e.scans);
  EXPECT_GT(e.ok, e.scans * 9 / 10);
  EXPECT_LT(e.median_mps, 0.1);
  EXPECT_LT(e.p95_mps, 0.3);
}
