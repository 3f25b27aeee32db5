// ScanContext timings on a procedural world (tests/support/rslam/testing/sc_world.hpp):
//   descriptor of a 5-keyframe submap of ~50 000 points (target ≤ 1 ms),
//   one retrieval query against 10 000 keyframes (key search + top-10 distances, target ≤ 1 ms),
//   ring-key search, KD-tree vs brute force, over database sizes (the `kd_min_size` crossover),
//   and descriptor.scancontext against descriptor.polar_fourier (loaded from its library) through
//   the SDK Descriptor interface: compute, compare, one coupled query against 3 000 keyframes.
// Run: build-sc/bin/bench_scancontext --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <boost/dll/shared_library.hpp>
#include <cmath>
#include <map>
#include <random>

#include <rslam/testing.hpp>

#include "rslam/loop/place_retrieval.hpp"
#include "rslam/scancontext/descriptor.hpp"
#include "rslam/scancontext/place_descriptor.hpp"
#include "rslam/testing/sc_world.hpp"

namespace sc = rslam::scancontext;
namespace lp = rslam::loop;
namespace t = rslam::scancontext::testing;

namespace {

// A smooth random drive through a 2 km × 2 km area, one keyframe per 1.5 m.
struct Drive {
  std::vector<Eigen::Vector3d> pose;  // x, y, yaw
  std::vector<double> travelled_m;
};

const Drive& drive(std::size_t n) {
  static std::map<std::size_t, Drive> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Drive d;
  std::mt19937 rng(3);
  std::normal_distribution<double> turn(0.0, 0.05);
  Eigen::Vector3d p(0, 0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    d.pose.push_back(p);
    d.travelled_m.push_back(1.5 * static_cast<double>(i));
    p.z() += turn(rng);
    // Steer back towards the centre near the border so the drive revisits places.
    if (p.head<2>().norm() > 1000.0) p.z() = std::atan2(-p.y(), -p.x()) + turn(rng);
    p.x() += 1.5 * std::cos(p.z());
    p.y() += 1.5 * std::sin(p.z());
  }
  return cache.emplace(n, std::move(d)).first->second;
}

const std::vector<sc::ScanContext>& descriptors(std::size_t n) {
  static std::vector<sc::ScanContext> all;
  if (all.size() < n) {
    const sc::ScanContextDescriptor d;
    const Drive& dr = drive(10000);
    for (std::size_t i = all.size(); i < n; ++i) {
      auto kf = t::keyframe(static_cast<std::int64_t>(i), dr.pose[i], t::observe(dr.pose[i], 80.0, 11));
      all.push_back(d.compute({kf}));
    }
  }
  return all;
}

// The retrieval compares through the SDK Descriptor interface, as loop.tbv does.
const sc::ScanContextPlace& place() {
  static const sc::ScanContextPlace p;
  return p;
}

lp::PlaceRetriever& retriever(std::size_t n, lp::Coupling coupling) {
  static std::map<std::pair<std::size_t, int>, std::unique_ptr<lp::PlaceRetriever>> cache;
  auto key = std::make_pair(n, static_cast<int>(coupling));
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  lp::RetrievalConfig rc;
  rc.coupling = coupling;
  rc.index = lp::KeyIndex::Auto;  // query(): the default policy; keySearch() forces its index
  auto r = std::make_unique<lp::PlaceRetriever>(place(), rc);
  const auto& ds = descriptors(n);
  const Drive& dr = drive(10000);
  for (std::size_t i = 0; i < n; ++i)
    r->add(place().wrap(ds[i]), {dr.pose[i].x() * 1.01, dr.pose[i].y(), 0.0}, dr.travelled_m[i]);
  r->rebuildIndex();
  return *cache.emplace(key, std::move(r)).first->second;
}

// Queries: revisits of random database places (0.5 m off, turned), after the whole drive.
struct Query {
  rslam::PlaceDescriptor descriptor;
  Eigen::Vector3d position_m;
  double travelled_m;
};
std::vector<Query> queries(std::size_t n_db) {
  std::vector<Query> out;
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::size_t> pick(0, n_db - 1);
  const sc::ScanContextDescriptor d;
  const Drive& dr = drive(10000);
  for (int k = 0; k < 64; ++k) {
    const std::size_t i = pick(rng);
    Eigen::Vector3d pose = dr.pose[i] + Eigen::Vector3d(0.3, 0.4, 0.2);
    auto kf = t::keyframe(0, pose, t::observe(pose, 80.0, 11));
    out.push_back(
        {place().wrap(d.compute({kf})), {pose.x() * 1.01 + 3.0, pose.y(), 0.0}, dr.travelled_m[n_db - 1] + 50.0});
  }
  return out;
}

void BM_DescriptorSubmap5(benchmark::State& state) {
  const sc::ScanContextDescriptor d;
  std::vector<std::shared_ptr<const rslam::Keyframe>> submap;
  std::size_t points = 0;
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d pose(1.5 * i, 0.0, 0.02 * i);
    auto kf = t::keyframe(i, pose, t::observe(pose, 80.0, 5, 1.75));  // ~10 000 points each
    points += kf->cloud->size();
    submap.push_back(kf);
  }
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto desc = d.compute(submap);
    bytes = desc.memoryBytes();
    benchmark::DoNotOptimize(desc.cells.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["descriptor_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_DescriptorSubmap5)->Unit(benchmark::kMicrosecond);

void BM_Compare(benchmark::State& state) {
  const sc::ScanContextDescriptor d;
  const auto& ds = descriptors(200);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.compare(ds[i % 100], ds[100 + (i * 7) % 100]));
    ++i;
  }
}
BENCHMARK(BM_Compare)->Unit(benchmark::kMicrosecond);

// Full query (key search + 10 ScanContext distances + ranking) against n keyframes.
void BM_Query(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto coupling = state.range(1) ? lp::Coupling::Odometry : lp::Coupling::None;
  const auto& r = retriever(n, coupling);
  const auto qs = queries(n);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ % qs.size()];
    benchmark::DoNotOptimize(r.query(q.descriptor, q.position_m, q.travelled_m));
  }
  state.SetLabel(coupling == lp::Coupling::Odometry ? "odometry" : "none");
}
BENCHMARK(BM_Query)->Args({10000, 1})->Args({10000, 0})->Unit(benchmark::kMicrosecond);

