// Simulator speed: 4D radar scans per second on one core (target: >= 10x real time, i.e.
// >= 100 scans/s at 10 Hz), Embree call styles compared, IMU samples and spinning images.
//   build-sim/bin/bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "rslam/sim/params.hpp"
#include "rslam/sim/simulator.hpp"
#include "rslam/sim/spinning.hpp"

using namespace rslam::sim;

namespace {

Simulator& simFor(const std::string& world, bool spinning = false) {
  static std::map<std::string, std::unique_ptr<Simulator>> cache;
  const std::string key = world + (spinning ? "+spin" : "");
  auto& s = cache[key];
  if (!s) {
    rslam::Params p = simDefaultParams();
    p.set("world", world);
    p.set("seed", std::int64_t{7});
    p.set("spinning", spinning);
    s = std::make_unique<Simulator>(simConfigFromParams(p, 0));
  }
  return *s;
}

const char* kWorlds[] = {"forest", "mine", "small"};

void BM_RadarScan(benchmark::State& state) {
  Simulator& sim = simFor(kWorlds[state.range(0)]);
  state.SetLabel(kWorlds[state.range(0)]);
  std::size_t k = 0, points = 0;
  for (auto _ : state) {
    // Walk the route so the benchmark sees every kind of place, not one viewpoint.
    auto cloud = sim.radarScan(k % sim.radarScanCount());
    points += cloud.size();
    benchmark::DoNotOptimize(cloud.xyz_m.data());
    k += 37;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["points_per_scan"] = static_cast<double>(points) / static_cast<double>(state.iterations());
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) / sim.config().radar.rate_hz, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RadarScan)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// Embree call style on one forest scan's worth of rays.
void BM_RayCast(benchmark::State& state) {
  Simulator& sim = simFor("forest");
  const CastMode modes[] = {CastMode::Single, CastMode::Stream, CastMode::Packet16};
  const char* names[] = {"rtcIntersect1", "rtcIntersect1M", "rtcIntersect16"};
  state.SetLabel(names[state.range(0)]);
  RayCaster caster(sim.world());
  caster.setMode(modes[state.range(0)]);
  const auto& rc = sim.config().radar;
  const auto T = sim.trajectory().pose(100.0) * sim.radar().T_base_sensor_true();
  std::vector<Eigen::Vector3f> dirs;
  for (int i = 0; i < rc.azimuth_rays; ++i)
    for (int j = 0; j < rc.elevation_rays; ++j) {
      const double az = rc.azimuth_fov_rad * ((i + 0.5) / rc.azimuth_rays - 0.5);
      const double el = rc.elevation_fov_rad * ((j + 0.5) / rc.elevation_rays - 0.5);
      dirs.push_back(
          (T.linear() * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)))
              .cast<float>());
    }
  std::vector<RayHit> hits;
  caster.updateMovers(100.0);
  for (auto _ : state) {
    caster.cast(T.translation().cast<float>(), dirs, 0.5f, 50.0f, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * dirs.size()));
}
BENCHMARK(BM_RayCast)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_ImuSample(benchmark::State& state) {
  Simulator& sim = simFor("forest");
  ImuModel imu(sim.config().imu, sim.trajectory(), 3);
  double t = 0;
  for (auto _ : state) {
    auto s = imu.next(0, t, nullptr);
    benchmark::DoNotOptimize(s.gyro_radps.data());
    t += 1.0 / sim.config().imu.rate_hz;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ImuSample);

void BM_PolarScan(benchmark::State& state) {
  Simulator& sim = simFor("forest", true);
  std::size_t k = 0;
  for (auto _ : state) {
    auto scan = sim.polarScan(k % sim.polarScanCount());
    benchmark::DoNotOptimize(scan.power.data());
    k += 11;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_PolarScan)->Unit(benchmark::kMillisecond);

}  // namespace
