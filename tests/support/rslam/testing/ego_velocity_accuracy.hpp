// Ego-velocity accuracy against ground truth on the simulator's 4D radar scans (ghosts, clutter,
// movers, noise, 0.5 % Doppler scale error): the Doppler RANSAC estimator with its published
// defaults over the first scans of a world and seed. One definition for the test that bounds it
// (tests/plugins/odometry/doppler_imu/test_ego_velocity_sim.cpp) and the tool that reports it over
// seeds (build/bin/eval_ego_velocity, docs/results.md "Ego-velocity against ground truth").
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rslam/doppler/ego_velocity.hpp"
#include "rslam/sim/config.hpp"
#include "rslam/sim/simulator.hpp"

namespace rslam::testing {

struct EgoVelocityErrors {
  double rmse_mps = 0, median_mps = 0, p95_mps = 0;
  std::size_t ok = 0, scans = 0;
};

// Error = |v_est - v_true| of the sensor velocity per scan, over the scans with an estimate (a
// zero-velocity verdict counts as one). Route scaled to 0.2: only the first scans are used.
inline EgoVelocityErrors measureEgoVelocity(rslam::sim::WorldKind world, std::uint64_t seed, std::size_t scans) {
  rslam::sim::SimConfig cfg;
  cfg.world.kind = world;
  cfg.seed = seed;
  cfg.world.route_length_scale = 0.2;
  rslam::sim::Simulator sim(cfg);
  rslam::doppler::EgoVelocityEstimator estimator(rslam::doppler::EgoVelocityOptions{});
  std::vector<double> err;
  EgoVelocityErrors e;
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

}  // namespace rslam::testing
