// The source.rosbag plugin class, constructed directly and configured as the runtime would
// (schema defaults + overrides): ports, stamp order, ground-truth interleaving, counters, logs.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "rosbag_test_support.hpp"
#include "rslam/bagio/bag_writer.hpp"
#include "rslam/bagio/rosbag_source.hpp"

using namespace rslam;
using namespace rslam::bagio;
using namespace rslam::bagio::test;

namespace {

std::map<std::string, ParamValue> tiParams() {
  return {{"path", std::string(tiBagPath())},
          {"radar_topic", std::string("/ti_mmwave/radar_scan_pcl")},
          {"imu_topic", std::string("/sensor_platform/imu")},
          {"doppler_field", std::string("velocity")},
          {"power_field", std::string("intensity")},
          {"stamp_source", std::string("trigger")},
          {"trigger_topic", std::string("/sensor_platform/radar_right/trigger")}};
}

std::size_t runAll(Source& s, RecordingEmitter& out) {
  std::size_t calls = 0;
  while (true) {
    const std::size_t before = out.emitted.size();
    const bool more = s.next(out);
    if (!more) {
      EXPECT_EQ(out.emitted.size(), before) << "next() returned false but emitted";
      break;
    }
    EXPECT_EQ(out.emitted.size(), before + 1) << "next() must emit exactly one message";
    ++calls;
  }
  return calls;
}

}  // namespace

TEST(SourcePlugin, SchemaDeclaresEveryParameterWithDefaultsAndPorts) {
  const ParamSchema s = RosbagSource::schema();
  for (const char* key : {"path", "radar_topic", "imu_topic", "doppler_field", "power_field", "doppler_sign",
                          "T_base_radar", "T_base_imu", "start_s", "duration_s", "reorder_window_s", "ground_truth",
                          "stamp_source", "trigger_topic", "on_corrupt", "base_frame", "max_nonfinite_imu_fraction"}) {
    const ParamSpec* p = s.find(key);
    ASSERT_NE(p, nullptr) << key;
    EXPECT_FALSE(p->description.empty()) << key;
  }
  EXPECT_EQ(std::get<std::string>(s.find("radar_topic")->default_value), "/hugin_raf_1/radar_data");
  EXPECT_EQ(std::get<std::string>(s.find("imu_topic")->default_value), "/imu/data");
  EXPECT_EQ(std::get<double>(s.find("reorder_window_s")->default_value), 0.5);
  EXPECT_EQ(s.find("start_s")->unit, "s");
  RosbagSource src;
  const auto ports = src.outputs();
  ASSERT_EQ(ports.size(), 3u);
  EXPECT_EQ(ports[0].name, "radar");
  EXPECT_EQ(ports[0].kind, DataKind::RadarCloud);
  EXPECT_EQ(ports[1].name, "imu");
  EXPECT_EQ(ports[1].kind, DataKind::Imu);
  EXPECT_EQ(ports[2].name, "ground_truth");
  EXPECT_EQ(ports[2].kind, DataKind::GroundTruth);
}

TEST(SourcePlugin, ReadsTheRealBagOntoItsPortsInStampOrderAndCounts) {
  RSLAM_REQUIRE_TI_BAG();
  RosbagSource src;
  TestContext ctx;
  src.configure(paramsFrom(RosbagSource::schema(), tiParams()), ctx);
  EXPECT_DOUBLE_EQ(src.progress(), 0.0);
  RecordingEmitter out;
  const std::size_t calls = runAll(src, out);
  EXPECT_EQ(calls, 412u + 8270u);
  std::size_t radar = 0, imu = 0;
  for (std::size_t k = 0; k < out.emitted.size(); ++k) {
    const auto& [port, msg] = out.emitted[k];
    if (port == RosbagSource::kRadarPort) {
      ++radar;
      EXPECT_EQ(msg.kind(), DataKind::RadarCloud);
    } else {
      ++imu;
      EXPECT_EQ(port, RosbagSource::kImuPort);
      EXPECT_EQ(msg.kind(), DataKind::Imu);
    }
    if (k) {
      ASSERT_LE(out.emitted[k - 1].second.stamp_ns, msg.stamp_ns);
    }
  }
  EXPECT_EQ(radar, 412u);
  EXPECT_EQ(imu, 8270u);
  EXPECT_DOUBLE_EQ(src.progress(), 1.0);
  EXPECT_EQ(ctx.counters["radar_scans"], 412.0);
  EXPECT_EQ(ctx.counters["points"], 17872.0);
  EXPECT_EQ(ctx.counters["imu_samples"], 8270.0);
  EXPECT_EQ(ctx.counters["dropped_out_of_order"], 0.0);
  EXPECT_EQ(ctx.counters["unused_triggers"], 1.0);
  ASSERT_FALSE(ctx.logs.empty());
  EXPECT_NE(ctx.logs.front().find("412 scans"), std::string::npos) << ctx.logs.front();
  EXPECT_FALSE(src.next(out));  // stays at the end
}

