// Reading the real TI bag end to end (open, decode, reorder): clouds/s and points/s, and the
// same for a Hugin-layout bag written here (dense scans: 8000 points, like the Mine-and-Forest
// radar), so a regression in the decoder shows up on both shapes of data.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "rslam/bagio/bag_reader.hpp"
#include "rslam/bagio/bag_writer.hpp"

using namespace rslam;
using namespace rslam::bagio;

namespace {

void readBag(benchmark::State& state, const std::string& path, const BagReaderOptions& o) {
  std::size_t clouds = 0, points = 0, imu = 0;
  for (auto _ : state) {
    BagReader reader(path, o);
    while (auto m = reader.next()) benchmark::DoNotOptimize(m->stamp_ns);
    clouds += reader.stats().radar_scans;
    points += reader.stats().points;
    imu += reader.stats().imu_samples;
  }
  state.counters["clouds/s"] = benchmark::Counter(static_cast<double>(clouds), benchmark::Counter::kIsRate);
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
  state.counters["imu/s"] = benchmark::Counter(static_cast<double>(imu), benchmark::Counter::kIsRate);
}

void BM_ReadRealTiBag(benchmark::State& state) {
  const std::string path = std::string(RSLAM_SHARED_DIR) + "/data/real/ti_mmwave_rospkg_demo.bag";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("real bag absent: " + path).c_str());
    return;
  }
  BagReaderOptions o;
  o.radar_topic = "/ti_mmwave/radar_scan_pcl";
  o.imu_topic = "/sensor_platform/imu";
  o.fields.doppler = "velocity";
  o.fields.power = "intensity";
  o.stamp_source = StampSource::Trigger;
  o.trigger_topic = "/sensor_platform/radar_right/trigger";
  readBag(state, path, o);
}
BENCHMARK(BM_ReadRealTiBag)->Unit(benchmark::kMillisecond);

void BM_ReadHuginLayoutBag(benchmark::State& state) {
  const auto path = (std::filesystem::temp_directory_path() / "rslam_bench_hugin.bag").string();
  {
    BagWriterOptions w;
    w.radar_receive_delay_s = 0.1;
    BagWriter writer(path, w);
    for (int k = 0; k < 50; ++k) {
      RadarCloud c;
      c.stamp_ns = 1000000000LL + k * 100000000LL;
      for (int i = 0; i < 8000; ++i) {
        const float a = 0.001f * static_cast<float>(i * 7 + k);
        c.push_back(Eigen::Vector3f(30.0f * std::cos(a), 30.0f * std::sin(a), 0.5f), 0.1f * static_cast<float>(i % 20),
                    50.0f);
      }
      writer.write(c);
      for (int j = 0; j < 40; ++j) {
        ImuSample s;
        s.stamp_ns = c.stamp_ns + j * 2500000LL + 1;
        writer.write(s);
      }
    }
  }
  BagReaderOptions o;
  o.T_base_radar = huginToBaseRotation();
  readBag(state, path, o);
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadHuginLayoutBag)->Unit(benchmark::kMillisecond);

}  // namespace
