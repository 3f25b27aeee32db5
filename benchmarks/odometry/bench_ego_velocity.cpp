// Ego-velocity estimation on a 10 000-point scan (the Hugin delivers 5 000-10 000 points per
// scan); the budget is 1 ms. Outlier fractions: 5 % (the prior), 20 % and 40 %.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "rslam/doppler/ego_velocity.hpp"

namespace {

rslam::RadarCloud makeScan(int n, double outlier_fraction) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> az(-60 * kDeg, 60 * kDeg), el(-25 * kDeg, 25 * kDeg), range(0.5, 60.0),
      u01(0, 1), wild(-15, 15), power(5.0, 40.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  const Eigen::Vector3d v_s(5.0, 0.4, -0.1);
  rslam::RadarCloud c;
  c.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = az(rng), e = el(rng);
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const double vr = u01(rng) < outlier_fraction ? wild(rng) : -d.dot(v_s) + noise(rng);
    c.push_back((range(rng) * d).cast<float>(), static_cast<float>(vr), static_cast<float>(power(rng)));
  }
  return c;
}

void BM_EgoVelocity(benchmark::State& state) {
  const auto cloud = makeScan(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
  // The estimator object as the odometry node uses it (scratch buffers reused across scans).
  const rslam::doppler::EgoVelocityEstimator estimator;
  int iterations = 0;
  std::size_t inliers = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto r = estimator.estimate(cloud, ++seed);
    if (r.status != rslam::doppler::EgoVelocityStatus::Ok) state.SkipWithError("no velocity");
    iterations = r.iterations;
    inliers = r.inliers.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["ransac_iterations"] = iterations;
  state.counters["inliers"] = static_cast<double>(inliers);
}

// The one-shot free function: allocates its scratch buffers on every call.
void BM_EgoVelocityOneShot(benchmark::State& state) {
  const auto cloud = makeScan(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
  rslam::doppler::EgoVelocityOptions options;
  for (auto _ : state) {
    ++options.seed;
    auto r = rslam::doppler::estimateEgoVelocity(cloud, options);
    benchmark::DoNotOptimize(r);
  }
}

// Worst case: no consensus, so RANSAC runs to ransac_max_iterations (100).
void BM_EgoVelocityNoConsensus(benchmark::State& state) {
  const auto cloud = makeScan(static_cast<int>(state.range(0)), 1.0);
  const rslam::doppler::EgoVelocityEstimator estimator;
  std::uint64_t seed = 0;
  int iterations = 0;
  for (auto _ : state) {
    auto r = estimator.estimate(cloud, ++seed);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["ransac_iterations"] = iterations;
}

}  // namespace

BENCHMARK(BM_EgoVelocityNoConsensus)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EgoVelocityOneShot)->Args({10000, 20})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EgoVelocity)->Args({10000, 5})->Args({10000, 20})->Args({10000, 40})->Unit(benchmark::kMicrosecond);
