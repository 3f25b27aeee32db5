// Reading Oxford Radar RobotCar polar PNGs at the dataset's size (400 azimuths x 3768 bins, 1.5 MB
// of pixels per scan): one PNG decoded into a PolarScan, and the whole source.oxford_polar stream
// (listing, PNG decoding, ground truth) over a folder of 40 scans; plus writing one PNG. The
// images are speckle noise around 25 with bright targets, like the simulator's (and real radar)
// images, so zlib has about as much to do as on real scans.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "rslam/oxford/oxford_polar_source.hpp"
#include "rslam/oxford/polar_png.hpp"
#include <rslam/testing.hpp>

using namespace rslam;
using namespace rslam::oxford;

namespace {

constexpr int kRows = 400, kBins = 3768, kScans = 40;
constexpr StampNs kStart_ns = 1547131046353776000LL, kPeriod_ns = 250000000LL;

PolarScan noiseScan(int k) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(k) + 1);
  std::exponential_distribution<float> speckle(1.0f / 25.0f);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  PolarScan s;
  s.stamp_ns = kStart_ns + k * kPeriod_ns;
  s.range_resolution_m = 0.0438;
  s.bins = kBins;
  s.power.reserve(static_cast<std::size_t>(kRows) * kBins);
  for (int r = 0; r < kRows; ++r) {
    s.azimuth_rad.push_back(azimuthFromEncoder(static_cast<std::uint16_t>(r * 14), PolarFormat{}));
    s.azimuth_stamp_ns.push_back(s.stamp_ns + kPeriod_ns * r / kRows);
    for (int b = 0; b < kBins; ++b) s.power.push_back(u(rng) < 0.01f ? 80.0f + 100.0f * u(rng) : speckle(rng));
  }
  return s;
}

const std::filesystem::path& dataset() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / "rslam_bench_oxford";
    std::filesystem::remove_all(d);
    FolderWriter w(d.string(), PolarFormat{});
    std::vector<StampedPose> gt;
    for (int k = 0; k < kScans; ++k) {
      w.write(noiseScan(k));
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation().x() = 2.0 * k;
      gt.push_back({kStart_ns + k * kPeriod_ns, T});
    }
    w.finish(gt);
    return d;
  }();
  return dir;
}

void BM_ReadPolarPng(benchmark::State& state) {
  const FolderListing l = listDataset(dataset().string());
  std::size_t k = 0, bytes = 0;
  for (auto _ : state) {
    const DecodedScan d = readPolarPng(l.scans[k++ % l.scans.size()].path, PolarFormat{});
    benchmark::DoNotOptimize(d.scan.power.data());
    bytes += d.scan.power.size();
  }
  state.counters["scans/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bins/s"] = benchmark::Counter(static_cast<double>(bytes), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadPolarPng)->Unit(benchmark::kMillisecond);

void BM_SourceStream(benchmark::State& state) {
  const std::string folder = dataset().string();
  const ParamSchema schema = OxfordPolarSource::schema();
  Params p;
  for (const auto& s : schema.specs()) p.set(s.key, s.default_value);
  p.set("folder", folder);
  std::size_t scans = 0;
  for (auto _ : state) {
    OxfordPolarSource src;
    rslam::testing::TestContext ctx("data");
    src.configure(p, ctx);
    rslam::testing::CountingEmitter out;
    while (src.next(out)) {}
    scans += src.scans().size();
  }
  state.counters["scans/s"] = benchmark::Counter(static_cast<double>(scans), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SourceStream)->Unit(benchmark::kMillisecond);

void BM_WritePolarPng(benchmark::State& state) {
  const PolarScan s = noiseScan(0);
  const std::string path = (std::filesystem::temp_directory_path() / "rslam_bench_oxford_write.png").string();
  for (auto _ : state) writePolarPng(path, s, PolarFormat{}, static_cast<int>(state.range(0)));
  state.counters["scans/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePolarPng)->Arg(0)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace
