// ScanContext timings on a procedural world (tests/scancontext/sc_world.hpp):
//   descriptor of a 5-keyframe submap of ~50 000 points (target ≤ 1 ms),
//   one retrieval query against 10 000 keyframes (key search + top-10 distances, target ≤ 1 ms),
//   ring-key search, KD-tree vs brute force, over database sizes (the `kd_min_size` crossover).
// Run: build-sc/bin/bench_scancontext --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>

#include "rslam/scancontext/descriptor.hpp"
#include "rslam/scancontext/retrieval.hpp"
#include "sc_world.hpp"

namespace sc = rslam::scancontext;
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

sc::LoopRetriever& retriever(std::size_t n, sc::Coupling coupling) {
  static std::map<std::pair<std::size_t, int>, std::unique_ptr<sc::LoopRetriever>> cache;
  auto key = std::make_pair(n, static_cast<int>(coupling));
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  sc::RetrievalConfig rc;
  rc.coupling = coupling;
  rc.index = sc::KeyIndex::Auto;  // query(): the default policy; keySearch() forces its index
  auto r = std::make_unique<sc::LoopRetriever>(sc::ScanContextDescriptor{}, rc);
  const auto& ds = descriptors(n);
  const Drive& dr = drive(10000);
  for (std::size_t i = 0; i < n; ++i) r->add(ds[i], {dr.pose[i].x() * 1.01, dr.pose[i].y(), 0.0}, dr.travelled_m[i]);
  r->rebuildIndex();
  return *cache.emplace(key, std::move(r)).first->second;
}

// Queries: revisits of random database places (0.5 m off, turned), after the whole drive.
struct Query {
  sc::ScanContext descriptor;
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
    out.push_back({d.compute({kf}), {pose.x() * 1.01 + 3.0, pose.y(), 0.0}, dr.travelled_m[n_db - 1] + 50.0});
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
  const auto coupling = state.range(1) ? sc::Coupling::Odometry : sc::Coupling::None;
  const auto& r = retriever(n, coupling);
  const auto qs = queries(n);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ % qs.size()];
    benchmark::DoNotOptimize(r.query(q.descriptor, q.position_m, q.travelled_m));
  }
  state.SetLabel(coupling == sc::Coupling::Odometry ? "odometry" : "none");
}
BENCHMARK(BM_Query)->Args({10000, 1})->Args({10000, 0})->Unit(benchmark::kMicrosecond);

// Ring-key search alone: args {n, coupling (1 odometry / 0 none), index (1 kd / 0 brute)}.
void BM_KeySearch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto coupling = state.range(1) ? sc::Coupling::Odometry : sc::Coupling::None;
  const auto index = state.range(2) ? sc::KeyIndex::KdTree : sc::KeyIndex::BruteForce;
  const auto& r = retriever(n, coupling);
  const auto qs = queries(n);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ % qs.size()];
    benchmark::DoNotOptimize(r.keySearch(q.descriptor.ring_key, q.position_m, q.travelled_m, 10, index));
  }
  state.SetLabel(std::string(coupling == sc::Coupling::Odometry ? "odometry" : "none") +
                 (index == sc::KeyIndex::KdTree ? "/kdtree" : "/brute"));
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
  auto& r = retriever(n, sc::Coupling::None);
  for (auto _ : state) r.rebuildIndex();
}
BENCHMARK(BM_KdBuild)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
