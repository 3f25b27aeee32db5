// odometry.cfear per-scan throughput on the synthetic sequence of
// tests/plugins/odometry/cfear/synthetic_polar.hpp (400 azimuths × 200 bins, k = 12 → ~4800 points per
// scan): k-strongest, compensation, 2D surface points, registration to the 4-keyframe window.
// One iteration = the whole 32-scan sequence through a fresh node; items/s = scans/s.
//   bench_cfear_odometry --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "../../tests/plugins/odometry/cfear/synthetic_polar.hpp"
#include "rslam/cfear/cfear_odometry.hpp"
#include <rslam/testing.hpp>

using namespace rslam;

namespace {

void BM_CfearOdometrySequence(benchmark::State& state) {
  const auto& scans = testing::polar::sequence();
  std::vector<Message> messages;
  for (const auto& s : scans) messages.push_back(makeMessage(s.stamp_ns, s));
  Params p = rslam::testing::defaultParams<cfear::CfearOdometry>();
  p.set("compensation_passes", static_cast<std::int64_t>(state.range(0)));
  p.set("cost", std::string(state.range(1) == 0 ? "p2l" : "p2d"));
  for (auto _ : state) {
    rslam::testing::TestContext ctx("bench");
    cfear::CfearOdometry odom;
    odom.configure(p, ctx);
    rslam::testing::CountingEmitter out;
    for (const auto& m : messages) odom.process(0, m, out);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(messages.size()));
}
BENCHMARK(BM_CfearOdometrySequence)
    ->ArgNames({"passes", "p2l0_p2d1"})
    ->Args({2, 0})
    ->Args({1, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