TEST(SourcePlugin, GroundTruthIsInterleavedByStampWithinTheBagsSpan) {
  RSLAM_REQUIRE_TI_BAG();
  // A TUM file in the TI bag's IMU clock: one pose per second, from 2 s before its first stamp
  // to 2 s after its last (the bag has no ground truth of its own; poses are made up).
  const auto dir = scratchDir();
  BagReader probe(tiBagPath(), tiOptions());
  const ReadResult r = readAll(probe);
  const StampNs first = r.messages.front().stamp_ns, last = r.messages.back().stamp_ns;
  {
    std::ofstream tum(dir / "gt.tum");
    tum << "# timestamp tx ty tz qx qy qz qw\n";
    for (StampNs t = first - 2000000000LL; t <= last + 2000000000LL; t += 1000000000LL) {
      char line[128];
      std::snprintf(line, sizeof line, "%lld.%09lld 1 2 3 0 0 0 1\n", static_cast<long long>(t / 1000000000LL),
                    static_cast<long long>(t % 1000000000LL));
      tum << line;
    }
  }
  RosbagSource src;
  TestContext ctx("data", dir.string());  // ground_truth given relative to the "config folder"
  auto params = tiParams();
  params["ground_truth"] = std::string("gt.tum");
  src.configure(paramsFrom(RosbagSource::schema(), params), ctx);
  RecordingEmitter out;
  runAll(src, out);
  std::size_t gt = 0;
  for (std::size_t k = 0; k < out.emitted.size(); ++k) {
    const auto& [port, msg] = out.emitted[k];
    if (k) {
      ASSERT_LE(out.emitted[k - 1].second.stamp_ns, msg.stamp_ns);
    }
    if (port != RosbagSource::kGroundTruthPort) continue;
    ++gt;
    ASSERT_NE(msg.get<GroundTruthPose>(), nullptr);
    EXPECT_GE(msg.stamp_ns, first);
    EXPECT_LE(msg.stamp_ns, last);
    EXPECT_EQ(msg.get<GroundTruthPose>()->T_world_base.translation(), Eigen::Vector3d(1, 2, 3));
  }
  const std::size_t expected = static_cast<std::size_t>((last - first) / 1000000000LL) + 1;
  EXPECT_EQ(gt, expected);
  EXPECT_EQ(ctx.counters["ground_truth_poses"], static_cast<double>(expected));
}

TEST(SourcePlugin, ResolvesTheBagPathAgainstTheConfigFolderAndReadsHuginDefaults) {
  const auto dir = scratchDir();
  {
    BagWriter writer((dir / "forest.bag").string());
    RadarCloud c;
    c.stamp_ns = 1000000000LL;
    c.push_back(Eigen::Vector3f(1, 10, 0), -0.5f, 30.0f);  // Hugin: 10 m forward is +y
    c.extra["range"] = {c.xyz_m[0].norm()};
    writer.write(c);
    ImuSample s;
    s.stamp_ns = 1000000001LL;
    writer.write(s);
  }
  RosbagSource src;
  TestContext ctx("data", dir.string());
  src.configure(
      paramsFrom(RosbagSource::schema(),
                 {{"path", std::string("forest.bag")},
                  {"T_base_radar", std::vector<double>{0, 0, 0, 0, 0, -0.7071067811865476, 0.7071067811865476}}}),
      ctx);
  RecordingEmitter out;
  runAll(src, out);
  ASSERT_EQ(out.emitted.size(), 2u);
  const RadarCloud* c = out.emitted[0].second.get<RadarCloud>();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->frame_id, "base_link");
  EXPECT_NEAR(c->xyz_m[0].x(), 10.0f, 1e-5);  // forward
  EXPECT_NEAR(c->xyz_m[0].y(), -1.0f, 1e-5);  // Hugin +x is to the right
  EXPECT_EQ(c->doppler_mps[0], -0.5f);
  EXPECT_EQ(out.emitted[1].first, RosbagSource::kImuPort);
}

TEST(SourcePlugin, ConfigureErrorsAreClear) {
  RosbagSource src;
  TestContext ctx;
  EXPECT_NE(errorOf([&] { src.configure(paramsFrom(RosbagSource::schema(), {}), ctx); }).find("'path' is empty"),
            std::string::npos);
  auto p = tiParams();
  p["doppler_sign"] = std::int64_t{0};
  EXPECT_NE(errorOf([&] { src.configure(paramsFrom(RosbagSource::schema(), p), ctx); }).find("doppler_sign"),
            std::string::npos);
}

TEST(SourcePlugin, DamagedBagCountsAndLogsBeforeTheError) {
  RSLAM_REQUIRE_TI_BAG();
  std::ifstream in(tiBagPath(), std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 4096; ++i) bytes[i] = static_cast<char>(0xFF);
  const auto path = (scratchDir() / "damaged.bag").string();
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  auto p = tiParams();
  p["path"] = path;
  p["on_corrupt"] = std::string("stop");
  RosbagSource src;
  TestContext ctx;
  src.configure(paramsFrom(RosbagSource::schema(), p), ctx);
  RecordingEmitter out;
  runAll(src, out);
  EXPECT_EQ(ctx.counters["corrupt_bag"], 1.0);
  EXPECT_TRUE(ctx.logged(LogLevel::Warn, "damaged"));
}
