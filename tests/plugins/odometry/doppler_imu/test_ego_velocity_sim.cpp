// Ego-velocity accuracy against ground truth on the simulator's 4D radar scans (ghosts, clutter,
// movers, noise, 0.5 % Doppler scale error): the estimator with its published defaults, the
// figure docs/results.md reports. Run alone to print it:
//   build/tests/test_ego_velocity_sim --gtest_filter=*Forest*
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rslam/doppler/ego_velocity.hpp"
#include "rslam/sim/config.hpp"
#include "rslam/sim/simulator.hpp"

namespace {
struct Errors {
  double rmse_mps = 0, median_mps = 0, p95_mps = 0;
  std::size_t ok = 0, scans = 0;
};

Errors measure(rslam::sim::WorldKind world, std::uint64_t seed, std::size_t scans) {
  rslam::sim::SimConfig cfg;
  cfg.world.kind = world;
  cfg.seed = seed;
  cfg.world.route_length_scale = 0.2;
  rslam::sim::Simulator sim(cfg);
  rslam::doppler::EgoVelocityEstimator estimator(rslam::doppler::EgoVelocityOptions{});
  std::vector<double> err;
  Errors e;
  const std::size_t n = std::min(scans, sim.radarScanCount());
  for (std::size_t k = 0; k < n; ++k) {
    rslam::sim::ScanTruth truth;
    const rslam::RadarCloud cloud = sim.radarScan(k, &truth);
    const auto r = estimator.estimate(cloud);
    ++e.scans;
    if (!r.ok() && r.status != rslam::doppler::EgoVelocityStatus::ZeroVelocity) continue;
    ++e.ok;
    err.push_back((r.velocity_mps - truth.velocity_sensor_mps).norm());
  }
  if (err.empty()) return e;
  double s = 0;
  for (double x : err) s += x * x;
  e.rmse_mps = std::sqrt(s / static_cast<double>(err.size()));
  std::sort(err.begin(), err.end());
  e.median_mps = err[err.size() / 2];
  e.p95_mps = err[static_cast<std::size_t>(0.95 * static_cast<double>(err.size() - 1))];
  return e;
}
}  // namespace

TEST(EgoVelocitySim, ForestErrorAgainstGroundTruthIsWithinTheNoiseBudget) {
  const Errors e = measure(rslam::sim::WorldKind::Forest, 202, 600);
  std::printf("forest ego-velocity error: rmse %.3f m/s, median %.3f, p95 %.3f over %zu/%zu scans\n", e.rmse_mps,
              e.median_mps, e.p95_mps, e.ok, e.scans);
  EXPECT_GT(e.ok, e.scans * 9 / 10);
  // Doppler noise 0.1 m/s per point and a 0.5 % scale error at 1-2 m/s: a few cm/s per scan.
  EXPECT_LT(e.median_mps, 0.1);
  EXPECT_LT(e.p95_mps, 0.3);
}

TEST(EgoVelocitySim, MineErrorAgainstGroundTruthIsWithinTheNoiseBudget) {
  const Errors e = measure(rslam::sim::WorldKind::Mine, 202, 600);
  std::printf("mine ego-velocity error: rmse %.3f m/s, median %.3f, p95 %.3f over %zu/%zu scans\n", e.rmse_mps,
              e.median_mps, e.p95_mps, e.ok, e.scans);
  EXPECT_GT(e.ok, e.scans * 9 / 10);
  EXPECT_LT(e.median_mps, 0.1);
  EXPECT_LT(e.p95_mps, 0.3);
}
