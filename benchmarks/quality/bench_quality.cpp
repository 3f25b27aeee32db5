// One loop-candidate verification's worth of alignment-quality features: CorAl (3D, r = 1 m) on
// two ~2000-point keyframe clouds plus CFEAR quality on their ~300 surface points each.
// Target: ≤ 5 ms for both. Run with --benchmark_repetitions=20 --benchmark_report_aggregates_only
// for the median.
#include <benchmark/benchmark.h>

#include "rslam/testing/quality_test_support.hpp"
#include "rslam/quality/cfear_quality.hpp"
#include "rslam/quality/coral.hpp"

namespace {

using namespace rslam::quality;

const testing::ScanPair& pair() {
  // 2000 points per keyframe; the voxel size is chosen so each keyframe has ~300 surface points.
  static const testing::ScanPair p = [] {
    auto sp = testing::makeScanPair(2000, 42, testing::planarPose(1.2, 0.4, 0.08), 0.05, false);
    sp.target.surface_points = testing::surfacePoints(*sp.target.cloud, 1.5, 1.5);
    sp.source.surface_points = testing::surfacePoints(*sp.source.cloud, 1.5, 1.5);
    return sp;
  }();
  return p;
}

void setCounters(benchmark::State& state) {
  state.counters["points"] = static_cast<double>(pair().source.cloud->size());
  state.counters["surface_points"] = static_cast<double>(pair().source.surface_points.size());
}

void BM_CoralPlusCfear(benchmark::State& state) {
  const CoralQuality coral;
  const CfearQuality cfear;
  const auto& p = pair();
  for (auto _ : state) {
    auto a = coral.evaluate(p.source, p.target, p.T_target_source);
    auto b = cfear.evaluate(p.source, p.target, p.T_target_source);
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
  }
  setCounters(state);
}
BENCHMARK(BM_CoralPlusCfear)->Unit(benchmark::kMillisecond);

void BM_Coral(benchmark::State& state) {
  const CoralQuality coral;
  const auto& p = pair();
  for (auto _ : state) benchmark::DoNotOptimize(coral.evaluate(p.source, p.target, p.T_target_source));
  setCounters(state);
}
BENCHMARK(BM_Coral)->Unit(benchmark::kMillisecond);

void BM_Cfear(benchmark::State& state) {
  const CfearQuality cfear;
  const auto& p = pair();
  for (auto _ : state) benchmark::DoNotOptimize(cfear.evaluate(p.source, p.target, p.T_target_source));
  setCounters(state);
}
BENCHMARK(BM_Cfear)->Unit(benchmark::kMicrosecond);

}  // namespace
