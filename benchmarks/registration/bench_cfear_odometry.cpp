// odometry.cfear per-scan throughput on the synthetic sequence of
// tests/cfear_odometry/synthetic_polar.hpp (400 azimuths × 200 bins, k = 12 → ~4800 points per
// scan): k-strongest, compensation, 2D surface points, registration to the 4-keyframe window.
// One iteration = the whole 32-scan sequence through a fresh node; items/s = scans/s.
//   bench_cfear_odometry --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "../../tests/cfear_odometry/synthetic_polar.hpp"
#include "rslam/cfear/cfear_odometry.hpp"

using namespace rslam;

namespace {

class NullContext : public Context {
 public:
  std::uint64_t seed() const override { return 1; }
  const std::string& nodeName() const override { return name_; }
  void log(LogLevel, const std::string&) override {}
  std::string resolvePath(const std::string& p) const override { return p; }
  std::string runDirectory() const override { return ""; }
  std::shared_ptr<Plugin> createPlugin(const std::string&, Role, const std::string&) override { return nullptr; }
  void count(const std::string&, double) override {}

 private:
  std::string name_ = "bench";
};

class Discard : public Emitter {
 public:
  void emit(std::size_t, Message m) override { benchmark::DoNotOptimize(m); }
};

void BM_CfearOdometrySequence(benchmark::State& state) {
  const auto& scans = testing::polar::sequence();
  std::vector<Message> messages;
  for (const auto& s : scans) messages.push_back(makeMessage(s.stamp_ns, s));
  Params p;
  const ParamSchema schema = cfear::CfearOdometry::schema();
  for (const auto& spec : schema.specs()) p.set(spec.key, spec.default_value);
  p.set("compensation_passes", static_cast<std::int64_t>(state.range(0)));
  p.set("cost", std::string(state.range(1) == 0 ? "p2l" : "p2d"));
  for (auto _ : state) {
    NullContext ctx;
    cfear::CfearOdometry odom;
    odom.configure(p, ctx);
    Discard out;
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