// Ring-key search alone: args {n, coupling (1 odometry / 0 none), index (1 kd / 0 brute)}.
void BM_KeySearch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto coupling = state.range(1) ? lp::Coupling::Odometry : lp::Coupling::None;
  const auto index = state.range(2) ? lp::KeyIndex::KdTree : lp::KeyIndex::BruteForce;
  const auto& r = retriever(n, coupling);
  const auto qs = queries(n);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ % qs.size()];
    benchmark::DoNotOptimize(r.keySearch(q.descriptor.key, q.position_m, q.travelled_m, 10, index));
  }
  state.SetLabel(std::string(coupling == lp::Coupling::Odometry ? "odometry" : "none") +
                 (index == lp::KeyIndex::KdTree ? "/kdtree" : "/brute"));
}
void keySearchArgs(benchmark::internal::Benchmark* b) {
  for (long n : {100, 300, 1000, 3000, 10000})
    for (long c : {0, 1})
      for (long i : {0, 1}) b->Args({n, c, i});
}
BENCHMARK(BM_KeySearch)->Apply(keySearchArgs)->Unit(benchmark::kMicrosecond);

// KD-tree build of n ring keys (the amortised rebuild cost in add()).
void BM_KdBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto& r = retriever(n, lp::Coupling::None);
  for (auto _ : state) r.rebuildIndex();
}
BENCHMARK(BM_KdBuild)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// ---- descriptor plugins through the SDK interface ---------------------------------------------

// 0: descriptor.scancontext (ScanContextPlace, the class its plugin exports); 1:
// descriptor.polar_fourier, loaded from the plugin folder as the runtime loads it.
const rslam::Descriptor& descriptorPlugin(int which) {
  if (which == 0) return place();
  static boost::dll::shared_library lib(std::string(RSLAM_PLUGIN_DIR) + "/descriptor_polar_fourier.so",
                                        boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  static std::unique_ptr<rslam::Plugin> plugin = [] {
    const auto& info = lib.get_alias<const rslam::PluginInfo>("rslam_plugin_info");
    rslam::ParamSchema schema;
    info.schema(schema);
    std::unique_ptr<rslam::Plugin> p(info.create());
    rslam::testing::TestContext ctx;
    p->configure(rslam::testing::paramsFrom(schema), ctx);
    return p;
  }();
  return dynamic_cast<const rslam::Descriptor&>(*plugin);
}
const char* descriptorName(int which) { return which == 0 ? "scancontext" : "polar_fourier"; }

std::shared_ptr<rslam::Keyframe> driveKeyframe(std::size_t i) {
  const Drive& dr = drive(10000);
  return t::keyframe(static_cast<std::int64_t>(i), dr.pose[i], t::observe(dr.pose[i], 80.0, 11));
}

void BM_PluginCompute(benchmark::State& state) {
  const auto& d = descriptorPlugin(static_cast<int>(state.range(0)));
  const auto kf = driveKeyframe(5);
  for (auto _ : state) benchmark::DoNotOptimize(d.compute({kf}));
  state.SetLabel(descriptorName(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_PluginCompute)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PluginCompare(benchmark::State& state) {
  const auto& d = descriptorPlugin(static_cast<int>(state.range(0)));
  std::vector<rslam::PlaceDescriptor> ds;
  for (std::size_t i = 0; i < 200; ++i) ds.push_back(d.compute({driveKeyframe(i)}));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.compare(ds[i % 100], ds[100 + (i * 7) % 100]));
    ++i;
  }
  state.SetLabel(descriptorName(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_PluginCompare)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One odometry-coupled query (key search + 10 full compares + ranking) against 3 000 keyframes.
void BM_PluginQuery(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const auto& d = descriptorPlugin(which);
  lp::RetrievalConfig rc;
  lp::PlaceRetriever r(d, rc);
  const Drive& dr = drive(10000);
  const std::size_t n = 3000;
  for (std::size_t i = 0; i < n; ++i)
    r.add(d.compute({driveKeyframe(i)}), {dr.pose[i].x() * 1.01, dr.pose[i].y(), 0.0}, dr.travelled_m[i]);
  std::vector<rslam::PlaceDescriptor> qs;
  std::vector<Eigen::Vector3d> at;
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int k = 0; k < 64; ++k) {
    const std::size_t i = pick(rng);
    const Eigen::Vector3d pose = dr.pose[i] + Eigen::Vector3d(0.3, 0.4, 0.2);
    qs.push_back(d.compute({t::keyframe(0, pose, t::observe(pose, 80.0, 11))}));
    at.push_back({pose.x() * 1.01 + 3.0, pose.y(), 0.0});
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t j = k++ % qs.size();
    benchmark::DoNotOptimize(r.query(qs[j], at[j], dr.travelled_m[n - 1] + 50.0));
  }
  state.SetLabel(descriptorName(which));
}
BENCHMARK(BM_PluginQuery)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
