// CFEAR registration throughput on synthetic surface points
// (tests/support/rslam/testing/synthetic_surfaces.hpp):
//  - 2D: a scan of ~300 surface points against a window of 4 keyframes (~300 each) in the world
//    frame, from a constant-velocity-like guess (5 cm, 0.3° off) — scans/s (CFEAR: 55 Hz, up to
//    160 Hz). Keyframe target sets are prepared once, as the odometry does; a second case also
//    prepares them per scan (upper bound).
//  - 3D: two 4D-radar keyframes (~500 surface points each), 0.3 m / 2° apart — ms per alignment.
// Medians over repetitions: bench_registration --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "rslam/testing/synthetic_surfaces.hpp"
#include "rslam/registration/cfear_registration.hpp"

using namespace rslam;
using namespace rslam::cfear;
using namespace rslam::testing;

namespace {

struct Window2d {
  std::vector<std::pair<std::vector<SurfacePoint>, Eigen::Isometry3d>> keyframes;
  std::vector<SurfacePoint> scan;
  Eigen::Isometry3d T_world_scan, guess;
};

Window2d window2d() {
  const auto scene = streetScene2d();
  Window2d w;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Isometry3d T = pose2(-4.5 + 1.5 * k, 0.1 * k, 1.0 * k);
    w.keyframes.emplace_back(sampleSurfaces2d(scene, T, 0.6, 0.2 * k, 10 + k, 1e9, 0.2), T);
  }
  w.T_world_scan = pose2(1.4, 0.5, 4.5);
  w.scan = sampleSurfaces2d(scene, w.T_world_scan, 0.6, 0.35, 20, 1e9, 0.2);
  w.guess = w.T_world_scan * pose2(0.04, -0.03, 0.3);
  return w;
}

Cost costOf(int64_t i) { return i == 0 ? Cost::PointToPoint : i == 1 ? Cost::PointToLine : Cost::PointToDistribution; }

void BM_Cfear2dScanToWindow(benchmark::State& state) {
  const Window2d w = window2d();
  RegistrationOptions o;
  o.dof = 2;
  o.cost = costOf(state.range(0));
  CfearRegistration reg(o);
  std::vector<std::shared_ptr<const TargetSet>> targets;
  std::size_t target_points = 0;
  for (const auto& [pts, T] : w.keyframes) {
    targets.push_back(reg.prepareTarget(pts, T));
    target_points += pts.size();
  }
  CfearResult r;
  for (auto _ : state) {
    r = reg.alignToTargets(w.scan, targets, w.guess);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["scan_points"] = static_cast<double>(w.scan.size());
  state.counters["window_points"] = static_cast<double>(target_points);
  state.counters["corr"] = r.result.correspondences;
  state.counters["outer"] = r.result.iterations;
  state.counters["err_cm"] = 100.0 * translationError(r.result.T_target_source, w.T_world_scan);
}
BENCHMARK(BM_Cfear2dScanToWindow)->ArgName("cost_p2p_p2l_p2d")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_Cfear2dScanToWindowPreparingTargets(benchmark::State& state) {
  const Window2d w = window2d();
  RegistrationOptions o;
  o.dof = 2;
  CfearRegistration reg(o);
  for (auto _ : state) {
    std::vector<std::shared_ptr<const TargetSet>> targets;
    for (const auto& [pts, T] : w.keyframes) targets.push_back(reg.prepareTarget(pts, T));
    auto r = reg.alignToTargets(w.scan, targets, w.guess);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Cfear2dScanToWindowPreparingTargets)->Unit(benchmark::kMillisecond);

void BM_Cfear3dKeyframeToKeyframe(benchmark::State& state) {
  const auto scene = streetScene3d();
  const Eigen::Isometry3d T_true = pose3(0.6, -0.4, 0.2, 2.0, -3.0, 5.0);
  const auto target = sampleSurfaces3d(scene, Eigen::Isometry3d::Identity(), 2.0, 0.0, 1);
  const auto source = sampleSurfaces3d(scene, T_true, 2.0, 0.7, 2);
  RegistrationOptions o;
  o.dof = 3;
  o.cost = costOf(state.range(0));
  CfearRegistration reg(o);
  const Eigen::Isometry3d guess = T_true * pose3(0.25, -0.15, 0.05, 0.5, -0.5, 2.0);
  CfearResult r;
  for (auto _ : state) {
    r = reg.align(source, target, guess);  // includes building the target's KD-tree
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["source_points"] = static_cast<double>(source.size());
  state.counters["target_points"] = static_cast<double>(target.size());
  state.counters["corr"] = r.result.correspondences;
  state.counters["outer"] = r.result.iterations;
}
BENCHMARK(BM_Cfear3dKeyframeToKeyframe)->ArgName("cost_p2p_p2l_p2d")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
