// Cost of the trajectory metrics on a 20 000-pose sequence (about 30 min at 10 Hz): association,
// ATE with SE(3) alignment, and the KITTI drift in SE(3) and SE(2).
#include <benchmark/benchmark.h>
#include <rslam/eval/metrics.hpp>

#include <cmath>

namespace {

using rslam::StampedPose;
using namespace rslam::eval;

// A winding ~10 km drive with hills; the estimate drifts slowly in yaw and scale.
void makeSequence(int n, std::vector<StampedPose>& gt, std::vector<StampedPose>& est) {
  gt.clear();
  est.clear();
  for (int i = 0; i < n; ++i) {
    const double s_m = 0.5 * i;
    StampedPose g;
    g.stamp_ns = 1'600'000'000'000'000'000 + static_cast<rslam::StampNs>(i) * 100'000'000;
    const double yaw_rad = s_m / 150.0;
    g.T_world_base.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    g.T_world_base.translation() = Eigen::Vector3d(150.0 * std::sin(yaw_rad) + 0.1 * s_m,
                                                   150.0 * (1 - std::cos(yaw_rad)), 3.0 * std::sin(s_m / 200.0));
    gt.push_back(g);
    StampedPose e = g;
    e.stamp_ns += 3'000'000;
    e.T_world_base.linear() =
        Eigen::AngleAxisd(1e-5 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix() * g.T_world_base.linear();
    e.T_world_base.translation() *= 1.002;
    est.push_back(e);
  }
}

void BM_AssociateAteDrift(benchmark::State& state) {
  std::vector<StampedPose> gt, est;
  makeSequence(static_cast<int>(state.range(0)), gt, est);
  for (auto _ : state) {
    const auto matched = associate(gt, est);
    const auto ate = computeAte(matched.pairs, Alignment::SE3);
    const auto drift = computeKittiDrift(matched.pairs);
    DriftOptions planar;
    planar.planar = true;
    const auto drift_se2 = computeKittiDrift(matched.pairs, planar);
    benchmark::DoNotOptimize(ate.rmse_m);
    benchmark::DoNotOptimize(drift.t_rel_percent);
    benchmark::DoNotOptimize(drift_se2.t_rel_percent);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AssociateAteDrift)->Arg(20'000)->Unit(benchmark::kMillisecond);

void BM_KittiDriftSe3(benchmark::State& state) {
  std::vector<StampedPose> gt, est;
  makeSequence(static_cast<int>(state.range(0)), gt, est);
  const auto matched = associateByIndex(gt, est);
  for (auto _ : state) benchmark::DoNotOptimize(computeKittiDrift(matched.pairs).segment_count);
}
BENCHMARK(BM_KittiDriftSe3)->Arg(20'000)->Unit(benchmark::kMillisecond);

}  // namespace
